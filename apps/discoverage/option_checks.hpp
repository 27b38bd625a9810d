#pragma once
// Checks of command-line values whose messages say in words what was expected (CLI11's own
// numeric checks print the limits of double, 309 digits long), and the --param / --set options
// that `run` and `bench` share.

#include <CLI/CLI.hpp>

#include <charconv>
#include <climits>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "discoverage/io/errors.hpp"
#include "discoverage/io/scenario.hpp"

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

inline constexpr const char* kParamHelp =
    "Any strategy tunable as NAME=VALUE (see `discoverage strategies`)";
inline constexpr const char* kSetHelp =
    "Any scenario key as KEY=VALUE, e.g. robots.unicycle.turn_rate=0.8 (the keys of a scenario "
    "file, see README); applied after the other flags, in order";

/// "KEY=VALUE" of --param and --set; io::InputError naming `flag` when there is no key.
inline std::pair<std::string, std::string> keyValue(const std::string& text, const char* flag,
                                                    const char* example) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw io::InputError(flag, std::string("expected ") + example + ", got '" + text + "'");
  return {text.substr(0, eq), text.substr(eq + 1)};
}

/// --param NAME=VALUE (strategy tunables) and then --set KEY=VALUE (any scenario key, relative
/// paths from the working directory), each in the order given.
inline void applyParamsAndSets(io::Scenario& scenario, const std::vector<std::string>& params,
                               const std::vector<std::string>& sets) {
  for (const std::string& kv : params) {
    const auto [name, value] = keyValue(kv, "--param", "NAME=NUMBER");
    io::setScenarioKey(scenario, "strategy." + name, value, "--param");
  }
  for (const std::string& kv : sets) {
    const auto [key, value] =
        keyValue(kv, "--set", "KEY=VALUE, e.g. robots.unicycle.turn_rate=0.8");
    io::setScenarioKey(scenario, key, value, "--set", std::filesystem::current_path());
  }
}

}  // namespace dc::app
