#include "discoverage/core/line_of_sight.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "naive_line_of_sight.hpp"
#include "test_maps.hpp"

namespace dc {
namespace {

using test::naiveClear;

TEST(LineOfSight, OpenRoomIsClear) {
  const auto g = test::drawMask({".....", ".....", "....."});
  EXPECT_TRUE(segmentClear(g, {0.5, 0.5}, {4.5, 2.5}));
  EXPECT_TRUE(segmentClear(g, {4.5, 2.5}, {0.5, 0.5}));
}

TEST(LineOfSight, WallBlocksAndTargetCellItselfDoesNot) {
  const auto g = test::drawMask({"..#..", "..#..", "..#.."});
  EXPECT_FALSE(segmentClear(g, {0.5, 1.5}, {4.5, 1.5}));
  EXPECT_TRUE(segmentClear(g, {0.5, 1.5}, {2.5, 1.5}));  // the obstacle seen is the end cell
}

TEST(LineOfSight, NoSqueezingThroughDiagonalGap) {
  const auto g = test::drawMask({"...", ".#.", "#.."});
  // (0.5,2.5)->(2.5,0.5) passes through vertex (1,1) between blocked (0,0)... and (1,1).
  EXPECT_FALSE(segmentClear(g, {0.5, 0.5 + 2.0}, {2.5, 0.5}));
  const auto gap = test::drawMask({"#.", ".#"});
  EXPECT_FALSE(segmentClear(gap, {0.5, 0.5}, {1.5, 1.5}));
  EXPECT_FALSE(segmentClear(gap, {1.5, 1.5}, {0.5, 0.5}));
}

TEST(LineOfSight, SegmentAlongObstacleEdgeIsBlocked) {
  const auto g = test::drawMask({"...", "...", ".#."});
  EXPECT_FALSE(segmentClear(g, {0.2, 1.0}, {2.8, 1.0}));  // runs along the top edge of (1,0)
  EXPECT_TRUE(segmentClear(g, {0.2, 1.01}, {2.8, 1.01}));
}

TEST(LineOfSight, LeavingTheGridIsBlocked) {
  const auto g = test::drawMask({"...", "..."});
  EXPECT_FALSE(segmentClear(g, {0.5, 0.5}, {3.5, 0.5}));
}

TEST(LineOfSight, MatchesNaiveReferenceAndIsSymmetricOnRandomMaps) {
  std::mt19937 rng(42);
  for (int map = 0; map < 30; ++map) {
    const auto g = test::randomMask(17, 13, 0.15, 100u + static_cast<unsigned>(map));
    std::uniform_real_distribution<double> ux(0.0, 17.0), uy(0.0, 13.0);
    std::uniform_int_distribution<int> cx(0, 16), cy(0, 12);
    for (int k = 0; k < 300; ++k) {
      Vec2 a{ux(rng), uy(rng)};
      // Half the targets are cell centres (as in sensing), half arbitrary points.
      Vec2 b = (k % 2) ? Vec2{cx(rng) + 0.5, cy(rng) + 0.5} : Vec2{ux(rng), uy(rng)};
      // Some exact grid-aligned and centre-to-centre cases, where ties are exact.
      if (k % 7 == 0) a = {cx(rng) + 0.5, cy(rng) + 0.5};
      const bool fast = segmentClear(g, a, b);
      ASSERT_EQ(fast, naiveClear(g, a, b)) << "map " << map << " a=(" << a.x << "," << a.y
                                           << ") b=(" << b.x << "," << b.y << ")";
      ASSERT_EQ(fast, segmentClear(g, b, a));
    }
  }
}

}  // namespace
}  // namespace dc
