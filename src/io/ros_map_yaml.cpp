// map_server YAML metadata: strict parsing, formatting, and loading of the referenced image.
// Key set and meanings follow the map_server wiki (wiki.ros.org/map_server, "YAML format") and
// nav2_map_server's loadMapYaml (negate read as an integer, else as a bool; mode optional).

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "discoverage/core/closest_name.hpp"
#include "discoverage/io/errors.hpp"
#include "discoverage/io/read_file.hpp"
#include "discoverage/io/ros_map.hpp"
#include "number_text.hpp"

namespace dc::io {
namespace {

constexpr std::array<std::string_view, 7> kKeys = {
    "image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"};
constexpr std::array<std::string_view, 6> kRequired = {
    "image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh"};

int lineOf(const YAML::Node& node) { return node.Mark().is_null() ? 0 : node.Mark().line + 1; }
int columnOf(const YAML::Node& node) {
  return node.Mark().is_null() ? 0 : node.Mark().column + 1;
}

std::string keyList() {
  std::string s;
  for (std::string_view k : kKeys) {
    if (!s.empty()) s += ", ";
    s += k;
  }
  return s;
}

class YamlReader {
 public:
  explicit YamlReader(const std::string& name) : name_(name) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& message) const {
    throw InputError(name_, message, lineOf(at), columnOf(at));
  }

  double number(const YAML::Node& value, std::string_view key) const {
    if (!value.IsScalar()) fail(value, "'" + std::string(key) + "' must be a number");
    const std::optional<double> v = detail::parseFiniteDouble(value.Scalar());
    if (!v)
      fail(value, "'" + std::string(key) + "' must be a finite number, got '" + value.Scalar() +
                      "'");
    return *v;
  }

  double threshold(const YAML::Node& value, std::string_view key) const {
    const double v = number(value, key);
    if (v < 0.0 || v > 1.0)
      fail(value, "'" + std::string(key) + "' must be in [0, 1], got " + value.Scalar());
    return v;
  }

  bool negate(const YAML::Node& value) const {
    if (value.IsScalar()) {
      const std::string& s = value.Scalar();
      if (s == "0") return false;
      if (s == "1") return true;
      bool b = false;
      if (YAML::convert<bool>::decode(value, b)) return b;
    }
    fail(value, "'negate' must be 0, 1, false or true, got '" +
                    (value.IsScalar() ? value.Scalar() : std::string("a non-scalar")) + "'");
  }

 private:
  const std::string& name_;
};

YAML::Node parseDocument(std::string_view text, const std::string& name) {
  try {
    return YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    // e.msg is the bare reason; e.what() repeats the position in yaml-cpp's own format.
    throw InputError(name, "YAML syntax error: " + e.msg, e.mark.is_null() ? 0 : e.mark.line + 1,
                     e.mark.is_null() ? 0 : e.mark.column + 1);
  }
}

}  // namespace

std::string_view toString(RosMapMode mode) {
  switch (mode) {
    case RosMapMode::Scale: return "scale";
    case RosMapMode::Raw: return "raw";
    case RosMapMode::Trinary:
    default: return "trinary";
  }
}

RosMapMetadata parseRosMapYaml(std::string_view yaml_text, const std::string& name) {
  const YAML::Node root = parseDocument(yaml_text, name);
  const YamlReader r(name);
  if (!root.IsMap())
    throw InputError(name, "expected a YAML mapping with the keys " + keyList(),
                     root.IsDefined() && !root.IsNull() ? lineOf(root) : 0);

  RosMapMetadata m;
  std::vector<std::string> seen;
  YAML::Node free_node, occupied_node;
  for (const auto& entry : root) {
    const YAML::Node& key_node = entry.first;
    const YAML::Node& value = entry.second;
    if (!key_node.IsScalar()) r.fail(key_node, "keys must be plain names");
    const std::string key = key_node.Scalar();
    if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end()) {
      r.fail(key_node, "unknown key '" + key + "'; expected keys: " + keyList() +
                           didYouMean(key, kKeys));
    }
    if (std::find(seen.begin(), seen.end(), key) != seen.end())
      r.fail(key_node, "duplicate key '" + key + "'");
    seen.push_back(key);

    if (key == "image") {
      if (!value.IsScalar() || value.Scalar().empty())
        r.fail(value, "'image' must be a non-empty file path");
      m.image = value.Scalar();
    } else if (key == "resolution") {
      m.resolution = r.number(value, key);
      if (!(m.resolution >= kMinResolution && m.resolution <= kMaxResolution))
        r.fail(value, "'resolution' must be from 1e-06 to 1e+06 [m per pixel], got " + value.Scalar());
    } else if (key == "origin") {
      if (!value.IsSequence() || value.size() != 3)
        r.fail(value, "'origin' must be a list [x, y, yaw] of 3 numbers");
      m.origin = {r.number(value[0], "origin x"), r.number(value[1], "origin y")};
      if (std::abs(m.origin.x) > kMaxOriginMagnitude || std::abs(m.origin.y) > kMaxOriginMagnitude)
        r.fail(value, "'origin' must lie within 1e9 m of (0, 0) in x and y");
      if (r.number(value[2], "origin yaw") != 0.0)
        r.fail(value[2], "'origin' yaw must be 0: rotated maps are not supported (got " +
                             value[2].Scalar() + " rad; see docs/conventions.md)");
    } else if (key == "negate") {
      m.negate = r.negate(value);
    } else if (key == "occupied_thresh") {
      m.occupied_thresh = r.threshold(value, key);
      occupied_node = value;
    } else if (key == "free_thresh") {
      m.free_thresh = r.threshold(value, key);
      free_node = value;
    } else if (key == "mode") {
      const std::string s = value.IsScalar() ? value.Scalar() : std::string();
      if (s == "trinary") m.mode = RosMapMode::Trinary;
      else if (s == "scale") m.mode = RosMapMode::Scale;
      else if (s == "raw") m.mode = RosMapMode::Raw;
      else r.fail(value, "'mode' must be trinary, scale or raw, got '" + s + "'");
    }
  }
  for (std::string_view k : kRequired)
    if (std::find(seen.begin(), seen.end(), k) == seen.end())
      throw InputError(name, "missing required key '" + std::string(k) + "'");
  if (!(m.free_thresh < m.occupied_thresh))
    r.fail(free_node, "'free_thresh' (" + free_node.Scalar() +
                          ") must be smaller than 'occupied_thresh' (" + occupied_node.Scalar() +
                          ")");
  return m;
}

std::string formatRosMapYaml(const RosMapMetadata& m) {
  YAML::Emitter image;
  image << m.image;  // quotes the path when it needs quoting
  using detail::formatDouble;
  std::string out;
  out += "image: " + std::string(image.c_str()) + "\n";
  out += "mode: " + std::string(toString(m.mode)) + "\n";
  out += "resolution: " + formatDouble(m.resolution) + "\n";
  out += "origin: [" + formatDouble(m.origin.x) + ", " + formatDouble(m.origin.y) + ", 0]\n";
  out += std::string("negate: ") + (m.negate ? "1" : "0") + "\n";
  out += "occupied_thresh: " + formatDouble(m.occupied_thresh) + "\n";
  out += "free_thresh: " + formatDouble(m.free_thresh) + "\n";
  return out;
}

RosMap loadRosMapFile(const std::filesystem::path& yaml_path, const SizeCheck& check) {
  const std::string name = yaml_path.string();
  RosMap result;
  result.metadata = parseRosMapYaml(readFileText(yaml_path), name);
  const std::filesystem::path image(result.metadata.image);
  result.image_path = image.is_absolute() ? image : yaml_path.parent_path() / image;

  std::vector<std::uint8_t> bytes;
  try {
    bytes = readFileBytes(result.image_path);
  } catch (const InputError& e) {
    throw InputError(name, "cannot read the image '" + result.metadata.image + "' named here: " +
                               e.what());
  }
  const Image8 decoded = decodeImage(bytes, result.image_path.string(), check);
  result.map = rosImageToTruthMap(decoded, result.metadata);
  return result;
}

}  // namespace dc::io
