#pragma once
// Naive line-of-sight reference for the tests: the definition of include/discoverage/core/
// line_of_sight.hpp checked square by square, with no traversal logic to get wrong.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "discoverage/core/grid.hpp"

namespace dc::test {

// Naive reference for line of sight: does the closed segment [a, b] (grid units) touch the closed
// unit square of cell (x, y)? Liang-Barsky clipping.
inline bool segmentTouchesSquare(Vec2 a, Vec2 b, int x, int y) {
  double t0 = 0.0, t1 = 1.0;
  const double d[2] = {b.x - a.x, b.y - a.y};
  const double p0[2] = {a.x, a.y};
  const double lo[2] = {static_cast<double>(x), static_cast<double>(y)};
  for (int k = 0; k < 2; ++k) {
    const double hi = lo[k] + 1.0;
    if (d[k] == 0.0) {
      if (p0[k] < lo[k] || p0[k] > hi) return false;
      continue;
    }
    double ta = (lo[k] - p0[k]) / d[k];
    double tb = (hi - p0[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

// Every blocking cell and every cell outside the map (one ring suffices) is tested.
inline bool naiveClear(const Grid<std::uint8_t>& g, Vec2 a, Vec2 b) {
  const Cell ca{static_cast<int>(std::floor(a.x)), static_cast<int>(std::floor(a.y))};
  const Cell cb{static_cast<int>(std::floor(b.x)), static_cast<int>(std::floor(b.y))};
  if (!g.contains(ca) || !g.contains(cb)) return false;
  for (int y = -1; y <= g.height(); ++y)
    for (int x = -1; x <= g.width(); ++x) {
      if (Cell{x, y} == ca || Cell{x, y} == cb) continue;
      if (g.contains(x, y) && !g.at(x, y)) continue;
      if (segmentTouchesSquare(a, b, x, y)) return false;
    }
  return true;
}

}  // namespace dc::test
