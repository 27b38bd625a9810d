#include "config_yaml.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>

#include "discoverage/core/enum_names.hpp"
#include "yaml_strict.hpp"

namespace dc::io::yaml {
namespace {

std::string qualified(std::string_view prefix, std::string_view key) {
  return prefix.empty() ? std::string(key) : std::string(prefix) + "." + std::string(key);
}

// One of the names of an enum's table; anything else fails with the names and, for a likely typo,
// the one it meant.
template <class E, std::size_t N>
E readEnum(std::string_view file, const YAML::Node& n, std::string_view key, const EnumNames<E, N>& names) {
  const std::string v = scalar<std::string>(file, n, key, names.alternatives());
  const std::optional<E> e = names.parse(v);
  if (!e) fail(file, n, key, "expected " + names.alternatives() + ", got '" + v + "'" + didYouMean(v, names.names()));
  return *e;
}

}  // namespace

DynamicsKind readDynamics(std::string_view file, const YAML::Node& n, std::string_view key) {
  return readEnum(file, n, key, kDynamicsKindNames);
}

DistanceMode readDistanceMode(std::string_view file, const YAML::Node& n, std::string_view key) {
  return readEnum(file, n, key, kDistanceModeNames);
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

void readComm(std::string_view file, const YAML::Node& n, std::string_view key, CommConfig& c) {
  checkKeys(file, n, key,
            {"model", "range", "line_of_sight", "relay", "latency", "loss", "bandwidth", "forget_after"});
  if (const YAML::Node v = n["model"]) c.model = readEnum(file, v, qualified(key, "model"), kCommModelNames);
  if (const YAML::Node v = n["range"]) {
    const std::string k = qualified(key, "range");
    if (v.IsScalar() && (v.Scalar() == "inf" || v.Scalar() == ".inf" || v.Scalar() == "infinite")) {
      c.range = std::numeric_limits<double>::infinity();
    } else {
      const double r = scalar<double>(file, v, k, "a number of metres or inf");
      if (std::isnan(r) || r < 0.0) fail(file, v, k, "must be >= 0 m or inf");
      c.range = r;
    }
  }
  auto flag = [&](const char* name, bool& value) {
    if (const YAML::Node v = n[name]) value = scalar<bool>(file, v, qualified(key, name), "true or false");
  };
  flag("line_of_sight", c.line_of_sight);
  flag("relay", c.relay);
  if (const YAML::Node v = n["latency"]) c.latency = whole(file, v, qualified(key, "latency"), 0, 1'000'000'000);
  if (const YAML::Node v = n["loss"]) {
    const std::string k = qualified(key, "loss");
    const double p = scalar<double>(file, v, k, "a probability from 0 to 1");
    if (!(p >= 0.0 && p <= 1.0)) fail(file, v, k, "must be a probability from 0 to 1");
    c.loss = p;
  }
  if (const YAML::Node v = n["bandwidth"])
    c.bandwidth = whole(file, v, qualified(key, "bandwidth"), 0, 1'000'000'000);
  if (const YAML::Node v = n["forget_after"])
    c.forget_after = whole(file, v, qualified(key, "forget_after"), 0, 1'000'000'000);
}

void readRobotTiming(std::string_view file, const YAML::Node& n, std::string_view key, SimConfig& c) {
  if (const YAML::Node v = n["period"]) {
    const std::string k = qualified(key, "period");
    std::vector<int> periods;
    if (v.IsSequence()) {
      if (v.size() == 0) fail(file, v, k, "expected a whole number >= 1 or a non-empty list of them");
      for (const auto& p : v) periods.push_back(whole(file, p, k, 1, 1'000'000'000));
    } else {
      periods.push_back(whole(file, v, k, 1, 1'000'000'000));
    }
    c.decision_periods = periods;
  }
  if (const YAML::Node v = n["random_phase"])
    c.random_phase = scalar<bool>(file, v, qualified(key, "random_phase"), "true or false");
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
