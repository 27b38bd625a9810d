#include "discoverage/control/look_ahead.hpp"

#include <cassert>

#include "discoverage/core/line_of_sight.hpp"

namespace dc {
namespace {

bool reachable(const Grid<std::uint8_t>& blocking, const GridGeometry& g, Vec2 a, Vec2 b) {
  const Cell cb = g.cellAt(b);
  if (!g.contains(cb) || blocking.at(cb) != 0) return false;
  return segmentClear(blocking, g, a, b);
}

}  // namespace

Vec2 clearLookAhead(const Grid<std::uint8_t>& blocking, const GridGeometry& geometry, Vec2 position,
                    Vec2 goal) {
  assert(blocking.width() == geometry.width && blocking.height() == geometry.height);
  if (reachable(blocking, geometry, position, goal)) return goal;
  // A sub-segment touches a subset of the squares the segment touches, so clearance is monotone
  // along the ray (up to the end-cell rule) and bisection finds its end.
  const Vec2 ray = goal - position;
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 30; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (reachable(blocking, geometry, position, position + mid * ray))
      lo = mid;
    else
      hi = mid;
  }
  return position + lo * ray;
}

}  // namespace dc
