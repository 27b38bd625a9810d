#pragma once
// The one writer of a simulation configuration (internal to io): scenario files are this object
// as YAML, and summary.json holds it under "config", so both read back through parseScenario.

#include <nlohmann/json.hpp>

#include <filesystem>

#include "discoverage/io/scenario.hpp"

namespace dc::io {

/// Every key of the scenario format, in the order of scenario.hpp, with `map_path` written as
/// given (left out when empty). Numbers are the exact doubles of the configuration.
nlohmann::ordered_json scenarioJson(const Scenario& scenario, const std::filesystem::path& map_path);

}  // namespace dc::io
