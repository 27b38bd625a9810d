#include "discoverage/core/line_of_sight.hpp"

#include <cmath>
#include <limits>

namespace dc {

bool segmentClear(BlockingView blocking, Vec2 a, Vec2 b) {
  const Cell ca{static_cast<int>(std::floor(a.x)), static_cast<int>(std::floor(a.y))};
  const Cell cb{static_cast<int>(std::floor(b.x)), static_cast<int>(std::floor(b.y))};
  if (!blocking.contains(ca) || !blocking.contains(cb)) return false;

  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const int step_x = dx > 0 ? 1 : (dx < 0 ? -1 : 0);
  const int step_y = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
  // A segment lying on a grid line touches the squares on both sides of that line.
  const bool on_vertical_line = step_x == 0 && a.x == std::floor(a.x);
  const bool on_horizontal_line = step_y == 0 && a.y == std::floor(a.y);

  auto blocked = [&](int x, int y) {
    if (!blocking.contains(x, y)) return true;
    if ((x == ca.x && y == ca.y) || (x == cb.x && y == cb.y)) return false;
    return blocking.at(x, y) != 0;
  };
  auto touched = [&](int x, int y) {
    return blocked(x, y) || (on_vertical_line && blocked(x - 1, y)) ||
           (on_horizontal_line && blocked(x, y - 1));
  };
  // An end point on a grid line or vertex touches the squares that meet there.
  auto endTouches = [&](Vec2 e, Cell c) {
    const bool on_x = e.x == std::floor(e.x);
    const bool on_y = e.y == std::floor(e.y);
    return (on_x && touched(c.x - 1, c.y)) || (on_y && touched(c.x, c.y - 1)) ||
           (on_x && on_y && touched(c.x - 1, c.y - 1));
  };
  if (endTouches(a, ca) || endTouches(b, cb)) return false;

  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Parameter t along the segment at which the next grid line is crossed, computed from the start
  // point every time so that rounding does not accumulate along long rays.
  auto nextT = [](double start, double delta, int cell, int step) {
    if (step == 0) return kInf;
    const double boundary = step > 0 ? cell + 1.0 : static_cast<double>(cell);
    return (boundary - start) / delta;
  };
  int x = ca.x;
  int y = ca.y;
  if (touched(x, y)) return false;
  while (x != cb.x || y != cb.y) {
    const double tx = nextT(a.x, dx, x, step_x);
    const double ty = nextT(a.y, dy, y, step_y);
    if (tx > 1.0 && ty > 1.0) break;  // rounding at the far end: b's cell is reached
    if (tx == ty) {
      // Through a vertex: the two side squares are touched too.
      if (touched(x + step_x, y) || touched(x, y + step_y)) return false;
      x += step_x;
      y += step_y;
    } else if (tx < ty) {
      x += step_x;
    } else {
      y += step_y;
    }
    if (touched(x, y)) return false;
  }
  return true;
}

}  // namespace dc
