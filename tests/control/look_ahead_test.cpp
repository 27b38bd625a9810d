#include "discoverage/control/look_ahead.hpp"

#include <gtest/gtest.h>

#include "discoverage/core/line_of_sight.hpp"

namespace dc {
namespace {

// 10 x 5 cells of 0.5 m from (-1, 2); a wall in column 6 (world x 2.0 .. 2.5).
struct Walled {
  GridGeometry g{10, 5, 0.5, {-1.0, 2.0}};
  Grid<std::uint8_t> blocking{10, 5, 0};
  Walled() {
    for (int y = 0; y < 5; ++y) blocking.at(6, y) = 1;
  }
};

TEST(ClearLookAhead, KeepsAClearGoalAndStopsBeforeAWall) {
  Walled w;
  const Vec2 from{0.25, 3.25};
  EXPECT_EQ(clearLookAhead(w.blocking, w.g, from, {1.75, 3.25}), (Vec2{1.75, 3.25}));
  // Through the wall to x = 3.5: pulled back to its face at x = 2.0, on the same ray.
  const Vec2 c = clearLookAhead(w.blocking, w.g, from, {3.5, 3.25});
  EXPECT_NEAR(c.y, 3.25, 1e-12);
  EXPECT_LT(c.x, 2.0);
  EXPECT_GT(c.x, 2.0 - 1e-6);
  EXPECT_TRUE(segmentClear(w.blocking, w.g, from, c));
  // Off the grid: pulled back inside.
  const Vec2 off = clearLookAhead(w.blocking, w.g, from, {0.25, 10.0});
  EXPECT_LT(off.y, 4.5);
  EXPECT_GT(off.y, 4.5 - 1e-6);
  // Standing next to the wall facing it: no clear part beyond the own cell's face.
  const Vec2 at = clearLookAhead(w.blocking, w.g, {1.9, 3.25}, {3.0, 3.25});
  EXPECT_GE(at.x, 1.9);
  EXPECT_LT(at.x, 2.0);
}

}  // namespace
}  // namespace dc
