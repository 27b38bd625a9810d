#pragma once
// Internal: a Cairo drawing target for one picture in any ImageFormat, collecting the encoded
// bytes in memory, plus small drawing helpers shared by the renderers.

#include <cairo.h>

#include <string_view>

#include "discoverage/render/colours.hpp"
#include "discoverage/render/image.hpp"

namespace dc::render::detail {

class Canvas {
 public:
  /// A width x height px target. For Png an ARGB image surface, for Svg/Pdf a vector stream
  /// surface; the background is filled with colours::kBackground.
  Canvas(ImageFormat format, int width, int height);
  /// An image surface whose pixels can be read back (Raster) instead of encoded.
  Canvas(int width, int height);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  cairo_t* cr() const { return cr_; }
  bool isRaster() const { return format_ == ImageFormat::Png || raster_only_; }
  /// Finishes the surface and returns the file bytes (not for the raster-only constructor).
  EncodedImage finish();
  /// Copies the pixels (raster-only constructor).
  Raster pixels();
  /// Replaces the pixels with `argb` (opaque, width x height, top row first; raster-only
  /// constructor), e.g. a cached layer to draw on.
  void setPixels(const std::vector<std::uint32_t>& argb);

 private:
  ImageFormat format_;
  bool raster_only_ = false;
  int width_, height_;
  std::vector<std::uint8_t> bytes_;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
};

void setColour(cairo_t* cr, Rgb c, double alpha = 1.0);
void setColour(cairo_t* cr, std::uint32_t hex, double alpha = 1.0);
/// Selects the sans font at `size_px`.
void setFont(cairo_t* cr, double size_px, bool bold = false);
/// Width and height [px] of `text` in the current font.
struct TextSize {
  double width;
  double ascent;
};
TextSize measure(cairo_t* cr, std::string_view text);
/// Draws `text` with its anchor at (x, y): ax, ay in {0, 0.5, 1} select left/centre/right and
/// top/middle/baseline-bottom of the text box (ascent-based).
void drawText(cairo_t* cr, std::string_view text, double x, double y, double ax, double ay);
/// Draws `text` rotated 90° counter-clockwise, centred at (x, y).
void drawTextVertical(cairo_t* cr, std::string_view text, double x, double y);

}  // namespace dc::render::detail
