#include "discoverage/io/sweep.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>

#include "discoverage/io/errors.hpp"
#include "config_yaml.hpp"
#include "yaml_strict.hpp"
#include "discoverage/io/read_file.hpp"
#include "number_text.hpp"

namespace dc::io {
namespace {

using yaml::checkKeys;
using yaml::fail;
using yaml::number;
using yaml::scalar;
using yaml::whole;

// A scalar or a non-empty list of scalars, as the list of its nodes.
std::vector<YAML::Node> items(std::string_view file, const YAML::Node& n, std::string_view key) {
  if (n.IsScalar()) return {n};
  if (!n.IsSequence() || n.size() == 0)
    fail(file, n, key, "expected a value or a non-empty list of values");
  std::vector<YAML::Node> out;
  for (const auto& item : n) out.push_back(item);
  return out;
}

bool validName(std::string_view s) {
  if (s.empty()) return false;
  for (const char ch : s)
    if (!((ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
          ch == '.' || ch == '-'))
      return false;
  return true;
}

void readMaps(std::string_view file, const YAML::Node& n, const std::filesystem::path& base,
              Sweep& s) {
  if (!n.IsSequence() || n.size() == 0)
    fail(file, n, "maps", "expected a non-empty list of map files");
  std::set<std::string> names;
  for (const auto& item : n) {
    std::string path, name;
    // yaml-cpp nodes alias: assigning to a copy of `item` would overwrite `item`, hence no
    // reassignment.
    const YAML::Node name_node = item.IsMap() && item["name"] ? item["name"] : item;
    if (item.IsMap()) {
      checkKeys(file, item, "maps", {"file", "name"});
      if (!item["file"]) fail(file, item, "maps.file", "missing (the map file)");
      path = scalar<std::string>(file, item["file"], "maps.file", "a map file path");
      if (item["name"]) {
        name = scalar<std::string>(file, name_node, "maps.name", "a name");
        if (!validName(name))
          fail(file, name_node, "maps.name", "use letters, digits, '.' and '-' only");
      }
    } else {
      path = scalar<std::string>(file, item, "maps", "a map file path or {file: ..., name: ...}");
    }
    if (name.empty()) {
      for (const char ch : std::filesystem::path(path).stem().string())
        name += validName(std::string_view(&ch, 1)) ? ch : '-';
      if (name.empty())
        fail(file, item, "maps", "cannot derive a name from '" + path + "'; add name:");
    }
    if (!names.insert(name).second)
      fail(file, name_node, "maps",
           "two maps are named '" + name + "'; give one a different name:");
    std::filesystem::path p(path);
    if (p.is_relative()) p = base / p;
    s.spec.maps.push_back(name);
    s.map_paths.push_back(p);
  }
}

void readStrategies(std::string_view file, const YAML::Node& n, SweepSpec& spec) {
  if (!n.IsSequence() || n.size() == 0)
    fail(file, n, "strategies", "expected a non-empty list of strategies");
  std::set<std::string> labels;
  for (const auto& item : n) {
    if (item.IsMap() && !item["name"])
      fail(file, item, "strategies.name", "missing (e.g. name: discoverage)");
    const YAML::Node name_node = item.IsMap() ? item["name"] : item;
    const std::string name =
        scalar<std::string>(file, name_node, "strategies.name", "a strategy name");
    const std::optional<StrategyInfo> info = findStrategy(name);
    if (!info) fail(file, name_node, "strategies.name", makeStrategy(name, {}).error().message);

    // Each tunable with its values (as numbers and as label text), in file order.
    struct Axis {
      std::string key;
      std::vector<std::pair<double, std::string>> values;
    };
    std::vector<Axis> axes;
    if (item.IsMap()) {
      for (const auto& kv : item) {
        const std::string key = yaml::key(file, kv.first, "strategies");
        if (key == "name") continue;
        const std::string qualified = "strategies." + key;
        const ParameterSpec* tunable = nullptr;
        for (const auto& p : info->parameters)
          if (p.name == key) tunable = &p;
        if (!tunable) fail(file, kv.first, qualified, makeStrategy(name, {{key, 0.0}}).error().message);
        Axis axis{key, {}};
        for (const YAML::Node& v : items(file, kv.second, qualified)) {
          const double value = yaml::parameterValue(file, v, qualified, *tunable);
          if (const auto built = makeStrategy(name, {{key, value}}); !built)
            fail(file, v, qualified, built.error().message);
          const bool word = !tunable->zero_word.empty() && v.IsScalar() && v.Scalar() == tunable->zero_word;
          axis.values.emplace_back(value, word ? std::string(tunable->zero_word) : detail::formatDouble(value));
        }
        axes.push_back(std::move(axis));
      }
    }
    // Cartesian product, first key outermost: an odometer over the axes.
    std::vector<std::size_t> pos(axes.size(), 0);
    while (true) {
      StrategyVariant v;
      v.name = name;
      v.label = name;
      for (std::size_t a = 0; a < axes.size(); ++a) {
        const auto& [value, text] = axes[a].values[pos[a]];
        v.parameters.emplace_back(axes[a].key, value);
        v.label += (a == 0 ? "(" : ",") + axes[a].key + "=" + text;
      }
      if (!axes.empty()) v.label += ")";
      if (!labels.insert(v.label).second)
        fail(file, item, "strategies", "variant '" + v.label + "' is listed twice");
      spec.strategies.push_back(std::move(v));
      std::size_t a = axes.size();
      while (a > 0 && ++pos[a - 1] == axes[a - 1].values.size()) pos[--a] = 0;
      if (a == 0) break;
    }
  }
}

template <class T, class Read>
std::vector<T> list(std::string_view file, const YAML::Node& n, std::string_view key, Read read) {
  std::vector<T> out;
  for (const YAML::Node& item : items(file, n, key)) {
    const T v = read(item);
    for (const T& seen : out)
      if (seen == v) fail(file, item, key, "value listed twice");
    out.push_back(v);
  }
  return out;
}

// The comm section reads as in scenario files, except that range, loss and latency may be lists:
// the communication axes of the sweep. Each value is checked by the scenario reader itself.
void readCommAxes(std::string_view file, const YAML::Node& n, SweepSpec& spec) {
  CommConfig& c = spec.base.comm;
  YAML::Node scalars(YAML::NodeType::Map);
  if (n.IsMap())
    for (const auto& kv : n)
      if (const std::string k = kv.first.as<std::string>("");
          !(kv.second.IsSequence() && (k == "range" || k == "loss" || k == "latency")))
        scalars[kv.first] = kv.second;
  yaml::readComm(file, n.IsMap() ? scalars : n, "comm", c);
  auto axis = [&](const char* key, auto& values, auto member) {
    const YAML::Node v = n[key];
    if (!v) {
      values = {c.*member};
      return;
    }
    values.clear();
    for (const YAML::Node& item : items(file, v, std::string("comm.") + key)) {
      YAML::Node one(YAML::NodeType::Map);
      one[key] = item;
      CommConfig read = c;
      yaml::readComm(file, one, "comm", read);
      for (const auto& seen : values)
        if (seen == read.*member) fail(file, item, std::string("comm.") + key, "value listed twice");
      values.push_back(read.*member);
    }
    if (c.model != CommModel::Limited && (values.size() > 1 || values[0] != CommConfig{}.*member))
      fail(file, v, std::string("comm.") + key,
           "is read under model: limited only; add model: limited to the comm section");
    c.*member = values[0];
  };
  axis("range", spec.comm_ranges, &CommConfig::range);
  axis("loss", spec.comm_losses, &CommConfig::loss);
  axis("latency", spec.comm_latencies, &CommConfig::latency);
}

}  // namespace

Sweep parseSweep(std::string_view yaml_text, std::string_view name,
                 const std::filesystem::path& base_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::ParserException& e) {
    throw InputError(std::string(name), "YAML syntax error: " + e.msg, e.mark.line + 1,
                     e.mark.column + 1);
  }
  if (!root.IsDefined() || root.IsNull())
    throw InputError(std::string(name), "the sweep file is empty");
  if (root.IsMap())
    for (const char* moved : {"robot_radius", "dynamics", "unicycle"})
      if (const YAML::Node n = root[moved])
        fail(name, n, moved,
             std::string("moved under robots: (robots: {") +
                 (std::string_view(moved) == "robot_radius" ? "radius" : moved) +
                 ": ...}), as in scenario files");
  checkKeys(name, root, "",
            {"maps", "strategies", "team_sizes", "ranges", "speeds", "starts", "seed", "robots",
             "geodesic", "limits", "comm"});
  for (const char* key : {"maps", "strategies", "team_sizes"})
    if (!root[key]) throw InputError(std::string(name), std::string(key) + ": missing (required)");
  Sweep s;
  SweepSpec& spec = s.spec;
  readMaps(name, root["maps"], base_dir, s);
  readStrategies(name, root["strategies"], spec);
  spec.team_sizes = list<int>(name, root["team_sizes"], "team_sizes", [&](const YAML::Node& n) {
    return whole(name, n, "team_sizes", 1, 100000);
  });
  spec.ranges = {spec.base.sensor_range};
  spec.speeds = {spec.base.speed};
  if (root["ranges"])
    spec.ranges = list<double>(name, root["ranges"], "ranges", [&](const YAML::Node& n) {
      return number(name, n, "ranges", false);
    });
  if (root["speeds"])
    spec.speeds = list<double>(name, root["speeds"], "speeds", [&](const YAML::Node& n) {
      return number(name, n, "speeds", false);
    });
  for (const double speed : spec.speeds)
    for (const double range : spec.ranges)
      if (speed > range)
        fail(name, root["speeds"] ? root["speeds"] : root["ranges"], "speeds",
             "speed " + detail::formatDouble(speed) + " m per iteration exceeds the sensing range " +
                 detail::formatDouble(range) + " m: a robot would pass cells it never senses");
  if (root["starts"]) spec.starts = whole(name, root["starts"], "starts", 1, 1'000'000);
  if (root["seed"])
    spec.seed =
        scalar<unsigned long long>(name, root["seed"], "seed", "a non-negative whole number");
  SimConfig& c = spec.base;
  if (const YAML::Node robots = root["robots"]) {
    // Team size, range and speed are the sweep's axes (team_sizes, ranges, speeds).
    checkKeys(name, robots, "robots", {"dynamics", "radius", "unicycle"});
    yaml::readRobotMotion(name, robots, "robots", c);
  }
  if (const YAML::Node g = root["geodesic"]) c.distance_mode = yaml::readDistanceMode(name, g, "geodesic");
  if (const YAML::Node l = root["limits"]) yaml::readLimits(name, l, "limits", c);
  if (const YAML::Node m = root["comm"]) readCommAxes(name, m, spec);
  if (const Status valid = validateConfig(c); !valid) throw InputError(std::string(name), valid.error().message);
  // Checked with a division so that the product cannot overflow.
  std::size_t runs = 1;
  for (const std::size_t factor :
       {spec.maps.size(), spec.strategies.size(), spec.team_sizes.size(), spec.ranges.size(),
        spec.speeds.size(), static_cast<std::size_t>(spec.starts)}) {
    if (runs > kMaxSweepRuns / factor)
      throw InputError(std::string(name),
                       "the sweep has more than " + std::to_string(kMaxSweepRuns) + " runs");
    runs *= factor;
  }
  for (const std::size_t factor :
       {spec.comm_ranges.size(), spec.comm_losses.size(), spec.comm_latencies.size()}) {
    if (runs > kMaxSweepRuns / factor)
      throw InputError(std::string(name),
                       "the sweep has more than " + std::to_string(kMaxSweepRuns) + " runs");
    runs *= factor;
  }
  // Ids join names with '_'; map names cannot hold '_', so distinct parameters give distinct ids
  // (variant slugs differ when labels differ in anything but the characters the slug replaces).
  const std::vector<RunSpec> expanded = expandSweep(spec);
  std::set<std::string> ids;
  for (const RunSpec& r : expanded)
    if (!ids.insert(r.id).second)
      throw InputError(std::string(name),
                       "two runs would share the id '" + r.id + "'; rename a strategy variant");
  return s;
}

Sweep loadSweep(const std::filesystem::path& path) {
  return parseSweep(readFileText(path), path.string(), path.parent_path());
}

}  // namespace dc::io
