#pragma once
// ROS map_server maps: a YAML metadata file naming an occupancy image (PGM or PNG).
//
// YAML keys (all required except `mode`; any other key is an error, so typos are caught):
//   image:           path of the image, relative to the YAML file's directory or absolute
//   resolution:      cell edge length [m], finite and > 0
//   origin:          [x, y, yaw], world pose [m, m, rad] of the lower-left pixel; yaw must be 0
//                    (rotated maps are not supported, see docs/conventions.md)
//   negate:          0 / 1 (or false / true): swap the white = free / black = occupied meaning
//   occupied_thresh: in [0, 1]
//   free_thresh:     in [0, 1], < occupied_thresh
//   mode:            trinary (default) | scale | raw
//
// Pixel interpretation (map_server semantics, see ros_image.cpp and docs/map-formats.md):
//   trinary/scale: p = (255 - v) / 255, or v / 255 with negate, v the mean of the colour channels;
//                  p > occupied_thresh -> Obstacle, p < free_thresh -> Free, otherwise Void.
//                  trinary averages alpha in with the colours; scale makes non-opaque pixels Void.
//   raw:           v (mean of the colour channels, negate ignored) is an occupancy percentage:
//                  0..100 is thresholded as p = v / 100, v >= 101 is unknown (Void).
// ROS "unknown" becomes Truth::Void: not part of the environment.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "discoverage/io/errors.hpp"
#include "discoverage/core/cell_state.hpp"
#include "discoverage/core/geometry.hpp"
#include "discoverage/io/image.hpp"

namespace dc::io {

enum class RosMapMode { Trinary, Scale, Raw };

/// "trinary", "scale" or "raw".
std::string_view toString(RosMapMode mode);

/// Everything in a map_server YAML file, kept so a map can be written back unchanged.
struct RosMapMetadata {
  std::string image;                 ///< image path exactly as written in the YAML
  double resolution = 0.05;          ///< [m]
  Vec2 origin{};                     ///< [m], lower-left corner of the map
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  RosMapMode mode = RosMapMode::Trinary;

  friend bool operator==(const RosMapMetadata&, const RosMapMetadata&) = default;
};

/// A loaded map_server map.
struct RosMap {
  TruthMap map;
  RosMapMetadata metadata;
  std::filesystem::path image_path;  ///< the image file actually read (resolved against the YAML)
};

/// Parses map_server YAML text; `name` is used in error messages. Validates every key and value
/// (see the header comment) and throws InputError naming `name`, the key and the line on error.
RosMapMetadata parseRosMapYaml(std::string_view yaml_text, const std::string& name);

/// map_server YAML text for `metadata` (numbers written so they parse back exactly).
std::string formatRosMapYaml(const RosMapMetadata& metadata);

/// Classifies one pixel with map_server's rules. `channels` is 1..4 as in Image8.
Truth classifyRosPixel(const std::uint8_t* pixel, int channels, const RosMapMetadata& metadata);

/// Converts an occupancy image (top row first) into a TruthMap (bottom row first) with the
/// metadata's resolution and origin.
TruthMap rosImageToTruthMap(const Image8& image, const RosMapMetadata& metadata);

/// Decodes a PGM (P2/P5) or PNG image, chosen by the leading bytes, not by the file name.
Image8 decodeImage(std::span<const std::uint8_t> bytes, const std::string& name,
                   const SizeCheck& check = {});

/// Loads a map_server map: reads the YAML at `yaml_path`, then the image it names. Throws
/// InputError (naming the YAML or the image file) if anything is missing or malformed.
RosMap loadRosMapFile(const std::filesystem::path& yaml_path, const SizeCheck& check = {});

}  // namespace dc::io
