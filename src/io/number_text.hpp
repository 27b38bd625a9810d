#pragma once
// Locale-independent number <-> text conversion shared by the text formats (internal header).

#include <optional>
#include <string>
#include <string_view>

namespace dc::io::detail {

/// Shortest decimal text that parses back to exactly `value` ("0.1", "-2.5", "1e-07").
std::string formatDouble(double value);

/// Parses the whole of `text` as a finite decimal number; nullopt when it is not one.
std::optional<double> parseFiniteDouble(std::string_view text);

}  // namespace dc::io::detail
