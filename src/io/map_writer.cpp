#include "discoverage/io/map_writer.hpp"

#include <cassert>

#include "discoverage/io/atomic_file.hpp"
#include "discoverage/io/pgm.hpp"
#include "discoverage/io/ros_map.hpp"
#include "discoverage/io/text_map.hpp"

namespace dc::io {

Image8 truthMapToImage(const TruthMap& map) {
  const GridGeometry& g = map.geometry;
  assert(map.cells.width() == g.width && map.cells.height() == g.height);
  Image8 image{g.width, g.height, 1, std::vector<std::uint8_t>(static_cast<std::size_t>(g.width) *
                                                               g.height)};
  for (int y = 0; y < g.height; ++y) {
    const int row = g.height - 1 - y;  // image row 0 is the top of the map
    for (int x = 0; x < g.width; ++x) {
      const Truth t = map.cells.at(x, y);
      image.pixels[static_cast<std::size_t>(row) * g.width + x] =
          t == Truth::Obstacle ? kPgmOccupied : (t == Truth::Free ? kPgmFree : kPgmUnknown);
    }
  }
  return image;
}

void saveRosMap(const TruthMap& map, const std::filesystem::path& yaml_path) {
  std::filesystem::path image_path = yaml_path;
  image_path.replace_extension(".pgm");
  RosMapMetadata meta;
  meta.image = image_path.filename().string();
  meta.resolution = map.geometry.resolution;
  meta.origin = map.geometry.origin;
  meta.negate = false;
  meta.occupied_thresh = 0.65;
  meta.free_thresh = 0.196;
  meta.mode = RosMapMode::Trinary;
  writeFileAtomic(image_path, encodePgm(truthMapToImage(map)));
  writeFileAtomic(yaml_path, formatRosMapYaml(meta));
}

void saveTextMap(const TruthMap& map, const std::filesystem::path& path) {
  writeFileAtomic(path, formatTextMap(map));
}

}  // namespace dc::io
