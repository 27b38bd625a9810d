#pragma once
// Checks of encoded pictures: sizes from the file headers and PNG pixels decoded with Cairo.

#include <cairo.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "discoverage/render/image.hpp"

namespace dc::test {

inline bool isPng(const std::vector<std::uint8_t>& b) {
  static const std::uint8_t sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  return b.size() > 33 && std::memcmp(b.data(), sig, 8) == 0 && std::memcmp(b.data() + 12, "IHDR", 4) == 0;
}

inline std::uint32_t bigEndian32(const std::uint8_t* p) {
  return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3];
}

/// Width and height from the IHDR chunk.
inline std::pair<int, int> pngSize(const std::vector<std::uint8_t>& b) {
  return {static_cast<int>(bigEndian32(b.data() + 16)), static_cast<int>(bigEndian32(b.data() + 20))};
}

/// Decodes a PNG with Cairo's reader into 0xRRGGBB pixels, top row first.
inline render::Raster decodePng(const std::vector<std::uint8_t>& bytes) {
  struct Reader {
    const std::vector<std::uint8_t>* data;
    std::size_t pos = 0;
  } reader{&bytes};
  cairo_surface_t* s = cairo_image_surface_create_from_png_stream(
      [](void* closure, unsigned char* out, unsigned int length) {
        auto* r = static_cast<Reader*>(closure);
        if (r->pos + length > r->data->size()) return CAIRO_STATUS_READ_ERROR;
        std::memcpy(out, r->data->data() + r->pos, length);
        r->pos += length;
        return CAIRO_STATUS_SUCCESS;
      },
      &reader);
  render::Raster out;
  if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) {
    out.width = cairo_image_surface_get_width(s);
    out.height = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char* d = cairo_image_surface_get_data(s);
    out.argb.resize(static_cast<std::size_t>(out.width) * out.height);
    for (int y = 0; y < out.height; ++y)
      for (int x = 0; x < out.width; ++x) {
        std::uint32_t v;
        std::memcpy(&v, d + static_cast<std::ptrdiff_t>(y) * stride + x * 4, 4);
        out.argb[static_cast<std::size_t>(y) * out.width + x] = v & 0xFFFFFF;
      }
  }
  cairo_surface_destroy(s);
  return out;
}

inline std::string text(const std::vector<std::uint8_t>& b) { return {b.begin(), b.end()}; }

}  // namespace dc::test
