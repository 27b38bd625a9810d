#include "discoverage/core/grid.hpp"

#include <gtest/gtest.h>

#include <random>

namespace dc {
namespace {

TEST(Grid, RowMajorBottomRowFirst) {
  Grid<int> g(3, 2, 0);
  EXPECT_EQ(g.size(), 6);
  EXPECT_EQ(g.index(0, 0), 0);
  EXPECT_EQ(g.index(2, 0), 2);
  EXPECT_EQ(g.index(0, 1), 3);
  g.at(1, 1) = 7;
  EXPECT_EQ(g[4], 7);
  EXPECT_EQ(g.cellOf(4), (Cell{1, 1}));
  EXPECT_FALSE(g.contains(3, 0));
  EXPECT_FALSE(g.contains(0, -1));
}

TEST(Grid, ResetKeepsValueSemantics) {
  Grid<int> a(2, 2, 1);
  Grid<int> b = a;
  b.at(0, 0) = 5;
  EXPECT_EQ(a.at(0, 0), 1);
  EXPECT_NE(a, b);
  b.reset(2, 2, 1);
  EXPECT_EQ(a, b);
}

TEST(GridGeometry, CellCentreAndCellAtFollowRosConvention) {
  const GridGeometry geo{10, 5, 0.1, {-1.0, 2.0}};
  EXPECT_DOUBLE_EQ(geo.cellCentre(Cell{0, 0}).x, -0.95);
  EXPECT_DOUBLE_EQ(geo.cellCentre(Cell{0, 0}).y, 2.05);
  EXPECT_EQ(geo.cellAt({-1.0, 2.0}), (Cell{0, 0}));  // lower-left corner belongs to cell (0,0)
  EXPECT_EQ(geo.cellAt({-1.0001, 2.0}), (Cell{-1, 0}));
  EXPECT_EQ(geo.cellAt({-0.05, 2.45}), (Cell{9, 4}));
  EXPECT_FALSE(geo.containsPoint({0.0001, 2.2}));  // right of the last column
}

TEST(GridGeometry, WorldCellRoundTrip) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> res_d(0.01, 1.0), org_d(-50.0, 50.0);
  for (int trial = 0; trial < 200; ++trial) {
    const GridGeometry geo{97, 61, res_d(rng), {org_d(rng), org_d(rng)}};
    for (int i = 0; i < geo.cellCount(); i += 7) {
      const Cell c = geo.cellOf(i);
      EXPECT_EQ(geo.cellAt(geo.cellCentre(c)), c);
      EXPECT_EQ(geo.index(c), i);
    }
  }
}

TEST(Angles, WrapIntoHalfOpenRange) {
  EXPECT_NEAR(wrapAngle(3.0 * std::numbers::pi), -std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrapAngle(-std::numbers::pi), -std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrapAngle(0.5), 0.5, 1e-15);
  EXPECT_NEAR(wrapAngle(-7.0), -7.0 + 2.0 * std::numbers::pi, 1e-12);
}

}  // namespace
}  // namespace dc
