#include "discoverage/io/scenario.hpp"

#include <algorithm>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <vector>

#include "discoverage/io/atomic_file.hpp"
#include "discoverage/io/errors.hpp"
#include "discoverage/io/read_file.hpp"
#include "config_yaml.hpp"
#include "number_text.hpp"
#include "scenario_json.hpp"
#include "yaml_strict.hpp"

namespace dc::io {
namespace {

using yaml::checkKeys;
using yaml::fail;
using yaml::number;
using yaml::scalar;

void readStarts(std::string_view file, const YAML::Node& s, SimConfig& c) {
  if (!s.IsSequence() || s.size() == 0)
    fail(file, s, "robots.starts", "expected a non-empty list of [x, y] or [x, y, heading] in metres/radians");
  c.starts.clear();
  c.start_headings.clear();
  bool any_heading = false;
  std::vector<double> headings;
  for (const auto& p : s) {
    if (!p.IsSequence() || (p.size() != 2 && p.size() != 3))
      fail(file, p, "robots.starts", "expected [x, y] or [x, y, heading] numbers");
    std::vector<double> v;
    for (const auto& x : p) {
      v.push_back(scalar<double>(file, x, "robots.starts", "[x, y] or [x, y, heading] numbers"));
      if (!std::isfinite(v.back())) fail(file, x, "robots.starts", "coordinates must be finite");
    }
    c.starts.push_back({v[0], v[1]});
    headings.push_back(v.size() == 3 ? v[2] : 0.0);
    any_heading = any_heading || v.size() == 3;
  }
  if (any_heading) c.start_headings = headings;
}

// `count` alone asks for random starts, so it drops any starts set before (by the file or an
// earlier override); `count` with `starts` must agree with them.
void readRobots(std::string_view file, const YAML::Node& n, SimConfig& c) {
  checkKeys(file, n, "robots", {"count", "starts", "dynamics", "range", "speed", "radius", "unicycle", "period", "random_phase"});
  if (const YAML::Node count = n["count"]) {
    c.robot_count = yaml::whole(file, count, "robots.count", 0, kMaxGeodesicSources);
    if (c.robot_count == 0) fail(file, count, "robots.count", "need at least one robot");
    c.starts.clear();
    c.start_headings.clear();
  }
  if (const YAML::Node starts = n["starts"]) {
    readStarts(file, starts, c);
    if (n["count"] && c.robot_count != static_cast<int>(c.starts.size()))
      fail(file, n["count"], "robots.count", "does not match the number of starts");
    c.robot_count = static_cast<int>(c.starts.size());
  }
  yaml::readRobotMotion(file, n, "robots", c);
  yaml::readRobotTiming(file, n, "robots", c);
  if (const YAML::Node v = n["range"]) c.sensor_range = number(file, v, "robots.range", false);
  if (const YAML::Node v = n["speed"]) c.speed = number(file, v, "robots.speed", false);
}

// A name alone, or a mapping with the name and tunables. A different name drops the tunables of
// the previous strategy; the tunables given replace those set before.
void readStrategy(std::string_view file, const YAML::Node& n, SimConfig& c) {
  const YAML::Node name = n.IsMap() ? n["name"] : n;
  if (n.IsMap() && !name) fail(file, n, "strategy.name", "missing (e.g. name: discoverage)");
  const std::string key = n.IsMap() ? "strategy.name" : "strategy";
  const std::string chosen = scalar<std::string>(file, name, key, "a strategy name or a mapping with 'name'");
  const std::optional<StrategyInfo> info = findStrategy(chosen);
  if (!info) fail(file, name, key, makeStrategy(chosen, {}).error().message);
  if (chosen != c.strategy) c.strategy_parameters.clear();
  c.strategy = chosen;
  if (!n.IsMap()) return;
  for (const auto& kv : n) {
    const std::string param = yaml::key(file, kv.first, "strategy");
    if (param == "name") continue;
    const ParameterSpec* spec = nullptr;
    for (const auto& p : info->parameters)
      if (p.name == param) spec = &p;
    if (!spec) fail(file, kv.first, "strategy." + param, makeStrategy(chosen, {{param, 0.0}}).error().message);
    const double value = yaml::parameterValue(file, kv.second, "strategy." + param, *spec);
    if (const auto built = makeStrategy(chosen, {{param, value}}); !built)
      fail(file, kv.second, "strategy." + param, built.error().message);
    bool replaced = false;
    for (auto& [k, v] : c.strategy_parameters)
      if (k == param) {
        v = value;
        replaced = true;
      }
    if (!replaced) c.strategy_parameters.emplace_back(param, value);
  }
}

// Applies every key present in `root` onto `s`; keys that are absent keep their value.
void readScenario(std::string_view file, const YAML::Node& root, const std::filesystem::path& base_dir, Scenario& s) {
  checkKeys(file, root, "",
            {"map", "robots", "strategy", "geodesic", "min_frontier_size", "seed", "limits", "comm", "output"});
  if (const YAML::Node map = root["map"]) {
    s.map_path = std::filesystem::path(scalar<std::string>(file, map, "map", "a map file path"));
    if (s.map_path.is_relative()) s.map_path = base_dir / s.map_path;
  }
  if (const YAML::Node robots = root["robots"]) readRobots(file, robots, s.config);
  if (const YAML::Node strategy = root["strategy"]) readStrategy(file, strategy, s.config);
  if (const YAML::Node g = root["geodesic"]) s.config.distance_mode = yaml::readDistanceMode(file, g, "geodesic");
  if (const YAML::Node v = root["min_frontier_size"])
    s.config.min_frontier_size = number(file, v, "min_frontier_size", true);
  if (const YAML::Node seed = root["seed"])
    s.config.seed = scalar<unsigned long long>(file, seed, "seed", "a whole number from 0 to 18446744073709551615");
  if (const YAML::Node limits = root["limits"]) yaml::readLimits(file, limits, "limits", s.config);
  if (const YAML::Node comm = root["comm"]) yaml::readComm(file, comm, "comm", s.config.comm);
  if (const YAML::Node output = root["output"]) {
    checkKeys(file, output, "output", {"dir"});
    if (const YAML::Node d = output["dir"]) s.output_dir = std::filesystem::path(scalar<std::string>(file, d, "output.dir", "a directory path"));
  }
}

// Numbers as their shortest round-trip text, so that a saved scenario reads back bit for bit.
void emit(YAML::Emitter& out, const nlohmann::ordered_json& j) {
  if (j.is_object()) {
    out << YAML::BeginMap;
    for (const auto& [k, v] : j.items()) {
      out << YAML::Key << k << YAML::Value;
      emit(out, v);
    }
    out << YAML::EndMap;
  } else if (j.is_array()) {
    bool numbers = true;
    for (const auto& v : j) numbers = numbers && v.is_number();
    if (numbers) out << YAML::Flow;
    out << YAML::BeginSeq;
    for (const auto& v : j) emit(out, v);
    out << YAML::EndSeq;
  } else if (j.is_number_float()) {
    out << detail::formatDouble(j.get<double>());
  } else if (j.is_number_unsigned()) {
    out << std::to_string(j.get<std::uint64_t>());
  } else if (j.is_number_integer()) {
    out << std::to_string(j.get<std::int64_t>());
  } else if (j.is_boolean()) {
    out << j.get<bool>();
  } else {
    // A plain scalar cannot hold control characters (a carriage return would read back as a line
    // break) nor keep leading or trailing blanks: such strings are written double-quoted, where
    // they are escaped.
    const std::string text = j.get<std::string>();
    const bool needs_quotes =
        !text.empty() && (text.front() == ' ' || text.back() == ' ' ||
                          std::any_of(text.begin(), text.end(), [](char c) {
                            return static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
                          }));
    if (needs_quotes) out << YAML::DoubleQuoted;
    out << text;
  }
}

}  // namespace

nlohmann::ordered_json scenarioJson(const Scenario& s, const std::filesystem::path& map_path) {
  const SimConfig& c = s.config;
  nlohmann::ordered_json j;
  if (!map_path.empty()) j["map"] = map_path.generic_string();
  nlohmann::ordered_json robots;
  if (c.starts.empty()) {
    robots["count"] = c.robot_count;
  } else {
    nlohmann::ordered_json starts = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < c.starts.size(); ++i) {
      const double h = c.start_headings.empty() ? 0.0 : c.start_headings[i];
      starts.push_back({c.starts[i].x, c.starts[i].y, h});
    }
    robots["count"] = c.starts.size();
    robots["starts"] = starts;
  }
  robots["dynamics"] = std::string(toString(c.dynamics));
  robots["range"] = c.sensor_range;
  robots["speed"] = c.speed;
  robots["radius"] = c.robot_radius;
  robots["unicycle"] = {{"turn_rate", c.unicycle.turn_rate},
                        {"heading_tolerance", c.unicycle.heading_tolerance},
                        {"gain", c.unicycle.gain},
                        {"heading_noise", c.unicycle.heading_noise},
                        {"position_noise", c.unicycle.position_noise}};
  // Written only when set, so that the files of runs without them stay as they were.
  if (!c.decision_periods.empty()) robots["period"] = c.decision_periods;
  if (c.random_phase) robots["random_phase"] = true;
  j["robots"] = robots;
  nlohmann::ordered_json strategy;
  strategy["name"] = c.strategy;
  for (const auto& [name, value] : c.strategy_parameters) strategy[name] = value;
  j["strategy"] = strategy;
  j["geodesic"] = std::string(toString(c.distance_mode));
  // Only when set: scenarios and summaries without it read and hash as before.
  if (c.min_frontier_size > 0.0) j["min_frontier_size"] = c.min_frontier_size;
  j["seed"] = c.seed;
  j["limits"] = {{"max_iterations", c.max_iterations},
                 {"stall_iterations", c.stall_iterations},
                 {"coverage_iterations", c.coverage_iterations}};
  if (c.comm != CommConfig{}) {
    const CommConfig& m = c.comm;
    // JSON has no infinity: the word the reader accepts.
    j["comm"] = {{"model", std::string(toString(m.model))},
                 {"range", std::isinf(m.range) ? nlohmann::ordered_json("inf") : nlohmann::ordered_json(m.range)},
                 {"line_of_sight", m.line_of_sight},
                 {"relay", m.relay},
                 {"latency", m.latency},
                 {"loss", m.loss},
                 {"bandwidth", m.bandwidth},
                 {"forget_after", m.forget_after}};
  }
  if (s.output_dir) j["output"] = {{"dir", s.output_dir->generic_string()}};
  return j;
}

std::optional<double> parseSigma(std::string_view text) {
  if (text == "auto") return 0.0;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size() || !(v > 0.0) || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string startListYaml(std::string_view text) {
  std::string out = "[[";
  for (const char ch : text) out += ch == ';' ? std::string("], [") : std::string(1, ch);
  return out + "]]";
}

Scenario parseScenario(std::string_view yaml_text, std::string_view name, const std::filesystem::path& base_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::ParserException& e) {
    throw InputError(std::string(name), "YAML syntax error: " + e.msg, e.mark.line + 1, e.mark.column + 1);
  }
  if (!root.IsDefined() || root.IsNull()) throw InputError(std::string(name), "the scenario is empty");
  // A run's summary.json repeats its resolved configuration under "config": accept it as is, so
  // that any finished run can be repeated (JSON is YAML).
  if (root.IsMap() && root["status"] && root["config"]) root = root["config"];
  if (!root.IsMap()) fail(name, root, "scenario", "expected a mapping of keys");
  Scenario s;
  readScenario(name, root, base_dir, s);
  if (const Status st = validateConfig(s.config); !st) throw InputError(std::string(name), st.error().message);
  return s;
}

Scenario loadScenario(const std::filesystem::path& path) {
  return parseScenario(readFileText(path), path.string(), path.parent_path());
}

void setScenarioKey(Scenario& s, std::string_view key, std::string_view value, std::string_view where,
                    const std::filesystem::path& base_dir) {
  const std::string source(where);
  std::vector<std::string> parts;
  for (std::size_t pos = 0; pos <= key.size();) {
    const std::size_t dot = std::min(key.find('.', pos), key.size());
    parts.emplace_back(key.substr(pos, dot - pos));
    if (parts.back().empty()) throw InputError(source, "'" + std::string(key) + "' is not a key (e.g. robots.range)");
    pos = dot + 1;
  }
  YAML::Node v;
  try {
    v = YAML::Load(std::string(value));
  } catch (const YAML::ParserException& e) {
    throw InputError(source, std::string(key) + ": '" + std::string(value) + "' is not a value: " + e.msg);
  }
  if (!v.IsDefined() || v.IsNull()) throw InputError(source, std::string(key) + ": missing value");
  // Nodes built here carry no line, and the value's own line (always 1) is dropped below, so the
  // message names the flag and the key only.
  YAML::Node root(YAML::NodeType::Map);
  if (parts[0] == "strategy" && parts.size() == 2 && parts[1] != "name") {
    root["strategy"]["name"] = s.config.strategy;
    root["strategy"][parts[1]] = v;
  } else if (parts[0] == "strategy" && parts.size() == 2) {
    root["strategy"] = v;
  } else {
    YAML::Node leaf = v;
    for (std::size_t i = parts.size(); i-- > 1;) {
      YAML::Node parent(YAML::NodeType::Map);
      parent[parts[i]] = leaf;
      leaf = parent;
    }
    root[parts[0]] = leaf;
  }
  // On a copy, so that a rejected value leaves the scenario as it was.
  Scenario changed = s;
  try {
    readScenario(source, root, base_dir, changed);
  } catch (const InputError& e) {
    throw InputError(source, e.message());
  }
  s = std::move(changed);
}

std::string formatScenario(const Scenario& s, const std::filesystem::path& base_dir) {
  std::filesystem::path map = s.map_path;
  if (!base_dir.empty() && !map.empty()) {
    const std::filesystem::path relative =
        std::filesystem::absolute(map).lexically_normal().lexically_relative(std::filesystem::absolute(base_dir));
    if (!relative.empty()) map = relative;
  }
  YAML::Emitter out;
  emit(out, scenarioJson(s, map));
  return std::string(out.c_str()) + "\n";
}

void saveScenario(const std::filesystem::path& path, const Scenario& s) {
  writeFileAtomic(path, formatScenario(s, std::filesystem::absolute(path).parent_path()));
}

}  // namespace dc::io
