#pragma once
// Splitting one CSV line into fields (internal header shared by the CSV readers of io).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dc::io::detail {

/// The RFC 4180 fields of one line (without its newline): fields are separated by ',', a field
/// may be quoted with '"' and then holds ',' and '""' (one '"'); quotes are removed. A quoted
/// field cannot span lines. nullopt on an unterminated quote. An empty line is one empty field.
std::optional<std::vector<std::string>> splitCsvLine(std::string_view line);

/// Removes the first line from `rest` and returns it without its '\n' (and a '\r' before it).
inline std::string_view takeLine(std::string_view& rest) {
  const auto nl = rest.find('\n');
  std::string_view row = rest.substr(0, nl);
  rest = nl == std::string_view::npos ? std::string_view{} : rest.substr(nl + 1);
  if (!row.empty() && row.back() == '\r') row.remove_suffix(1);
  return row;
}

}  // namespace dc::io::detail
