#pragma once
// A decoded 8-bit raster image as the image decoders return it.

#include <cstdint>
#include <vector>

namespace dc::io {

/// 8-bit image, rows stored TOP row first (file order, unlike Grid), channels interleaved.
/// channels: 1 = gray, 2 = gray + alpha, 3 = RGB, 4 = RGBA. Alpha 255 = opaque.
struct Image8 {
  int width = 0;
  int height = 0;
  int channels = 1;
  std::vector<std::uint8_t> pixels;  ///< width * height * channels bytes

  bool hasAlpha() const { return channels == 2 || channels == 4; }
  /// Channel c of the pixel in image column x, image row y (0 = top).
  std::uint8_t at(int x, int y, int c = 0) const {
    return pixels[(static_cast<std::size_t>(y) * width + x) * channels + c];
  }

  friend bool operator==(const Image8&, const Image8&) = default;
};

}  // namespace dc::io
