// Pixel interpretation of map_server occupancy images.
//
// Sources for the rules (looked up, not guessed):
//  * ROS 1 map_server, src/image_loader.cpp (loadMapFromFile) and the map_server wiki page
//    (wiki.ros.org/map_server, "Value Interpretation"): occ = (255 - color_avg) / 255 where
//    color_avg is the mean of the pixel's channels; with negate, occ = color_avg / 255;
//    occ > occupied_thresh -> occupied (100), occ < free_thresh -> free (0), otherwise unknown.
//  * ROS 2 nav2_map_server, src/map_io.cpp (loadMapFromFile) and docs.ros.org MapMode:
//    the mean is taken over R, G, B (a gray image counts as R = G = B); in trinary mode an alpha
//    channel, when present, is averaged in as a fourth channel (opaque = 255); in scale mode any
//    pixel that is not fully opaque is unknown; in raw mode the value round(mean of R, G, B) is
//    the cell value itself, 0..100 occupancy percent, >= 101 unknown, and negate is not applied.
// The comparisons are strict, so p exactly equal to a threshold is unknown, as in map_server.
// Where map_server would produce a graded value (scale between the thresholds, raw 1..99) a
// TruthMap has no such state; those cells are thresholded like trinary (so they become Void
// between the thresholds).

#include <cassert>
#include <cmath>

#include "discoverage/io/errors.hpp"
#include "discoverage/io/pgm.hpp"
#include "discoverage/io/png.hpp"
#include "discoverage/io/ros_map.hpp"

namespace dc::io {
namespace {

Truth threshold(double p, const RosMapMetadata& m) {
  if (p > m.occupied_thresh) return Truth::Obstacle;
  if (p < m.free_thresh) return Truth::Free;
  return Truth::Void;
}

}  // namespace

Truth classifyRosPixel(const std::uint8_t* pixel, int channels, const RosMapMetadata& metadata) {
  assert(channels >= 1 && channels <= 4);
  const bool has_alpha = channels == 2 || channels == 4;
  const int alpha = has_alpha ? pixel[channels - 1] : 255;
  // Sum over R, G, B; a gray sample stands for three equal colour channels.
  const int colour_sum = channels >= 3 ? pixel[0] + pixel[1] + pixel[2] : 3 * pixel[0];

  switch (metadata.mode) {
    case RosMapMode::Raw: {
      const long value = std::lround(colour_sum / 3.0);
      if (value > 100) return Truth::Void;
      return threshold(static_cast<double>(value) / 100.0, metadata);
    }
    case RosMapMode::Scale: {
      if (alpha != 255) return Truth::Void;
      const double mean = colour_sum / 3.0;
      return threshold(metadata.negate ? mean / 255.0 : (255.0 - mean) / 255.0, metadata);
    }
    case RosMapMode::Trinary:
    default: {
      const double mean = has_alpha ? (colour_sum + alpha) / 4.0 : colour_sum / 3.0;
      return threshold(metadata.negate ? mean / 255.0 : (255.0 - mean) / 255.0, metadata);
    }
  }
}

TruthMap rosImageToTruthMap(const Image8& image, const RosMapMetadata& metadata) {
  assert(image.width > 0 && image.height > 0 && image.channels >= 1 && image.channels <= 4);
  assert(image.pixels.size() ==
         static_cast<std::size_t>(image.width) * image.height * image.channels);
  TruthMap map{GridGeometry{image.width, image.height, metadata.resolution, metadata.origin},
               Grid<Truth>(image.width, image.height, Truth::Void)};
  for (int row = 0; row < image.height; ++row) {
    const int y = image.height - 1 - row;  // image row 0 is the top of the map
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* px =
          image.pixels.data() +
          (static_cast<std::size_t>(row) * image.width + x) * image.channels;
      map.cells.at(x, y) = classifyRosPixel(px, image.channels, metadata);
    }
  }
  return map;
}

Image8 decodeImage(std::span<const std::uint8_t> bytes, const std::string& name,
                   const SizeCheck& check) {
  if (isPng(bytes)) return decodePng(bytes, name, check);
  if (bytes.size() >= 2 && bytes[0] == 'P') return decodePgm(bytes, name, check);
  throw InputError(name, "unsupported image format: expected a PGM (P2/P5) or PNG file");
}

}  // namespace dc::io
