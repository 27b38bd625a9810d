#include "discoverage/io/table_series.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <optional>

#include "discoverage/io/errors.hpp"
#include "number_text.hpp"

namespace dc::io {
namespace {

std::size_t columnOf(const CsvTable& table, const std::string& column, const char* role) {
  if (const auto c = table.find(column)) return *c;
  std::string names;
  for (const std::string& n : table.columns) names += (names.empty() ? "" : ", ") + n;
  throw InputError(
      table.name,
      std::string(role) + " column '" + column + "' is not in the header (columns: " + names + ")",
      1);
}

bool isMissing(std::string_view field) {
  const std::string_view t = trimField(field);
  if (t.empty()) return true;
  if (t.size() != 3) return false;
  std::string lower;
  for (const char ch : t) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return lower == "nan";
}

bool matches(std::string_view field, std::string_view value) {
  const std::string_view f = trimField(field), v = trimField(value);
  const auto a = detail::parseFiniteDouble(f), b = detail::parseFiniteDouble(v);
  if (a && b) return *a == *b;
  return f == v;
}

// Tuples of series values in the documented order: numbers first and by value, then text.
struct TupleLess {
  bool operator()(const std::vector<std::string>& a, const std::vector<std::string>& b) const {
    for (std::size_t i = 0; i < a.size(); ++i) {
      const auto na = detail::parseFiniteDouble(a[i]), nb = detail::parseFiniteDouble(b[i]);
      if (na && nb) {
        if (*na != *nb) return *na < *nb;
        if (a[i] != b[i]) return a[i] < b[i];  // "2" and "2.0" stay apart, in a fixed order
      } else if (na || nb) {
        return na.has_value();
      } else if (a[i] != b[i]) {
        return a[i] < b[i];
      }
    }
    return false;
  }
};

double coordinate(const CsvTable& table, std::size_t row, std::size_t col, bool log,
                  const char* axis) {
  const std::string_view field = trimField(table.rows[row][col]);
  const auto v = detail::parseFiniteDouble(field);
  const std::string where = axis + std::string(" column '") + table.columns[col] + "'";
  if (!v)
    throw InputError(table.name, where + ": expected a number, got '" + std::string(field) + "'",
                     table.lines[row]);
  // Beyond this, axis spans and margins would overflow to infinity.
  if (std::abs(*v) > kMaxTableValue)
    throw InputError(
        table.name,
        where + ": " + std::string(field) + " is too large to plot (at most 1e300 in magnitude)",
        table.lines[row]);
  if (!log) return *v;
  if (*v <= 0.0)
    throw InputError(
        table.name,
        where + ": " + std::string(field) + " cannot be shown on a log axis (values must be > 0)",
        table.lines[row]);
  return std::log10(*v);
}

}  // namespace

TableSeries tableSeries(const CsvTable& table, const TableSeriesSpec& spec) {
  const std::size_t x = columnOf(table, spec.x, "x");
  const std::size_t y = columnOf(table, spec.y, "y");
  std::vector<std::size_t> group;
  for (const std::string& s : spec.series) group.push_back(columnOf(table, s, "series"));
  std::vector<std::pair<std::size_t, std::string>> filters;
  for (const ColumnEquals& w : spec.where)
    filters.emplace_back(columnOf(table, w.column, "filter"), w.value);

  TableSeries out;
  std::map<std::vector<std::string>, std::vector<Vec2>, TupleLess> groups;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const std::vector<std::string>& row = table.rows[r];
    if (!std::all_of(filters.begin(), filters.end(),
                     [&](const auto& f) { return matches(row[f.first], f.second); })) {
      ++out.filtered_rows;
      continue;
    }
    if (isMissing(row[x]) || isMissing(row[y])) {
      ++out.missing_rows;
      continue;
    }
    const Vec2 p{coordinate(table, r, x, spec.log_x, "x"),
                 coordinate(table, r, y, spec.log_y, "y")};
    std::vector<std::string> key;
    for (const std::size_t c : group) key.emplace_back(trimField(row[c]));
    groups[std::move(key)].push_back(p);
    if (groups.size() > kMaxTableSeries)
      throw InputError(table.name,
                       "the series columns give more than " + std::to_string(kMaxTableSeries) +
                           " series: too many to tell apart in one chart; keep fewer with filters",
                       1);
  }
  if (groups.empty())
    throw InputError(table.name, "no rows to plot: of " + std::to_string(table.rows.size()) +
                                     " data rows, " + std::to_string(out.filtered_rows) +
                                     " fail the filters and " + std::to_string(out.missing_rows) +
                                     " have no x or y value");
  for (auto& [key, points] : groups) {
    NamedPoints s;
    for (std::size_t i = 0; i < key.size(); ++i)
      s.name += (i ? ", " : "") + table.columns[group[i]] + "=" + key[i];
    std::stable_sort(points.begin(), points.end(), [](Vec2 a, Vec2 b) { return a.x < b.x; });
    s.points = std::move(points);
    out.series.push_back(std::move(s));
  }
  return out;
}

}  // namespace dc::io
