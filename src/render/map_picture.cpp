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

constexpr int kMargin = 12;        // [px] around the map
constexpr int kStripHeight = 34;   // [px] scale bar and legend below the map
constexpr int kTitleHeight = 30;   // [px] title strip above the map
constexpr double kTitleFontPx = 16.0;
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

void drawCells(cairo_t* cr, const MapScene& s, const MapStyle& style, const MapLayout& l) {
  const GridGeometry& geo = s.belief->geometry();
  // The tint of each robot colour, mixed once per picture rather than once per cell (large maps).
  // With one robot the partition is the whole map: no tint, so that free space stays white.
  std::vector<std::uint32_t> tints;
  if (style.partition && s.owner && s.robot_count >= 2)
    for (int k = 0; k < kRobotColourCount; ++k)
      tints.push_back(toHex(mix(hexColour(colours::kFree), robotColour(k), kTintAmount)));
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
  setColour(cr, colours::kInk);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, l.map_left - 0.5, l.map_top - 0.5, l.map_width + 1.0, l.map_height + 1.0);
  cairo_stroke(cr);
}

void drawRobots(cairo_t* cr, const MapScene& s, const MapStyle& style, const Frame& f) {
  if (s.robot_count <= 0 || s.trajectory.empty()) return;
  const auto n = static_cast<std::size_t>(s.robot_count);
  assert(s.trajectory.size() % n == 0);
  const std::size_t iterations = s.trajectory.size() / n;
  const double lw = std::clamp(f.layout.cell_px * 0.3, 1.5, 3.0);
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
      cairo_set_line_width(cr, 1.2);
      const double dash[] = {5.0, 3.0};
      cairo_set_dash(cr, dash, 2, 0.0);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0.0);
    }
    if (style.trajectories && iterations > 1) {
      const Vec2 start = s.trajectory[r].position;
      cairo_move_to(cr, f.x(start.x), f.y(start.y));
      for (std::size_t k = 1; k < iterations; ++k) {
        const Vec2 p = s.trajectory[k * n + r].position;
        cairo_line_to(cr, f.x(p.x), f.y(p.y));
      }
      setColour(cr, colour);
      cairo_set_line_width(cr, lw);
      cairo_stroke(cr);
      // Start: a hollow ring in the robot's colour.
      cairo_arc(cr, f.x(start.x), f.y(start.y), std::max(style.min_robot_px * 0.6, lw * 1.5), 0.0, 2.0 * M_PI);
      setColour(cr, colours::kFree);
      cairo_fill_preserve(cr);
      setColour(cr, colour);
      cairo_set_line_width(cr, lw);
      cairo_stroke(cr);
    }
  }
  // Bodies last, so that no trajectory or disk covers a robot.
  for (std::size_t r = 0; r < n; ++r) {
    const RobotState& now = s.trajectory[(iterations - 1) * n + r];
    const double cx = f.x(now.position.x), cy = f.y(now.position.y);
    // At least min_robot_px and a third of a cell, so robots stay visible on coarse and fine maps.
    const double body = std::max({s.robot_radius * f.px_per_m(), style.min_robot_px, 0.35 * f.layout.cell_px});
    cairo_arc(cr, cx, cy, body, 0.0, 2.0 * M_PI);
    setColour(cr, robotColour(static_cast<int>(r)));
    cairo_fill_preserve(cr);
    setColour(cr, colours::kInk);
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
    // Heading: a line from the centre past the rim (y flips between world and picture).
    const double hx = std::cos(now.heading), hy = -std::sin(now.heading);
    cairo_move_to(cr, cx, cy);
    cairo_line_to(cr, cx + hx * body * 2.0, cy + hy * body * 2.0);
    cairo_set_line_width(cr, 2.5);
    cairo_stroke(cr);
  }
  cairo_restore(cr);
}

// The title, shortened with "..." until it fits the picture's width.
void drawTitle(cairo_t* cr, const std::string& title, const MapLayout& l) {
  detail::setFont(cr, kTitleFontPx, true);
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
  detail::drawText(cr, text, l.map_left, l.map_top - kTitleHeight / 2.0 - 2.0, 0.0, 0.5);
}

void drawStrip(cairo_t* cr, const MapScene& s, const MapStyle& style, const MapLayout& l, double px_per_m) {
  const double map_width_m = l.map_width / px_per_m;
  const double bar_m = detail::niceLengthAtMost(map_width_m / 4.0);
  const double bar_px = bar_m * px_per_m;
  const double y = l.map_top + l.map_height + 18.0;
  const double x0 = l.map_left;
  setColour(cr, colours::kInk);
  cairo_set_line_width(cr, 2.0);
  cairo_move_to(cr, x0, y - 4.0);
  cairo_line_to(cr, x0, y + 4.0);
  cairo_move_to(cr, x0, y);
  cairo_line_to(cr, x0 + bar_px, y);
  cairo_move_to(cr, x0 + bar_px, y - 4.0);
  cairo_line_to(cr, x0 + bar_px, y + 4.0);
  cairo_stroke(cr);
  detail::setFont(cr, 13.0);
  const std::string label = detail::formatLength(bar_m);
  detail::drawText(cr, label, x0 + bar_px + 6.0, y, 0.0, 0.5);
  double used = x0 + bar_px + 6.0 + detail::measure(cr, label).width + 24.0;

  // Legend of the cell colours, right-aligned, only as far as it fits.
  struct Item {
    std::string name;
    std::uint32_t colour;
    bool robot = false;  // a disc swatch instead of a square
  };
  std::vector<Item> items;
  if (style.robot_legend && s.robot_count >= 2 && !s.trajectory.empty())
    for (int r = 0; r < s.robot_count; ++r) items.push_back({"robot " + std::to_string(r + 1), toHex(robotColour(r)), true});
  for (const Item& it : std::initializer_list<Item>{{"unknown", colours::kUnknown},
                                                    {"free", colours::kFree},
                                                    {"frontier", colours::kFrontier},
                                                    {"obstacle", colours::kObstacle}})
    items.push_back(it);
  if (s.truth && std::find(s.truth->begin(), s.truth->end(), Truth::Void) != s.truth->end())
    items.push_back({"outside", colours::kVoid});
  const double swatch = 11.0, gap = 6.0, spacing = 14.0;
  double total = 0.0;
  for (const Item& it : items) total += swatch + gap + detail::measure(cr, it.name).width + spacing;
  total -= spacing;
  double x = l.map_left + l.map_width - total;
  if (x < used) return;
  for (const Item& it : items) {
    if (it.robot)
      cairo_arc(cr, x + swatch / 2, y, swatch / 2, 0.0, 2.0 * M_PI);
    else
      cairo_rectangle(cr, x + 0.5, y - swatch / 2 + 0.5, swatch, swatch);
    setColour(cr, it.colour);
    cairo_fill_preserve(cr);
    setColour(cr, colours::kInk);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
    x += swatch + gap;
    detail::drawText(cr, it.name, x, y, 0.0, 0.5);
    x += detail::measure(cr, it.name).width + spacing;
  }
}

void draw(cairo_t* cr, const MapScene& scene, const MapStyle& style, const MapLayout& layout) {
  drawCells(cr, scene, style, layout);
  const Frame f{scene.belief->geometry(), layout};
  drawRobots(cr, scene, style, f);
  if (style.scale_bar) drawStrip(cr, scene, style, layout, f.px_per_m());
  if (!style.title.empty()) drawTitle(cr, style.title, layout);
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

MapLayout mapLayout(const GridGeometry& geometry, const MapStyle& style) {
  assert(geometry.width > 0 && geometry.height > 0);
  assert(style.min_cell_px >= 1 && style.max_cell_px >= style.min_cell_px);
  const int longer = std::max(geometry.width, geometry.height);
  MapLayout l;
  l.cell_px = std::clamp(style.max_image_px / longer, style.min_cell_px, style.max_cell_px);
  l.map_left = kMargin;
  l.map_top = kMargin + (style.title.empty() ? 0 : kTitleHeight);
  l.map_width = geometry.width * l.cell_px;
  l.map_height = geometry.height * l.cell_px;
  l.width = l.map_width + 2 * kMargin;
  l.height = l.map_top + l.map_height + kMargin + (style.scale_bar ? kStripHeight - kMargin / 2 : 0);
  return l;
}

EncodedImage renderMap(const MapScene& scene, ImageFormat format, const MapStyle& style) {
  checkScene(scene);
  const MapLayout layout = mapLayout(scene.belief->geometry(), style);
  Canvas canvas(format, layout.width, layout.height);
  draw(canvas.cr(), scene, style, layout);
  return canvas.finish();
}

Raster renderMapRaster(const MapScene& scene, const MapStyle& style) {
  checkScene(scene);
  const MapLayout layout = mapLayout(scene.belief->geometry(), style);
  Canvas canvas(layout.width, layout.height);
  draw(canvas.cr(), scene, style, layout);
  return canvas.pixels();
}

}  // namespace dc::render
