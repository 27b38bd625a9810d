#pragma once
// Writing truth maps: map_server PGM + YAML pairs and text maps. All writes are atomic.

#include <cstdint>
#include <filesystem>

#include "discoverage/core/cell_state.hpp"
#include "discoverage/io/image.hpp"

namespace dc::io {

/// Pixel values of a written map_server image (map_saver's trinary conventions).
inline constexpr std::uint8_t kPgmOccupied = 0;
inline constexpr std::uint8_t kPgmFree = 254;
inline constexpr std::uint8_t kPgmUnknown = 205;  ///< also used for Truth::Void

/// The map as a 1-channel occupancy image, top row first: Obstacle 0, Free 254, Void 205.
Image8 truthMapToImage(const TruthMap& map);

/// Writes `map` as a map_server pair: the image `<stem>.pgm` (P5) next to `yaml_path`, and the
/// YAML at `yaml_path` naming it by its relative file name, with negate 0, occupied_thresh 0.65,
/// free_thresh 0.196 and mode trinary, so loadRosMapFile(yaml_path).map == map. The image is
/// written first, so the YAML never names a missing image. Throws OutputError on failure.
void saveRosMap(const TruthMap& map, const std::filesystem::path& yaml_path);

/// Writes `map` as a text map (see text_map.hpp). Throws OutputError on failure.
void saveTextMap(const TruthMap& map, const std::filesystem::path& path);

}  // namespace dc::io
