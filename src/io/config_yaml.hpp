#pragma once
// The sections of a simulation configuration that scenario files and sweep files share, read in
// one place (internal to io) so that both accept the same keys, names and ranges. Errors are
// InputError "file:line: key: what is wrong".

#include <yaml-cpp/yaml.h>

#include <string_view>

#include "discoverage/sim/config.hpp"

namespace dc::io::yaml {

/// `integrator` or `unicycle`.
DynamicsKind readDynamics(std::string_view file, const YAML::Node& n, std::string_view key);
/// `octile` or `any-angle`.
DistanceMode readDistanceMode(std::string_view file, const YAML::Node& n, std::string_view key);
/// {turn_rate, heading_tolerance, gain, heading_noise, position_noise}; missing keys keep `u`.
void readUnicycle(std::string_view file, const YAML::Node& n, std::string_view key, UnicycleParams& u);
/// The keys `dynamics`, `radius` and `unicycle` of a robots section `n` (named `key`); the
/// caller checks which keys the section may hold. Missing keys keep `c`.
void readRobotMotion(std::string_view file, const YAML::Node& n, std::string_view key, SimConfig& c);
/// One value of a strategy tunable: a number, or the spec's zero word ("auto") for 0.
double parameterValue(std::string_view file, const YAML::Node& n, std::string_view key, const ParameterSpec& spec);
/// {model, range, line_of_sight, relay, latency, loss, bandwidth} of a comm section; `range` may
/// be `inf`. Missing keys keep `c`.
void readComm(std::string_view file, const YAML::Node& n, std::string_view key, CommConfig& c);
/// The keys `period` (a whole number >= 1 or a list of them, one per robot) and `random_phase`
/// (bool) of a robots section. Missing keys keep `c`.
void readRobotTiming(std::string_view file, const YAML::Node& n, std::string_view key, SimConfig& c);
/// {max_iterations, stall_iterations, coverage_iterations}; missing keys keep `c`.
void readLimits(std::string_view file, const YAML::Node& n, std::string_view key, SimConfig& c);

}  // namespace dc::io::yaml
