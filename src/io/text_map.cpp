#include "discoverage/io/text_map.hpp"

#include <cmath>
#include <optional>
#include <vector>

#include "discoverage/io/errors.hpp"
#include "discoverage/io/read_file.hpp"
#include "number_text.hpp"

namespace dc::io {
namespace {

bool isLetter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

std::string_view trimRight(std::string_view s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}
std::string_view trim(std::string_view s) {
  s = trimRight(s);
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  return s;
}

std::string describe(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x20 && u < 0x7f) return std::string("'") + c + "'";
  return "byte " + std::to_string(u);
}

struct Row {
  std::string_view text;
  int line;
};

}  // namespace

TruthMap parseTextMap(std::string_view text, const std::string& name,
                      const SizeCheck& check) {
  std::optional<double> resolution;
  std::optional<Vec2> origin;
  std::vector<Row> rows;
  int blank_after_rows_line = 0;  // first blank line seen after rows started

  int line_no = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = trimRight(text.substr(start, end - start));
    start = end + 1;
    ++line_no;

    if (!line.empty() && line.front() == ';') continue;
    if (line.empty()) {
      if (!rows.empty() && blank_after_rows_line == 0) blank_after_rows_line = line_no;
      continue;
    }
    if (isLetter(line.front())) {
      if (!rows.empty())
        throw InputError(name, "header line after the first map row; header lines ('key: value') "
                               "must come before the rows", line_no, 1);
      const std::size_t colon = line.find(':');
      if (colon == std::string_view::npos)
        throw InputError(name, "expected a header line 'key: value' (resolution or origin)",
                         line_no, 1);
      const std::string key(trim(line.substr(0, colon)));
      const std::string_view value = trim(line.substr(colon + 1));
      if (key == "resolution") {
        if (resolution) throw InputError(name, "duplicate key 'resolution'", line_no, 1);
        const auto v = detail::parseFiniteDouble(value);
        if (!v || !(*v >= kMinResolution && *v <= kMaxResolution))
          throw InputError(name, "'resolution' must be a number from 1e-06 to 1e+06 [m], got '" +
                                     std::string(value) + "'", line_no);
        resolution = *v;
      } else if (key == "origin") {
        if (origin) throw InputError(name, "duplicate key 'origin'", line_no, 1);
        const std::size_t split = value.find_first_of(" \t");
        std::optional<double> x, y;
        if (split != std::string_view::npos) {
          x = detail::parseFiniteDouble(value.substr(0, split));
          y = detail::parseFiniteDouble(trim(value.substr(split)));
        }
        if (!x || !y || std::abs(*x) > kMaxOriginMagnitude || std::abs(*y) > kMaxOriginMagnitude)
          throw InputError(name, "'origin' must be two numbers 'x y' [m] within 1e9 m of 0, got '" +
                                     std::string(value) + "'", line_no);
        origin = Vec2{*x, *y};
      } else {
        throw InputError(name, "unknown header key '" + key + "'; expected resolution or origin",
                         line_no, 1);
      }
      continue;
    }
    if (blank_after_rows_line != 0)
      throw InputError(name, "blank line inside the map rows (line " +
                                 std::to_string(blank_after_rows_line) + ")", line_no);
    for (std::size_t col = 0; col < line.size(); ++col) {
      const char c = line[col];
      if (c != '#' && c != '.' && c != '~')
        throw InputError(name, "unexpected character " + describe(c) +
                                   "; expected '#' (obstacle), '.' (free) or '~' (void)",
                         line_no, static_cast<int>(col + 1));
    }
    if (!rows.empty() && line.size() != rows.front().text.size())
      throw InputError(name, "row has " + std::to_string(line.size()) + " cells, expected " +
                                 std::to_string(rows.front().text.size()) +
                                 " like the first row (line " +
                                 std::to_string(rows.front().line) + ")", line_no);
    if (rows.empty() && static_cast<std::int64_t>(line.size()) > kMaxCells)
      throw InputError(name, "row longer than the limit of " + std::to_string(kMaxCells) +
                                 " cells", line_no);
    rows.push_back({line, line_no});
    if (static_cast<std::int64_t>(rows.size()) * static_cast<std::int64_t>(line.size()) >
        kMaxCells)
      throw InputError(name, "map exceeds the limit of " + std::to_string(kMaxCells) + " cells",
                       line_no);
  }
  if (rows.empty()) throw InputError(name, "no map rows ('#', '.', '~') found");

  const int w = static_cast<int>(rows.front().text.size());
  const int h = static_cast<int>(rows.size());
  if (check) check(w, h);
  TruthMap map{GridGeometry{w, h, resolution.value_or(1.0), origin.value_or(Vec2{})},
               Grid<Truth>(w, h, Truth::Free)};
  for (int r = 0; r < h; ++r) {
    const std::string_view row = rows[static_cast<std::size_t>(r)].text;
    for (int x = 0; x < w; ++x) {
      const char c = row[static_cast<std::size_t>(x)];
      map.cells.at(x, h - 1 - r) =
          c == '#' ? Truth::Obstacle : (c == '~' ? Truth::Void : Truth::Free);
    }
  }
  return map;
}

TruthMap loadTextMapFile(const std::filesystem::path& path, const SizeCheck& check) {
  return parseTextMap(readFileText(path), path.string(), check);
}

std::string formatTextMap(const TruthMap& map) {
  const GridGeometry& g = map.geometry;
  std::string out = "resolution: " + detail::formatDouble(g.resolution) + "\n";
  out += "origin: " + detail::formatDouble(g.origin.x) + " " + detail::formatDouble(g.origin.y) +
         "\n";
  out.reserve(out.size() + static_cast<std::size_t>(g.width + 1) * g.height);
  for (int y = g.height - 1; y >= 0; --y) {
    for (int x = 0; x < g.width; ++x) {
      const Truth t = map.cells.at(x, y);
      out += t == Truth::Obstacle ? '#' : (t == Truth::Void ? '~' : '.');
    }
    out += '\n';
  }
  return out;
}

}  // namespace dc::io
