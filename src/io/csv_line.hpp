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

}  // namespace dc::io::detail
