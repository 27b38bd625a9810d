#include "config_yaml.hpp"

#include <string>

#include "yaml_strict.hpp"

namespace dc::io::yaml {
namespace {

std::string qualified(std::string_view prefix, std::string_view key) {
  return prefix.empty() ? std::string(key) : std::string(prefix) + "." + std::string(key);
}

}  // namespace

DynamicsKind readDynamics(std::string_view file, const YAML::Node& n, std::string_view key) {
  const std::string v = scalar<std::string>(file, n, key, kDynamicsKindNames.alternatives());
  const std::optional<DynamicsKind> d = parseDynamicsKind(v);
  if (!d) fail(file, n, key, "expected " + kDynamicsKindNames.alternatives() + ", got '" + v + "'");
  return *d;
}

DistanceMode readDistanceMode(std::string_view file, const YAML::Node& n, std::string_view key) {
  const std::string v = scalar<std::string>(file, n, key, kDistanceModeNames.alternatives());
  const std::optional<DistanceMode> m = parseDistanceMode(v);
  if (!m) fail(file, n, key, "expected " + kDistanceModeNames.alternatives() + ", got '" + v + "'");
  return *m;
}

void readUnicycle(std::string_view file, const YAML::Node& n, std::string_view key, UnicycleParams& u) {
  checkKeys(file, n, key, {"turn_rate", "heading_tolerance", "gain", "heading_noise", "position_noise"});
  auto read = [&](const char* name, double& value, bool allow_zero) {
    if (const YAML::Node v = n[name]) value = number(file, v, qualified(key, name), allow_zero);
  };
  read("turn_rate", u.turn_rate, false);
  read("heading_tolerance", u.heading_tolerance, true);
  read("gain", u.gain, false);
  read("heading_noise", u.heading_noise, true);
  read("position_noise", u.position_noise, true);
}

void readRobotMotion(std::string_view file, const YAML::Node& n, std::string_view key, SimConfig& c) {
  if (const YAML::Node d = n["dynamics"]) c.dynamics = readDynamics(file, d, qualified(key, "dynamics"));
  if (const YAML::Node r = n["radius"]) c.robot_radius = number(file, r, qualified(key, "radius"), true);
  if (const YAML::Node u = n["unicycle"]) readUnicycle(file, u, qualified(key, "unicycle"), c.unicycle);
}

double parameterValue(std::string_view file, const YAML::Node& n, std::string_view key, const ParameterSpec& spec) {
  if (!spec.zero_word.empty() && n.IsScalar() && n.Scalar() == spec.zero_word) return 0.0;
  std::string expected = "a number";
  if (!spec.unit.empty() && spec.unit != "-" && spec.unit != "bool") expected += " [" + std::string(spec.unit) + "]";
  if (!spec.zero_word.empty()) expected += " or " + std::string(spec.zero_word);
  return scalar<double>(file, n, key, expected);
}

void readLimits(std::string_view file, const YAML::Node& n, std::string_view key, SimConfig& c) {
  checkKeys(file, n, key, {"max_iterations", "stall_iterations", "coverage_iterations"});
  constexpr long long kMax = 1'000'000'000;
  auto read = [&](const char* name, int& value) {
    if (const YAML::Node v = n[name]) value = whole(file, v, qualified(key, name), 0, kMax);
  };
  read("max_iterations", c.max_iterations);
  read("stall_iterations", c.stall_iterations);
  read("coverage_iterations", c.coverage_iterations);
}

}  // namespace dc::io::yaml
