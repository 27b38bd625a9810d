#pragma once
// Output formats and in-memory results of the render layer. Renderers never open files: they
// return the encoded bytes, which io (dc::io::writeFileAtomic) or the apps write.

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace dc::render {

enum class ImageFormat : std::uint8_t {
  Png,  ///< raster, 8-bit RGBA (opaque)
  Svg,  ///< vector; width/height attributes in px (1 px = 1 unit of the picture's layout)
  Pdf,  ///< vector; one page of width x height points (1 pt = 1 px of the layout)
};

/// "png", "svg" or "pdf" (lower case) -> format; anything else -> nullopt.
std::optional<ImageFormat> parseImageFormat(std::string_view name);
/// File name extension without the dot: "png", "svg", "pdf".
std::string_view extension(ImageFormat format);

/// An encoded picture: the file's bytes and its size in layout pixels.
struct EncodedImage {
  std::vector<std::uint8_t> bytes;
  int width = 0;   ///< [px]
  int height = 0;  ///< [px]
};

/// An opaque raster in memory, top row first: pixel (x, y) is argb[y * width + x] = 0xFFRRGGBB.
struct Raster {
  int width = 0;
  int height = 0;
  std::vector<std::uint32_t> argb;

  std::uint32_t at(int x, int y) const { return argb[static_cast<std::size_t>(y) * width + x]; }
};

}  // namespace dc::render
