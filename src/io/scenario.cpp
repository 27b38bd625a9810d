#include "discoverage/io/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <sstream>
#include <vector>

#include "discoverage/io/errors.hpp"
#include "config_yaml.hpp"
#include "yaml_strict.hpp"
#include "discoverage/io/read_file.hpp"

namespace dc::io {
namespace {

using yaml::fail;

class Reader {
 public:
  Reader(std::string_view file, const YAML::Node& map, std::string prefix, std::vector<std::string> allowed)
      : file_(file), map_(map), prefix_(std::move(prefix)) {
    if (!map.IsMap()) fail(file_, map, prefix_.empty() ? "scenario" : prefix_, "expected a mapping of keys");
    for (const auto& kv : map) {
      const std::string key = kv.first.as<std::string>();
      bool ok = false;
      for (const auto& a : allowed) ok = ok || a == key;
      if (!ok) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(file_, kv.first, qualified(key), "unknown key (expected one of: " + list + ")");
      }
    }
  }
  std::string qualified(std::string_view key) const {
    return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
  }
  YAML::Node node(std::string_view key) const { return map_[std::string(key)]; }
  bool has(std::string_view key) const { return static_cast<bool>(map_[std::string(key)]); }

  template <class T>
  std::optional<T> get(std::string_view key, std::string_view expected) const {
    const YAML::Node n = node(key);
    if (!n) return std::nullopt;
    return yaml::scalar<T>(file_, n, qualified(key), expected);
  }
  const std::string_view file_;
  const YAML::Node map_;
  const std::string prefix_;
};

double positive(const Reader& r, std::string_view key, double fallback, bool allow_zero) {
  if (!r.has(key)) return fallback;
  return yaml::number(r.file_, r.node(key), r.qualified(key), allow_zero);
}

int count(const Reader& r, std::string_view key, int fallback) {
  const auto v = r.get<long long>(key, "a whole number");
  if (!v) return fallback;
  if (*v < 0 || *v > 1'000'000'000) fail(r.file_, r.node(key), r.qualified(key), "must be between 0 and 1e9");
  return static_cast<int>(*v);
}

void readRobots(std::string_view file, const YAML::Node& n, SimConfig& c) {
  const Reader r(file, n, "robots", {"count", "starts", "dynamics", "range", "speed", "radius", "unicycle"});
  if (r.has("count")) {
    c.robot_count = count(r, "count", 1);
    if (c.robot_count == 0) fail(file, r.node("count"), "robots.count", "need at least one robot");
  }
  if (r.has("starts")) {
    const YAML::Node s = r.node("starts");
    if (!s.IsSequence() || s.size() == 0)
      fail(file, s, "robots.starts", "expected a non-empty list of [x, y] or [x, y, heading] in metres/radians");
    c.starts.clear();
    c.start_headings.clear();
    bool any_heading = false;
    std::vector<double> headings;
    for (const auto& p : s) {
      std::vector<double> v;
      try {
        if (!p.IsSequence()) throw YAML::Exception(p.Mark(), "");
        v = p.as<std::vector<double>>();
      } catch (const YAML::Exception&) {
        fail(file, p, "robots.starts", "expected [x, y] or [x, y, heading] numbers");
      }
      if (v.size() != 2 && v.size() != 3) fail(file, p, "robots.starts", "expected 2 or 3 numbers per start");
      c.starts.push_back({v[0], v[1]});
      headings.push_back(v.size() == 3 ? v[2] : 0.0);
      any_heading = any_heading || v.size() == 3;
    }
    if (any_heading) c.start_headings = headings;
    if (r.has("count") && c.robot_count != static_cast<int>(c.starts.size()))
      fail(file, r.node("count"), "robots.count", "does not match the number of starts");
    c.robot_count = static_cast<int>(c.starts.size());
  }
  if (r.has("dynamics")) c.dynamics = yaml::readDynamics(file, r.node("dynamics"), "robots.dynamics");
  c.sensor_range = positive(r, "range", c.sensor_range, false);
  c.speed = positive(r, "speed", c.speed, false);
  c.robot_radius = positive(r, "radius", c.robot_radius, true);
  if (r.has("unicycle")) yaml::readUnicycle(file, r.node("unicycle"), "robots.unicycle", c.unicycle);
}

void readStrategy(std::string_view file, const YAML::Node& n, SimConfig& c) {
  if (n.IsScalar()) {
    c.strategy = n.as<std::string>();
    if (!findStrategy(c.strategy)) fail(file, n, "strategy", makeStrategy(c.strategy, {}).error().message);
    return;
  }
  if (!n.IsMap()) fail(file, n, "strategy", "expected a strategy name or a mapping with 'name'");
  const YAML::Node name = n["name"];
  if (!name || !name.IsScalar()) fail(file, n, "strategy.name", "missing (e.g. name: discoverage)");
  c.strategy = name.as<std::string>();
  const std::optional<StrategyInfo> info = findStrategy(c.strategy);
  if (!info) fail(file, name, "strategy.name", makeStrategy(c.strategy, {}).error().message);
  c.strategy_parameters.clear();
  for (const auto& kv : n) {
    const std::string key = kv.first.as<std::string>();
    if (key == "name") continue;
    bool known = false;
    for (const auto& p : info->parameters) known = known || p.name == key;
    if (!known) fail(file, kv.first, "strategy." + key, makeStrategy(c.strategy, {{key, 0.0}}).error().message);
    double value = 0.0;
    const std::string text = kv.second.IsScalar() ? kv.second.as<std::string>() : std::string();
    if (key == "sigma" && text == "auto") {
      value = 0.0;
    } else {
      try {
        value = kv.second.as<double>();
      } catch (const YAML::Exception&) {
        fail(file, kv.second, "strategy." + key, key == "sigma" ? "expected a number [m] or auto" : "expected a number");
      }
    }
    if (const auto built = makeStrategy(c.strategy, {{key, value}}); !built)
      fail(file, kv.second, "strategy." + key, built.error().message);
    c.strategy_parameters.emplace_back(key, value);
  }
}

}  // namespace

std::optional<double> parseSigma(std::string_view text) {
  if (text == "auto") return 0.0;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size() || !(v > 0.0) || !std::isfinite(v)) return std::nullopt;
  return v;
}

void parseStartList(std::string_view text, std::string_view what, SimConfig& c) {
  c.starts.clear();
  c.start_headings.clear();
  std::vector<double> headings;
  bool any_heading = false;
  std::size_t pos = 0;
  int index = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find(';', pos), text.size());
    const std::string_view item = text.substr(pos, end - pos);
    std::vector<double> v;
    std::size_t p = 0;
    while (p <= item.size()) {
      const std::size_t e = std::min(item.find(',', p), item.size());
      std::string_view tok = item.substr(p, e - p);
      while (!tok.empty() && tok.front() == ' ') tok.remove_prefix(1);
      while (!tok.empty() && tok.back() == ' ') tok.remove_suffix(1);
      double x = 0.0;
      const auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), x);
      if (tok.empty() || ec != std::errc() || ptr != tok.data() + tok.size() || !std::isfinite(x)) {
        std::ostringstream m;
        m << "start " << index << " '" << item << "': expected x,y or x,y,heading (numbers, metres/radians)";
        throw InputError(std::string(what), m.str());
      }
      v.push_back(x);
      p = e + 1;
    }
    if (v.size() != 2 && v.size() != 3) {
      std::ostringstream m;
      m << "start " << index << " '" << item << "': expected 2 or 3 numbers";
      throw InputError(std::string(what), m.str());
    }
    c.starts.push_back({v[0], v[1]});
    headings.push_back(v.size() == 3 ? v[2] : 0.0);
    any_heading = any_heading || v.size() == 3;
    ++index;
    pos = end + 1;
  }
  if (any_heading) c.start_headings = headings;
  c.robot_count = static_cast<int>(c.starts.size());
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
  const Reader r(name, root, "", {"map", "robots", "strategy", "geodesic", "seed", "limits", "output"});
  Scenario s;
  if (const auto map = r.get<std::string>("map", "a map file path")) {
    s.map_path = std::filesystem::path(*map);
    if (s.map_path.is_relative()) s.map_path = base_dir / s.map_path;
  }
  if (r.has("robots")) readRobots(name, r.node("robots"), s.config);
  if (r.has("strategy")) readStrategy(name, r.node("strategy"), s.config);
  if (r.has("geodesic")) s.config.distance_mode = yaml::readDistanceMode(name, r.node("geodesic"), "geodesic");
  if (const auto seed = r.get<unsigned long long>("seed", "a non-negative whole number")) s.config.seed = *seed;
  if (r.has("limits")) yaml::readLimits(name, r.node("limits"), "limits", s.config);
  if (r.has("output")) {
    const Reader o(name, r.node("output"), "output", {"dir"});
    if (const auto d = o.get<std::string>("dir", "a directory path")) s.output_dir = std::filesystem::path(*d);
  }
  if (const Status st = validateConfig(s.config); !st) throw InputError(std::string(name), st.error().message);
  return s;
}

Scenario loadScenario(const std::filesystem::path& path) {
  return parseScenario(readFileText(path), path.string(), path.parent_path());
}

}  // namespace dc::io
