#pragma once
// The options of a run that have their own name on the command line (`discoverage run --range 2`)
// and in Python (`Scenario(range=2)`). Each one is a key of the scenario format, set through
// setScenarioKey(): flags, keywords and files accept the same values and report the same errors.
// One table, so that the CLI and the Python module cannot drift apart.

#include <span>
#include <string>
#include <string_view>

namespace dc::io {

/// One named option of a run.
struct RunOption {
  std::string_view flag;  ///< command-line flag, e.g. "--robot-radius"
  std::string_view key;   ///< scenario key it sets, e.g. "robots.radius"
  std::string_view type;  ///< value placeholder for help texts, e.g. "METRES"
  std::string_view help;  ///< one line of help with units and default
};

/// Every named option, in the order they are applied (before --param and --set).
std::span<const RunOption> runOptions();

/// The Python keyword of an option: its flag without "--", dashes as underscores
/// ("--robot-radius" -> "robot_radius").
std::string keywordOf(const RunOption& option);

}  // namespace dc::io
