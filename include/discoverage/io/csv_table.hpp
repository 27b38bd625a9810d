#pragma once
// Reading any CSV table with a header row (e.g. a batch's runs.csv, or a user's own table) as
// text fields, for `discoverage plot`. Interpreting the fields is the caller's business
// (io/table_series.hpp turns columns into chart series).

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dc::io {

/// A CSV table as text: the header's column names and every data row's fields.
struct CsvTable {
  std::string name;                  ///< display name of the input (usually its path)
  std::vector<std::string> columns;  ///< header names, trimmed of spaces and tabs
  /// Data rows, each of columns.size() fields (unquoted, untrimmed).
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;  ///< 1-based line in the file of rows[i]

  /// Index of the column named `column` (exact match after trimming), nullopt when none.
  std::optional<std::size_t> find(std::string_view column) const;
};

/// Parses CSV text: fields separated by ',', quoted as in RFC 4180 ("a,b" and "say ""hi""") but
/// never across lines; "\n" or "\r\n" line ends; a UTF-8 byte order mark at the start is ignored;
/// empty lines are skipped. The first line is the header and is required: every name non-empty
/// and unique, and not all of them numbers (that is a data row, not a header). Throws InputError
/// naming `name` and the line when the text is empty, a quote is unterminated, a header name is
/// missing, repeated or the header looks like data, or a row has a different number of fields
/// than the header.
CsvTable parseCsvTable(std::string_view text, std::string name);

/// Reads and parses the CSV file at `path` (parseCsvTable with the path as name). Throws
/// InputError when the file cannot be read (see readFileText) or is malformed.
CsvTable readCsvTable(const std::filesystem::path& path);

/// `text` without leading and trailing spaces and tabs.
std::string_view trimField(std::string_view text);

}  // namespace dc::io
