#include "discoverage/io/csv_table.hpp"

#include <unordered_set>

#include "csv_line.hpp"
#include "discoverage/io/errors.hpp"
#include "discoverage/io/read_file.hpp"
#include "number_text.hpp"

namespace dc::io {

std::string_view trimField(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

std::optional<std::size_t> CsvTable::find(std::string_view column) const {
  const std::string_view want = trimField(column);
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == want) return i;
  return std::nullopt;
}

CsvTable parseCsvTable(std::string_view text, std::string name) {
  CsvTable table;
  table.name = std::move(name);
  constexpr std::string_view kBom = "\xEF\xBB\xBF";
  if (text.starts_with(kBom)) text.remove_prefix(kBom.size());
  int line = 0;
  bool header = true;
  while (!text.empty()) {
    const std::string_view row = detail::takeLine(text);
    ++line;
    if (row.empty() && !header) continue;
    auto fields = detail::splitCsvLine(row);
    if (!fields)
      throw InputError(table.name, "unterminated quoted field (a quoted field cannot span lines)",
                       line);
    if (header) {
      if (row.empty())
        throw InputError(table.name, "empty first line: expected a header row naming the columns",
                         line);
      bool all_numbers = true;
      std::unordered_set<std::string> seen;
      for (std::size_t c = 0; c < fields->size(); ++c) {
        std::string n(trimField((*fields)[c]));
        if (n.empty())
          throw InputError(
              table.name,
              "header field " + std::to_string(c + 1) + " is empty: every column needs a name",
              line);
        if (!seen.insert(n).second)
          throw InputError(table.name, "column '" + n + "' appears twice in the header", line);
        all_numbers = all_numbers && detail::parseFiniteDouble(n).has_value();
        table.columns.push_back(std::move(n));
      }
      if (all_numbers)
        throw InputError(
            table.name,
            "the first line holds only numbers: expected a header row naming the columns", line);
      header = false;
      continue;
    }
    if (fields->size() != table.columns.size())
      throw InputError(table.name,
                       "expected " + std::to_string(table.columns.size()) +
                           " fields (as in the header), got " + std::to_string(fields->size()),
                       line);
    table.rows.push_back(std::move(*fields));
    table.lines.push_back(line);
  }
  if (header) throw InputError(table.name, "empty file: expected a header row naming the columns");
  return table;
}

CsvTable readCsvTable(const std::filesystem::path& path) {
  return parseCsvTable(readFileText(path), path.string());
}

}  // namespace dc::io
