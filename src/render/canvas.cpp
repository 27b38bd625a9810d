#include "canvas.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <algorithm>
#include <cassert>
#include <cstring>
#include <string>

namespace dc::render::detail {
namespace {

cairo_status_t appendBytes(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(closure);
  out->insert(out->end(), data, data + length);
  return CAIRO_STATUS_SUCCESS;
}

// Cairo numbers SVG surfaces ("surface7") with a process-wide counter, so the same picture drawn
// twice in one process would differ; renumber them in order of appearance.
void renumberSvgSurfaces(std::vector<std::uint8_t>& bytes) {
  static constexpr std::string_view kKey = "surface";
  const std::string in(bytes.begin(), bytes.end());
  std::string out;
  out.reserve(in.size());
  std::vector<std::string> seen;
  std::size_t pos = 0;
  while (true) {
    const std::size_t hit = in.find(kKey, pos);
    if (hit == std::string::npos) break;
    std::size_t end = hit + kKey.size();
    while (end < in.size() && in[end] >= '0' && in[end] <= '9') ++end;
    const bool id = end > hit + kKey.size() && hit > 0 && (in[hit - 1] == '"' || in[hit - 1] == '#');
    out.append(in, pos, hit - pos);
    if (id) {
      const std::string number = in.substr(hit + kKey.size(), end - hit - kKey.size());
      auto it = std::find(seen.begin(), seen.end(), number);
      if (it == seen.end()) it = seen.insert(seen.end(), number);
      out += kKey;
      out += std::to_string(it - seen.begin() + 1);
    } else {
      out.append(in, hit, end - hit);
    }
    pos = end;
  }
  out.append(in, pos, std::string::npos);
  bytes.assign(out.begin(), out.end());
}

}  // namespace

Canvas::Canvas(ImageFormat format, int width, int height)
    : format_(format), width_(width), height_(height) {
  assert(width > 0 && height > 0);
  switch (format) {
    case ImageFormat::Png:
      surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
      break;
    case ImageFormat::Svg:
      surface_ = cairo_svg_surface_create_for_stream(appendBytes, &bytes_, width, height);
      cairo_svg_surface_set_document_unit(surface_, CAIRO_SVG_UNIT_PX);
      break;
    case ImageFormat::Pdf:
      surface_ = cairo_pdf_surface_create_for_stream(appendBytes, &bytes_, width, height);
      // A fixed creation date keeps PDF output byte-identical for identical input.
      cairo_pdf_surface_set_metadata(surface_, CAIRO_PDF_METADATA_CREATE_DATE, "2011-05-09T00:00:00");
      cairo_pdf_surface_set_metadata(surface_, CAIRO_PDF_METADATA_CREATOR, "discoverage");
      break;
  }
  assert(cairo_surface_status(surface_) == CAIRO_STATUS_SUCCESS);
  cr_ = cairo_create(surface_);
  setColour(cr_, colours::kBackground);
  cairo_paint(cr_);
}

Canvas::Canvas(int width, int height) : Canvas(ImageFormat::Png, width, height) { raster_only_ = true; }

Canvas::~Canvas() {
  if (cr_) cairo_destroy(cr_);
  if (surface_) cairo_surface_destroy(surface_);
}

EncodedImage Canvas::finish() {
  assert(!raster_only_ && cr_);
  cairo_destroy(cr_);
  cr_ = nullptr;
  if (format_ == ImageFormat::Png) {
    cairo_surface_flush(surface_);
    const cairo_status_t s = cairo_surface_write_to_png_stream(surface_, appendBytes, &bytes_);
    assert(s == CAIRO_STATUS_SUCCESS);
    (void)s;
  }
  cairo_surface_finish(surface_);
  assert(cairo_surface_status(surface_) == CAIRO_STATUS_SUCCESS);
  cairo_surface_destroy(surface_);
  surface_ = nullptr;
  if (format_ == ImageFormat::Svg) renumberSvgSurfaces(bytes_);
  return {std::move(bytes_), width_, height_};
}

Raster Canvas::pixels() {
  assert(raster_only_);
  cairo_surface_flush(surface_);
  Raster r{width_, height_, std::vector<std::uint32_t>(static_cast<std::size_t>(width_) * height_)};
  const unsigned char* data = cairo_image_surface_get_data(surface_);
  const int stride = cairo_image_surface_get_stride(surface_);
  for (int y = 0; y < height_; ++y) {
    // The background is opaque, so premultiplied ARGB equals straight ARGB here.
    std::memcpy(&r.argb[static_cast<std::size_t>(y) * width_], data + static_cast<std::ptrdiff_t>(y) * stride,
                static_cast<std::size_t>(width_) * 4);
  }
  return r;
}

void Canvas::setPixels(const std::vector<std::uint32_t>& argb) {
  assert(raster_only_ && argb.size() == static_cast<std::size_t>(width_) * height_);
  cairo_surface_flush(surface_);
  unsigned char* data = cairo_image_surface_get_data(surface_);
  const int stride = cairo_image_surface_get_stride(surface_);
  for (int y = 0; y < height_; ++y)
    std::memcpy(data + static_cast<std::ptrdiff_t>(y) * stride, &argb[static_cast<std::size_t>(y) * width_],
                static_cast<std::size_t>(width_) * 4);
  cairo_surface_mark_dirty(surface_);
}

void setColour(cairo_t* cr, Rgb c, double alpha) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }
void setColour(cairo_t* cr, std::uint32_t hex, double alpha) { setColour(cr, hexColour(hex), alpha); }

void setFont(cairo_t* cr, double size_px, bool bold) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_px);
}

TextSize measure(cairo_t* cr, std::string_view text) {
  const std::string s(text);
  cairo_text_extents_t te;
  cairo_text_extents(cr, s.c_str(), &te);
  cairo_font_extents_t fe;
  cairo_font_extents(cr, &fe);
  // Font ascent, not the glyphs' own, so labels line up whatever their letters.
  return {te.x_advance, fe.ascent * 0.8};
}

void drawText(cairo_t* cr, std::string_view text, double x, double y, double ax, double ay) {
  const TextSize size = measure(cr, text);
  const std::string s(text);
  cairo_move_to(cr, x - ax * size.width, y + (1.0 - ay) * size.ascent);
  cairo_show_text(cr, s.c_str());
  cairo_new_path(cr);
}

void drawTextVertical(cairo_t* cr, std::string_view text, double x, double y) {
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, -1.5707963267948966);
  drawText(cr, text, 0.0, 0.0, 0.5, 0.5);
  cairo_restore(cr);
}

}  // namespace dc::render::detail
