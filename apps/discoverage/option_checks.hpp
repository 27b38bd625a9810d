#pragma once
// Checks of command-line values whose messages say in words what was expected (CLI11's own
// numeric checks print the limits of double, 309 digits long).

#include <CLI/CLI.hpp>

#include <charconv>
#include <climits>
#include <string>

namespace dc::app {

/// A whole number in [min, max] (max at most INT_MAX, so that the value fits an int option).
inline CLI::Validator wholeBetween(long long min, long long max = INT_MAX) {
  const std::string range = max == INT_MAX ? ">= " + std::to_string(min)
                                           : "from " + std::to_string(min) + " to " + std::to_string(max);
  return CLI::Validator(
      [min, max, range](std::string& text) -> std::string {
        long long v = 0;
        const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (ec != std::errc() || ptr != text.data() + text.size() || v < min || v > max)
          return "expected a whole number " + range + ", got '" + text + "'";
        return {};
      },
      "N " + range);
}

/// A whole number >= 1.
inline CLI::Validator positiveWhole() { return wholeBetween(1); }
/// A whole number >= 0.
inline CLI::Validator nonNegativeWhole() { return wholeBetween(0); }

}  // namespace dc::app
