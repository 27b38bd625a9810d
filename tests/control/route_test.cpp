#include "discoverage/control/route.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <random>

#include "discoverage/core/line_of_sight.hpp"
#include "../test_maps.hpp"

namespace dc {
namespace {

// 10 x 6 cells of 1 m; a wall at x 4..5 from y = 2 up, a gap below it at y 1..2.
struct Walled {
  Grid<std::uint8_t> blocking = test::drawMask({
      "##########",
      "#...#....#",
      "#...#....#",
      "#...#....#",
      "#........#",
      "##########",
  });
  Grid<std::uint8_t> traversable = test::invertMask(blocking);
  GridGeometry g{10, 6, 1.0, {0.0, 0.0}};
  RouteScratch scratch;
  std::optional<RouteLeg> leg(Vec2 from, Vec2 to) {
    return routeLeg(traversable, blocking, g, from, to, DistanceMode::Octile, scratch);
  }
};

TEST(RouteLeg, GoesStraightToAVisiblePlace) {
  Walled w;
  const auto l = w.leg({2.5, 3.5}, {3.5, 4.5});
  ASSERT_TRUE(l);
  EXPECT_DOUBLE_EQ(l->heading, std::atan2(1.0, 1.0));
  EXPECT_DOUBLE_EQ(l->leg, std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(l->length, l->leg);
  const auto here = w.leg({2.5, 3.5}, {2.5, 3.5});
  ASSERT_TRUE(here);
  EXPECT_EQ(here->leg, 0.0);
  EXPECT_EQ(here->length, 0.0);
}

TEST(RouteLeg, GoesAroundAWallThroughTheGap) {
  Walled w;
  const auto l = w.leg({2.5, 3.5}, {6.5, 3.5});
  ASSERT_TRUE(l);
  // Down and to the right, toward the gap under the wall, not straight through it.
  EXPECT_LT(l->heading, 0.0);
  EXPECT_GT(l->heading, -std::acos(0.0));
  EXPECT_GT(l->length, 4.0 + 1.0);
  EXPECT_GT(l->leg, 0.0);
  EXPECT_LT(l->leg, l->length);
}

TEST(RouteLeg, NothingForAPlaceOffTheGridOrUnreachable) {
  Walled w;
  EXPECT_FALSE(w.leg({2.5, 3.5}, {12.0, 3.5}));
  EXPECT_FALSE(w.leg({2.5, 3.5}, {-0.5, 3.5}));
  EXPECT_FALSE(w.leg({2.5, 3.5}, {4.5, 3.5}));  // inside the wall
  w.traversable.at(4, 1) = 0;                  // close the gap
  w.blocking.at(4, 1) = 1;
  EXPECT_FALSE(w.leg({2.5, 3.5}, {6.5, 3.5}));
}

// 8-connected without corner cutting, like the geodesic search.
bool naiveReachable(const Grid<std::uint8_t>& t, Cell a, Cell b) {
  Grid<std::uint8_t> seen(t.width(), t.height(), 0);
  std::deque<Cell> q{a};
  seen.at(a.x, a.y) = 1;
  while (!q.empty()) {
    const Cell c = q.front();
    q.pop_front();
    if (c.x == b.x && c.y == b.y) return true;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const Cell n{c.x + dx, c.y + dy};
        if (!t.contains(n.x, n.y) || !t.at(n.x, n.y) || seen.at(n.x, n.y)) continue;
        if (dx != 0 && dy != 0 && (!t.at(c.x + dx, c.y) || !t.at(c.x, c.y + dy))) continue;
        seen.at(n.x, n.y) = 1;
        q.push_back(n);
      }
  }
  return false;
}

// Following the legs (at most 0.3 m at a time, as a robot driving them would) from random places
// on seeded random maps reaches every reachable goal through clear segments, never much longer
// than the geodesic distance; unreachable goals are exactly the naive search's.
TEST(RouteLeg, FollowingTheLegsReachesTheGoalOnRandomMaps) {
  const GridGeometry g{30, 20, 0.5, {-2.0, 1.0}};
  RouteScratch scratch;
  int reached = 0, unreachable = 0;
  for (std::uint32_t seed = 1; seed <= 40; ++seed) {
    const Grid<std::uint8_t> blocking = test::randomMask(30, 20, 0.38, seed);
    const Grid<std::uint8_t> traversable = test::invertMask(blocking);
    std::mt19937 rng(seed);
    const std::vector<Vec2> p = test::randomFreePoints(traversable, g, 2, rng);
    Vec2 at = p[0];
    const Vec2 goal = p[1];
    auto l = routeLeg(traversable, blocking, g, at, goal, DistanceMode::Octile, scratch);
    const bool naive = naiveReachable(traversable, g.cellAt(at), g.cellAt(goal));
    ASSERT_EQ(l.has_value(), naive) << "seed " << seed;
    if (!l) {
      ++unreachable;
      continue;
    }
    const double length = l->length;
    double walked = 0.0;
    for (int step = 0; step < 1000 && distance(at, goal) > 1e-9; ++step) {
      ASSERT_TRUE(l) << "seed " << seed << " lost the way at step " << step;
      const double d = std::min(l->leg, 0.3);
      const Vec2 next = at + d * unitVector(l->heading);
      ASSERT_TRUE(traversable.at(g.cellAt(next)) != 0) << "seed " << seed;
      ASSERT_TRUE(segmentClear(blocking, g, at, next)) << "seed " << seed;
      walked += d;
      at = l->leg <= 0.3 && l->leg == l->length ? goal : next;  // the last leg ends on the goal
      l = routeLeg(traversable, blocking, g, at, goal, DistanceMode::Octile, scratch);
    }
    EXPECT_LE(distance(at, goal), 1e-9) << "seed " << seed;
    EXPECT_LE(walked, 1.1 * length + 2.0 * g.resolution) << "seed " << seed;
    ++reached;
  }
  EXPECT_GT(reached, 10);
  EXPECT_GT(unreachable, 0);
}

}  // namespace
}  // namespace dc
