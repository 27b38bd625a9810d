#include "discoverage/render/map_picture.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>
#include <vector>

#include "canvas.hpp"
#include "nice_number.hpp"

namespace dc::render {
namespace {

using detail::Canvas;
using detail::setColour;

// Sizes of a picture whose map area is at most kReadablePx on its longer side; larger pictures
// scale them by MapLayout::scale, so that the text, lines and robots keep the same share of the
// picture and stay readable when it is shown whole.
constexpr double kReadablePx = 1000.0;
constexpr double kMargin = 12.0;        // [px] around the map
constexpr double kTitleHeight = 30.0;   // [px] title strip above the map
constexpr double kTitleFontPx = 16.0;
constexpr double kStripFontPx = 13.0;   // scale bar label and legend
constexpr double kFirstRowPx = 18.0;    // [px] map bottom to the centre of the strip's first row
constexpr double kRowPx = 20.0;         // [px] between legend rows
constexpr double kBelowLastRowPx = 22.0;  // [px] centre of the last row to the picture's bottom
constexpr double kTintAmount = 0.22;

struct Frame {
  const GridGeometry& geo;
  const MapLayout& layout;
  double px_per_m() const { return layout.cell_px / geo.resolution; }
  double x(double wx) const { return layout.map_left + (wx - geo.origin.x) * px_per_m(); }
  double y(double wy) const {
    return layout.map_top + layout.map_height - (wy - geo.origin.y) * px_per_m();
  }
};

// `tints[k]` is free space owned by robot k; empty when free space is not tinted.
std::uint32_t cellColour(const MapScene& s, const std::vector<std::uint32_t>& tints, int i) {
  if (s.truth && (*s.truth)[i] == Truth::Void) return colours::kVoid;
  switch (s.belief->at(i)) {
    case Knowledge::Unknown: return colours::kUnknown;
    case Knowledge::Obstacle: return colours::kObstacle;
    case Knowledge::Free: break;
  }
  if (s.belief->isFrontier(i)) return colours::kFrontier;
  if (!tints.empty() && (*s.owner)[i] >= 0)
    return tints[static_cast<std::size_t>((*s.owner)[i] % static_cast<int>(tints.size()))];
  return colours::kFree;
}

// `tints[k]` for robot k's partition tint; empty when free space is not tinted.
std::vector<std::uint32_t> partitionTints(const MapScene& s, const MapStyle& style) {
  // The tint of each robot colour, mixed once per picture rather than once per cell (large maps).
  // With one robot the partition is the whole map: no tint, so that free space stays white.
  std::vector<std::uint32_t> tints;
  if (style.partition && s.owner && s.robot_count >= 2)
    for (int k = 0; k < kRobotColourCount; ++k)
      tints.push_back(toHex(mix(hexColour(colours::kFree), robotColour(k), kTintAmount)));
  return tints;
}

void drawCellRuns(cairo_t* cr, const MapScene& s, const MapStyle& style, const MapLayout& l) {
  const GridGeometry& geo = s.belief->geometry();
  const std::vector<std::uint32_t> tints = partitionTints(s, style);
  // Crisp cell edges in raster output (cells are whole pixels); vector output ignores this.
  cairo_save(cr);
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
  for (int y = 0; y < geo.height; ++y) {
    const int top = l.map_top + (geo.height - 1 - y) * l.cell_px;
    int x = 0;
    while (x < geo.width) {
      // Runs of equal colour keep vector files small.
      const std::uint32_t c = cellColour(s, tints, y * geo.width + x);
      int end = x + 1;
      while (end < geo.width && cellColour(s, tints, y * geo.width + end) == c) ++end;
      setColour(cr, c);
      cairo_rectangle(cr, l.map_left + x * l.cell_px, top, (end - x) * l.cell_px, l.cell_px);
      cairo_fill(cr);
      x = end;
    }
  }
  cairo_restore(cr);
}

void drawBorder(cairo_t* cr, const MapLayout& l) {
  setColour(cr, colours::kInk);
  const double border = std::round(l.scale);
  cairo_set_line_width(cr, border);
  cairo_rectangle(cr, l.map_left - border / 2, l.map_top - border / 2, l.map_width + border,
                  l.map_height + border);
  cairo_stroke(cr);
}

// Hollow rings of `body` px radius in the heard robot's colour (dashed when forgotten), the age
// in iterations above to the right; clipped to the map by the caller.
void drawHeard(cairo_t* cr, const MapScene& s, const Frame& f, double body, double lw) {
  const double k = f.layout.scale;
  for (const HeardMark& h : s.heard) {
    assert(h.robot >= 0 && h.robot < s.robot_count && h.age >= 0);
    const double cx = f.x(h.position.x), cy = f.y(h.position.y);
    cairo_arc(cr, cx, cy, body, 0.0, 2.0 * M_PI);
    setColour(cr, robotColour(h.robot));
    cairo_set_line_width(cr, lw);
    const double dash[] = {3.0 * k, 2.0 * k};
    if (h.forgotten) cairo_set_dash(cr, dash, 2, 0.0);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
    // On a light backing, so that the age stays readable over walls and trajectories.
    const std::string age = std::to_string(h.age);
    detail::setFont(cr, kStripFontPx * k * 0.9, true);
    const detail::TextSize size = detail::measure(cr, age);
    const double lx = cx + body * 0.8, ly = cy - body * 0.8, pad = 1.5 * k;
    cairo_rectangle(cr, lx - pad, ly - size.ascent - pad, size.width + 2 * pad, size.ascent + 2 * pad);
    setColour(cr, colours::kBackground, 0.8);
    cairo_fill(cr);
    setColour(cr, colours::kInk);
    detail::drawText(cr, age, lx, ly, 0.0, 1.0);
  }
}

void drawRobots(cairo_t* cr, const MapScene& s, const MapStyle& style, const Frame& f) {
  if (s.robot_count <= 0 || s.trajectory.empty()) return;
  const auto n = static_cast<std::size_t>(s.robot_count);
  assert(s.trajectory.size() % n == 0);
  const std::size_t iterations = s.trajectory.size() / n;
  const double k = f.layout.scale;
  const double lw = std::clamp(f.layout.cell_px * 0.3, 1.5, 3.0) * k;
  cairo_save(cr);
  cairo_rectangle(cr, f.layout.map_left, f.layout.map_top, f.layout.map_width, f.layout.map_height);
  cairo_clip(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (std::size_t r = 0; r < n; ++r) {
    const Rgb colour = robotColour(static_cast<int>(r));
    const RobotState& now = s.trajectory[(iterations - 1) * n + r];
    const double cx = f.x(now.position.x), cy = f.y(now.position.y);
    if (style.sensing_disks && s.sensor_range > 0.0) {
      cairo_arc(cr, cx, cy, s.sensor_range * f.px_per_m(), 0.0, 2.0 * M_PI);
      setColour(cr, colour, 0.10);
      cairo_fill_preserve(cr);
      setColour(cr, colour, 0.85);
      cairo_set_line_width(cr, 1.2 * k);
      const double dash[] = {5.0 * k, 3.0 * k};
      cairo_set_dash(cr, dash, 2, 0.0);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0.0);
    }
    if (style.trajectories && iterations > 1) {
      const Vec2 start = s.trajectory[r].position;
      cairo_move_to(cr, f.x(start.x), f.y(start.y));
      for (std::size_t it = 1; it < iterations; ++it) {
        const Vec2 p = s.trajectory[it * n + r].position;
        cairo_line_to(cr, f.x(p.x), f.y(p.y));
      }
      setColour(cr, colour);
      cairo_set_line_width(cr, lw);
      cairo_stroke(cr);
      // Start: a hollow ring in the robot's colour.
      cairo_arc(cr, f.x(start.x), f.y(start.y), std::max(style.min_robot_px * k * 0.6, lw * 1.5), 0.0, 2.0 * M_PI);
      setColour(cr, colours::kFree);
      cairo_fill_preserve(cr);
      setColour(cr, colour);
      cairo_set_line_width(cr, lw);
      cairo_stroke(cr);
    }
  }
  // At least min_robot_px and a third of a cell, so robots stay visible on coarse and fine maps.
  const double body =
      std::max({s.robot_radius * f.px_per_m(), style.min_robot_px * k, 0.35 * f.layout.cell_px});
  if (style.links)
    for (const RobotLink& link : s.links) {
      assert(link.a != link.b && link.a >= 0 && link.b >= 0 && link.a < s.robot_count && link.b < s.robot_count);
      const Vec2 a = s.trajectory[(iterations - 1) * n + static_cast<std::size_t>(link.a)].position;
      const Vec2 b = s.trajectory[(iterations - 1) * n + static_cast<std::size_t>(link.b)].position;
      cairo_move_to(cr, f.x(a.x), f.y(a.y));
      cairo_line_to(cr, f.x(b.x), f.y(b.y));
      setColour(cr, colours::kLink);
      cairo_set_line_width(cr, lw);
      cairo_stroke(cr);
    }
  if (style.heard) drawHeard(cr, s, f, body, lw);
  // Bodies last, so that no trajectory, link or disk covers a robot.
  for (std::size_t r = 0; r < n; ++r) {
    const RobotState& now = s.trajectory[(iterations - 1) * n + r];
    const double cx = f.x(now.position.x), cy = f.y(now.position.y);
    cairo_arc(cr, cx, cy, body, 0.0, 2.0 * M_PI);
    setColour(cr, robotColour(static_cast<int>(r)));
    cairo_fill_preserve(cr);
    setColour(cr, colours::kInk);
    cairo_set_line_width(cr, 1.5 * k);
    cairo_stroke(cr);
    // Heading: a line from the centre past the rim (y flips between world and picture).
    const double hx = std::cos(now.heading), hy = -std::sin(now.heading);
    cairo_move_to(cr, cx, cy);
    cairo_line_to(cr, cx + hx * body * 2.0, cy + hy * body * 2.0);
    cairo_set_line_width(cr, 2.5 * k);
    cairo_stroke(cr);
  }
  cairo_restore(cr);
}

// The title, shortened with "..." until it fits the picture's width.
void drawTitle(cairo_t* cr, const std::string& title, const MapLayout& l) {
  detail::setFont(cr, kTitleFontPx * l.scale, true);
  std::string text = title;
  const double room = l.width - 2.0 * l.map_left;
  while (text.size() > 3 && detail::measure(cr, text).width > room) {
    text.resize(text.size() - 4);
    // Do not leave half of a UTF-8 sequence before the ellipsis.
    while (!text.empty() && (static_cast<unsigned char>(text.back()) & 0xC0) == 0x80) text.pop_back();
    if (!text.empty() && static_cast<unsigned char>(text.back()) >= 0xC0) text.pop_back();
    text += "...";
  }
  setColour(cr, colours::kInk);
  detail::drawText(cr, text, l.map_left, l.map_top - (kTitleHeight / 2.0 + 2.0) * l.scale, 0.0, 0.5);
}

// The strip below the map: the scale bar with its label on the first row, and the legend of the
// robot and cell colours right-aligned after it when it fits there, else on rows of its own below,
// wrapped at the map's width.
enum class Swatch : std::uint8_t { Square, Disc, Line, Ring };

struct LegendItem {
  std::string name;
  std::uint32_t colour;
  Swatch swatch = Swatch::Square;
  double x = 0.0;      // [px] left edge of the swatch
  int row = 0;
};

struct Strip {
  double bar_m = 0.0;
  double bar_px = 0.0;
  std::string label;
  std::vector<LegendItem> items;
  int rows = 1;
};

double swatchPx(double scale) { return 11.0 * scale; }

// Lays the strip out for a map area of `l` (width, left and scale set) at `px_per_m`, measuring
// text with `cr`'s font machinery.
Strip planStrip(cairo_t* cr, const MapScene& s, const MapStyle& style, const MapLayout& l, double px_per_m) {
  Strip strip;
  const double k = l.scale;
  strip.bar_m = detail::niceLengthAtMost(l.map_width / px_per_m / 4.0);
  strip.bar_px = strip.bar_m * px_per_m;
  strip.label = detail::formatLength(strip.bar_m);
  detail::setFont(cr, kStripFontPx * k);
  const double used = l.map_left + strip.bar_px + 6.0 * k + detail::measure(cr, strip.label).width + 24.0 * k;

  if (style.robot_legend && s.robot_count >= 2 && !s.trajectory.empty())
    for (int r = 0; r < s.robot_count; ++r)
      strip.items.push_back({"robot " + std::to_string(r + 1), toHex(robotColour(r)), Swatch::Disc});
  for (const auto& [name, colour] : std::initializer_list<std::pair<const char*, std::uint32_t>>{
           {"unknown", colours::kUnknown}, {"free", colours::kFree},
           {"frontier", colours::kFrontier}, {"obstacle", colours::kObstacle}})
    strip.items.push_back({name, colour});
  if (s.truth && std::find(s.truth->begin(), s.truth->end(), Truth::Void) != s.truth->end())
    strip.items.push_back({"outside", colours::kVoid});
  if (style.links && !s.links.empty() && !s.trajectory.empty())
    strip.items.push_back({"link", colours::kLink, Swatch::Line});
  if (style.heard && !s.heard.empty() && !s.trajectory.empty())
    strip.items.push_back({"last heard (age)", colours::kInk, Swatch::Ring});

  const double swatch = swatchPx(k), gap = 6.0 * k, spacing = 14.0 * k;
  std::vector<double> widths;
  double total = -spacing;
  for (const LegendItem& it : strip.items) {
    widths.push_back(swatch + gap + detail::measure(cr, it.name).width);
    total += widths.back() + spacing;
  }
  const double right = l.map_left + l.map_width;
  if (right - total >= used) {
    double x = right - total;
    for (std::size_t i = 0; i < strip.items.size(); ++i) {
      strip.items[i].x = x;
      x += widths[i] + spacing;
    }
    return strip;
  }
  // Rows of their own, left-aligned; an item wider than the map gets a row alone.
  double x = l.map_left;
  int row = 1;
  for (std::size_t i = 0; i < strip.items.size(); ++i) {
    if (x > l.map_left && x + widths[i] > right) {
      x = l.map_left;
      ++row;
    }
    strip.items[i].x = x;
    strip.items[i].row = row;
    x += widths[i] + spacing;
  }
  strip.rows = row + 1;
  return strip;
}

double rowY(const MapLayout& l, int row) {
  return l.map_top + l.map_height + (kFirstRowPx + row * kRowPx) * l.scale;
}

void drawStrip(cairo_t* cr, const Strip& strip, const MapLayout& l) {
  const double k = l.scale;
  const double y = rowY(l, 0);
  const double x0 = l.map_left;
  setColour(cr, colours::kInk);
  cairo_set_line_width(cr, 2.0 * k);
  cairo_move_to(cr, x0, y - 4.0 * k);
  cairo_line_to(cr, x0, y + 4.0 * k);
  cairo_move_to(cr, x0, y);
  cairo_line_to(cr, x0 + strip.bar_px, y);
  cairo_move_to(cr, x0 + strip.bar_px, y - 4.0 * k);
  cairo_line_to(cr, x0 + strip.bar_px, y + 4.0 * k);
  cairo_stroke(cr);
  detail::setFont(cr, kStripFontPx * k);
  detail::drawText(cr, strip.label, x0 + strip.bar_px + 6.0 * k, y, 0.0, 0.5);

  const double swatch = swatchPx(k), gap = 6.0 * k;
  for (const LegendItem& it : strip.items) {
    const double iy = rowY(l, it.row);
    switch (it.swatch) {
      case Swatch::Line:
        cairo_move_to(cr, it.x, iy);
        cairo_line_to(cr, it.x + swatch, iy);
        setColour(cr, it.colour);
        cairo_set_line_width(cr, 3.0 * k);
        cairo_stroke(cr);
        break;
      case Swatch::Ring:
        cairo_arc(cr, it.x + swatch / 2, iy, swatch / 2 - k, 0.0, 2.0 * M_PI);
        setColour(cr, it.colour);
        cairo_set_line_width(cr, 2.0 * k);
        cairo_stroke(cr);
        break;
      case Swatch::Disc:
      case Swatch::Square:
        if (it.swatch == Swatch::Disc)
          cairo_arc(cr, it.x + swatch / 2, iy, swatch / 2, 0.0, 2.0 * M_PI);
        else
          cairo_rectangle(cr, it.x + 0.5, iy - swatch / 2 + 0.5, swatch, swatch);
        setColour(cr, it.colour);
        cairo_fill_preserve(cr);
        setColour(cr, colours::kInk);
        cairo_set_line_width(cr, k);
        cairo_stroke(cr);
        break;
    }
    setColour(cr, colours::kInk);
    detail::drawText(cr, it.name, it.x + swatch + gap, iy, 0.0, 0.5);
  }
}

// The layout without the strip's height, and the strip.
MapLayout mapArea(const GridGeometry& geometry, const MapStyle& style) {
  assert(geometry.width > 0 && geometry.height > 0);
  assert(style.min_cell_px >= 1 && style.max_cell_px >= style.min_cell_px);
  const int longer = std::max(geometry.width, geometry.height);
  MapLayout l;
  l.cell_px = std::clamp(style.max_image_px / longer, style.min_cell_px, style.max_cell_px);
  l.map_width = geometry.width * l.cell_px;
  l.map_height = geometry.height * l.cell_px;
  l.scale = std::max(1.0, std::max(l.map_width, l.map_height) / kReadablePx);
  const int margin = static_cast<int>(std::lround(kMargin * l.scale));
  l.map_left = margin;
  l.map_top = margin + (style.title.empty() ? 0 : static_cast<int>(std::lround(kTitleHeight * l.scale)));
  l.width = l.map_width + 2 * margin;
  l.height = l.map_top + l.map_height + margin;
  return l;
}

struct Plan {
  MapLayout layout;
  Strip strip;
};

Plan plan(const MapScene& scene, const MapStyle& style) {
  Plan p{mapArea(scene.belief->geometry(), style), {}};
  if (!style.scale_bar) return p;
  // Text is measured on a scratch surface, the same for every format, so that the layout does not
  // depend on the output format.
  cairo_surface_t* scratch = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  cairo_t* cr = cairo_create(scratch);
  const double px_per_m = p.layout.cell_px / scene.belief->geometry().resolution;
  p.strip = planStrip(cr, scene, style, p.layout, px_per_m);
  cairo_destroy(cr);
  cairo_surface_destroy(scratch);
  const MapLayout& l = p.layout;
  p.layout.height = static_cast<int>(std::ceil(rowY(l, p.strip.rows - 1) + kBelowLastRowPx * l.scale));
  return p;
}

// Everything above the cells.
void drawOverCells(cairo_t* cr, const MapScene& scene, const MapStyle& style, const Plan& p) {
  drawBorder(cr, p.layout);
  const Frame f{scene.belief->geometry(), p.layout};
  drawRobots(cr, scene, style, f);
  if (style.scale_bar) drawStrip(cr, p.strip, p.layout);
  if (!style.title.empty()) drawTitle(cr, style.title, p.layout);
}

void draw(cairo_t* cr, const MapScene& scene, const MapStyle& style, const Plan& p) {
  drawCellRuns(cr, scene, style, p.layout);
  drawOverCells(cr, scene, style, p);
}

bool sameLayout(const MapLayout& a, const MapLayout& b) {
  return a.cell_px == b.cell_px && a.map_left == b.map_left && a.map_top == b.map_top &&
         a.map_width == b.map_width && a.map_height == b.map_height && a.width == b.width &&
         a.height == b.height && a.scale == b.scale;
}

void checkScene(const MapScene& s) {
  assert(s.belief);
  [[maybe_unused]] const GridGeometry& geo = s.belief->geometry();
  assert(!s.truth || (s.truth->width() == geo.width && s.truth->height() == geo.height));
  assert(!s.owner || (s.owner->width() == geo.width && s.owner->height() == geo.height));
  assert(s.trajectory.empty() || (s.robot_count > 0 && s.trajectory.size() % s.robot_count == 0));
  (void)s;
}

}  // namespace

MapLayout mapLayout(const MapScene& scene, const MapStyle& style) {
  checkScene(scene);
  return plan(scene, style).layout;
}

MapLayout mapLayout(const GridGeometry& geometry, const MapStyle& style) {
  const BeliefMap unknown(geometry);
  MapScene scene;
  scene.belief = &unknown;
  return mapLayout(scene, style);
}

EncodedImage renderMap(const MapScene& scene, ImageFormat format, const MapStyle& style) {
  checkScene(scene);
  const Plan p = plan(scene, style);
  Canvas canvas(format, p.layout.width, p.layout.height);
  draw(canvas.cr(), scene, style, p);
  return canvas.finish();
}

Raster renderMapRaster(const MapScene& scene, const MapStyle& style) {
  checkScene(scene);
  const Plan p = plan(scene, style);
  Canvas canvas(p.layout.width, p.layout.height);
  draw(canvas.cr(), scene, style, p);
  return canvas.pixels();
}

Raster renderMapRaster(const MapScene& scene, const MapStyle& style, MapCellCache& cache) {
  checkScene(scene);
  const Plan p = plan(scene, style);
  const MapLayout& l = p.layout;
  const GridGeometry& geo = scene.belief->geometry();
  const auto cells = static_cast<std::size_t>(geo.cellCount());
  const std::vector<std::uint32_t> tints = partitionTints(scene, style);
  if (!sameLayout(cache.layout, l) || cache.colour.size() != cells) {
    Canvas cells_only(l.width, l.height);
    drawCellRuns(cells_only.cr(), scene, style, l);
    cache.layout = l;
    cache.pixels = cells_only.pixels().argb;
    cache.colour.resize(cells);
    for (std::size_t i = 0; i < cells; ++i) cache.colour[i] = cellColour(scene, tints, static_cast<int>(i));
  } else {
    // Cells are whole blocks of cell_px pixels of one opaque colour: a changed cell is a block
    // filled again, the same pixels drawCellRuns draws.
    for (std::size_t i = 0; i < cells; ++i) {
      const std::uint32_t c = cellColour(scene, tints, static_cast<int>(i));
      if (c == cache.colour[i]) continue;
      cache.colour[i] = c;
      const int x = static_cast<int>(i) % geo.width, y = static_cast<int>(i) / geo.width;
      const int left = l.map_left + x * l.cell_px, top = l.map_top + (geo.height - 1 - y) * l.cell_px;
      for (int py = top; py < top + l.cell_px; ++py)
        std::fill_n(cache.pixels.begin() + static_cast<std::ptrdiff_t>(py) * l.width + left, l.cell_px,
                    0xFF000000u | c);
    }
  }
  Canvas canvas(l.width, l.height);
  canvas.setPixels(cache.pixels);
  drawOverCells(canvas.cr(), scene, style, p);
  return canvas.pixels();
}

}  // namespace dc::render
