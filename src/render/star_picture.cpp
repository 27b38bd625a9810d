#include <algorithm>
#include <cassert>
#include <cmath>
#include <vector>

#include "canvas.hpp"
#include "discoverage/render/figures.hpp"

namespace dc::render {
namespace {

using detail::setColour;

// Map cells behind the star-transform panels, lightened so that paths and points stand out.
std::uint32_t fadedCell(Knowledge k) {
  switch (k) {
    case Knowledge::Unknown: return toHex(mix(hexColour(colours::kUnknown), hexColour(0xFFFFFF), 0.4));
    case Knowledge::Obstacle: return toHex(mix(hexColour(colours::kObstacle), hexColour(0xFFFFFF), 0.35));
    case Knowledge::Free: break;
  }
  return colours::kFree;
}

struct Panel {
  double left, top, ppm;  // [px], [px], [px/m]
  Vec2 world_min;         // lower-left corner of the world window [m]
  double height;          // [px]
  double x(double wx) const { return left + (wx - world_min.x) * ppm; }
  double y(double wy) const { return top + height - (wy - world_min.y) * ppm; }
};

}  // namespace

EncodedImage renderStarTransform(const StarScene& s, ImageFormat format, int width_px) {
  assert(s.belief && s.field && s.directions && s.path_stride >= 1);
  const GridGeometry& geo = s.belief->geometry();
  std::vector<Vec2> images;
  images.reserve(s.frontier.size());
  // The window: the robot, its frontier cells and their images, with some surroundings, so that
  // a small frontier in a large map stays readable.
  Vec2 lo = s.robot, hi = s.robot;
  auto grow = [&](Vec2 v) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y)};
  };
  for (int q : s.frontier) {
    const Vec2 img = starTransform(geo, s.robot, *s.field, *s.directions, q);
    images.push_back(img);
    grow(img);
    grow(geo.cellCentre(q));
  }
  const double margin_m = std::max(10.0 * geo.resolution, 0.15 * std::max(hi.x - lo.x, hi.y - lo.y));
  lo = {lo.x - margin_m, lo.y - margin_m};
  hi = {hi.x + margin_m, hi.y + margin_m};

  const double font = 15.0, gap = 16.0, title_h = 30.0;
  const double panel_w = (width_px - 3.0 * gap) / 2.0;
  const double ppm = panel_w / (hi.x - lo.x);
  const double panel_h = (hi.y - lo.y) * ppm;
  const int height = static_cast<int>(std::ceil(panel_h + title_h + 2.0 * gap));
  detail::Canvas canvas(format, width_px, height);
  cairo_t* cr = canvas.cr();
  const Panel panels[2] = {{gap, gap + title_h, ppm, lo, panel_h}, {2.0 * gap + panel_w, gap + title_h, ppm, lo, panel_h}};
  const double cell_px = geo.resolution * ppm;
  const double dot = std::max(1.6, cell_px * 0.45);
  const Rgb robot = robotColour(s.robot_colour);
  const Rgb frontier = hexColour(colours::kFrontier);

  for (int side = 0; side < 2; ++side) {
    const Panel& p = panels[side];
    cairo_save(cr);
    cairo_rectangle(cr, p.left, p.top, panel_w, panel_h);
    cairo_clip(cr);
    setColour(cr, colours::kFree);
    cairo_paint(cr);
    for (int y = 0; y < geo.height; ++y) {
      int x = 0;
      while (x < geo.width) {
        const std::uint32_t c = fadedCell(s.belief->at(y * geo.width + x));
        int end = x + 1;
        while (end < geo.width && fadedCell(s.belief->at(y * geo.width + end)) == c) ++end;
        if (c != colours::kFree) {
          const Vec2 a = geo.cellCentre(Cell{x, y});
          // Edges snapped to whole pixels: no hairline seams between neighbouring runs.
          const double l = std::round(p.x(a.x - geo.resolution / 2));
          const double t = std::round(p.y(a.y + geo.resolution / 2));
          const double r = std::round(p.x(a.x - geo.resolution / 2 + (end - x) * geo.resolution));
          const double b = std::round(p.y(a.y - geo.resolution / 2));
          cairo_rectangle(cr, l, t, r - l, b - t);
          setColour(cr, c);
          cairo_fill(cr);
        }
        x = end;
      }
    }
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_width(cr, 1.0);
    if (side == 0) {
      // Geodesic paths: parent chains from q back to the cell reached directly from p.
      for (std::size_t i = 0; i < s.frontier.size(); i += static_cast<std::size_t>(s.path_stride)) {
        int c = s.frontier[i];
        Vec2 w = geo.cellCentre(c);
        cairo_move_to(cr, p.x(w.x), p.y(w.y));
        for (int guard = 0; c >= 0 && guard < geo.cellCount(); ++guard) {
          w = geo.cellCentre(c);
          cairo_line_to(cr, p.x(w.x), p.y(w.y));
          c = s.field->parent(c);
        }
        cairo_line_to(cr, p.x(s.robot.x), p.y(s.robot.y));
      }
      setColour(cr, robot, 0.45);
      cairo_stroke(cr);
      for (int q : s.frontier) {
        const Vec2 w = geo.cellCentre(q);
        cairo_arc(cr, p.x(w.x), p.y(w.y), dot, 0.0, 2.0 * M_PI);
        setColour(cr, frontier);
        cairo_fill(cr);
      }
    } else {
      for (std::size_t i = 0; i < images.size(); i += static_cast<std::size_t>(s.path_stride)) {
        cairo_move_to(cr, p.x(s.robot.x), p.y(s.robot.y));
        cairo_line_to(cr, p.x(images[i].x), p.y(images[i].y));
      }
      setColour(cr, robot, 0.45);
      cairo_stroke(cr);
      for (int q : s.frontier) {
        const Vec2 w = geo.cellCentre(q);
        cairo_arc(cr, p.x(w.x), p.y(w.y), dot * 0.8, 0.0, 2.0 * M_PI);
        setColour(cr, frontier, 0.35);
        cairo_fill(cr);
      }
      for (Vec2 img : images) {
        cairo_arc(cr, p.x(img.x), p.y(img.y), dot, 0.0, 2.0 * M_PI);
        setColour(cr, robot);
        cairo_fill(cr);
      }
    }
    cairo_arc(cr, p.x(s.robot.x), p.y(s.robot.y), std::max(6.0, dot * 2.5), 0.0, 2.0 * M_PI);
    setColour(cr, robot);
    cairo_fill_preserve(cr);
    setColour(cr, colours::kInk);
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
    cairo_restore(cr);
    setColour(cr, colours::kInk);
    cairo_set_line_width(cr, 1.0);
    cairo_rectangle(cr, p.left, p.top, panel_w, panel_h);
    cairo_stroke(cr);
    detail::setFont(cr, font);
    detail::drawText(cr,
                     side == 0 ? "frontier cells q (orange) and their geodesic paths to p"
                               : "images q* = T_p(q): the paths straightened (star-shaped)",
                     p.left + panel_w / 2.0, gap + title_h / 2.0 - 4.0, 0.5, 0.5);
  }
  return canvas.finish();
}

}  // namespace dc::render
