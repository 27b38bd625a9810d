#include "discoverage/core/belief_map.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "discoverage/core/sensor.hpp"
#include "test_maps.hpp"

namespace dc {
namespace {

// Full rescan of the frontier definition (8-neighbourhood with the closed-corner rule).
std::set<int> rescanFrontiers(const BeliefMap& b) {
  const auto& k = b.knowledge();
  std::set<int> out;
  for (int y = 0; y < k.height(); ++y)
    for (int x = 0; x < k.width(); ++x) {
      if (k.at(x, y) != Knowledge::Free) continue;
      bool unknown_nb = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if ((dx || dy) && k.contains(x + dx, y + dy) && k.at(x + dx, y + dy) == Knowledge::Unknown) {
            // Diagonals count unless both cells beside the step are known obstacles.
            const bool closed_corner = dx && dy && k.at(x + dx, y) == Knowledge::Obstacle &&
                                       k.at(x, y + dy) == Knowledge::Obstacle;
            if (!closed_corner) unknown_nb = true;
          }
      if (unknown_nb) out.insert(k.index(x, y));
    }
  return out;
}

void expectFrontiersMatchRescan(const BeliefMap& b) {
  const std::set<int> expected = rescanFrontiers(b);
  const auto& list = b.frontierCells();
  const std::set<int> listed(list.begin(), list.end());
  ASSERT_EQ(listed.size(), list.size()) << "duplicates in the frontier list";
  ASSERT_EQ(listed, expected);
  ASSERT_EQ(b.frontierMask().width(), b.knowledge().width());
  ASSERT_EQ(b.frontierMask().height(), b.knowledge().height());
  for (int i = 0; i < b.knowledge().size(); ++i) {
    ASSERT_EQ(b.isFrontier(i), expected.count(i) == 1) << i;
    ASSERT_EQ(b.frontierMask()[i], expected.count(i) == 1 ? 1 : 0) << i;
  }
  int free = 0, obstacle = 0;
  for (Knowledge k : b.knowledge()) {
    free += k == Knowledge::Free;
    obstacle += k == Knowledge::Obstacle;
  }
  ASSERT_EQ(b.knownFreeCount(), free);
  ASSERT_EQ(b.knownObstacleCount(), obstacle);
}

// Naive traversability: known free, no known obstacle centre and no centre of a cell outside the
// map within the radius (world distances).
Grid<std::uint8_t> naiveTraversable(const BeliefMap& b) {
  const GridGeometry& g = b.geometry();
  const double r = b.inflationRadius();
  const int reach = static_cast<int>(r / g.resolution) + 2;
  Grid<std::uint8_t> out(g.width, g.height, 0);
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      if (b.knowledge().at(x, y) != Knowledge::Free) continue;
      bool blocked = false;
      for (int oy = -reach - 1; oy <= g.height + reach && !blocked; ++oy)
        for (int ox = -reach - 1; ox <= g.width + reach && !blocked; ++ox) {
          const bool obstacle =
              !g.contains(Cell{ox, oy}) || b.knowledge().at(ox, oy) == Knowledge::Obstacle;
          if (!obstacle) continue;
          const Vec2 d = g.cellCentre(Cell{ox, oy}) - g.cellCentre(Cell{x, y});
          if (squaredNorm(d) <= r * r) blocked = true;
        }
      out.at(x, y) = blocked ? 0 : 1;
    }
  return out;
}

TEST(BeliefMap, StartsUnknownWithNoFrontiers) {
  BeliefMap b(GridGeometry{5, 4, 0.5, {1.0, 1.0}}, 0.0);
  EXPECT_EQ(b.knownCount(), 0);
  EXPECT_TRUE(b.frontierCells().empty());
  EXPECT_EQ(b.unknownNeighbourCount(0), 3);
  EXPECT_EQ(b.unknownNeighbourCount(6), 8);
  for (auto t : b.traversable()) EXPECT_EQ(t, 0);
}

TEST(BeliefMap, FirstObservationWinsAndFrontiersFollow) {
  BeliefMap b(GridGeometry{3, 3, 1.0, {}}, 0.0);
  EXPECT_TRUE(b.observe(4, Knowledge::Free));
  EXPECT_FALSE(b.observe(4, Knowledge::Obstacle));
  EXPECT_EQ(b.at(4), Knowledge::Free);
  EXPECT_TRUE(b.isFrontier(4));
  for (int i = 0; i < 9; ++i)
    if (i != 4) b.observe(i, i == 0 ? Knowledge::Obstacle : Knowledge::Free);
  EXPECT_TRUE(b.frontierCells().empty());  // the outside does not count as unknown
  EXPECT_EQ(b.knownFreeCount(), 8);
  EXPECT_EQ(b.knownObstacleCount(), 1);
  EXPECT_EQ(b.revision(), 9u);
  EXPECT_EQ(b.changedCells().size(), 9u);
  EXPECT_EQ(b.changedBox(), (CellBox{0, 0, 2, 2}));
  b.clearChanges();
  EXPECT_TRUE(b.changedBox().empty());
  EXPECT_TRUE(b.changedCells().empty());
}

TEST(BeliefMap, FrontiersMatchRescanAfterRandomSensing) {
  std::mt19937 rng(5);
  SensorScratch scratch;
  for (int map = 0; map < 10; ++map) {
    const int w = 30, h = 24;
    TruthMap truth{GridGeometry{w, h, 1.0, {}}, Grid<Truth>(w, h, Truth::Free)};
    const auto mask = test::randomMask(w, h, 0.08 + 0.03 * map, 40u + map);
    for (int i = 0; i < mask.size(); ++i) truth.cells[i] = mask[i] ? Truth::Obstacle : Truth::Free;
    const auto blocking = blockingMask(truth);
    BeliefMap b(truth.geometry, 1.7);
    std::uniform_real_distribution<double> ux(0.0, w), uy(0.0, h), ur(1.0, 8.0);
    for (int k = 0; k < 25; ++k) {
      sense(truth, blocking, {ux(rng), uy(rng)}, ur(rng), b, scratch);
      expectFrontiersMatchRescan(b);
      ASSERT_EQ(b.traversable(), naiveTraversable(b));
    }
  }
}

TEST(BeliefMap, FrontiersMatchRescanAfterRandomObservations) {
  std::mt19937 rng(6);
  for (int trial = 0; trial < 8; ++trial) {
    const int w = 1 + trial * 3, h = 2 + trial * 2;  // includes a one-column map
    BeliefMap b(GridGeometry{w, h, 1.0, {}}, 0.0);
    std::uniform_int_distribution<int> cell(0, w * h - 1);
    std::bernoulli_distribution obstacle(0.3);
    for (int k = 0; k < w * h * 2; ++k) {
      b.observe(cell(rng), obstacle(rng) ? Knowledge::Obstacle : Knowledge::Free);
      if (k % 3 == 0) expectFrontiersMatchRescan(b);
    }
    expectFrontiersMatchRescan(b);
  }
}

TEST(BeliefMap, TraversabilityMatchesNaiveInflation) {
  std::mt19937 rng(8);
  for (double radius_cells : {0.0, 0.5, 1.7, 3.0}) {
    for (double res : {1.0, 0.5}) {
      const int w = 19, h = 15;
      const double radius = radius_cells * res;
      BeliefMap b(GridGeometry{w, h, res, {-2.0, 0.5}}, radius);
      std::uniform_int_distribution<int> cell(0, w * h - 1);
      std::bernoulli_distribution obstacle(0.15);
      for (int k = 0; k < 240; ++k) {
        b.observe(cell(rng), obstacle(rng) ? Knowledge::Obstacle : Knowledge::Free);
        if (k % 40 == 0) {
          ASSERT_EQ(b.traversable(), naiveTraversable(b)) << radius << " " << k;
        }
      }
      ASSERT_EQ(b.traversable(), naiveTraversable(b)) << "radius " << radius;
      if (radius_cells == 0.0) {
        for (int i = 0; i < w * h; ++i)
          ASSERT_EQ(b.isTraversable(i), b.at(i) == Knowledge::Free) << i;
      }
    }
  }
}

TEST(BeliefMap, BorderInflationUsesOutsideCellCentres) {
  // Radius 1 cell: the outermost ring is blocked (the outside cell centre is 1 cell away).
  BeliefMap b(GridGeometry{5, 5, 1.0, {}}, 1.0);
  for (int i = 0; i < 25; ++i) b.observe(i, Knowledge::Free);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 5; ++x) {
      const bool inner = x >= 1 && x <= 3 && y >= 1 && y <= 3;
      EXPECT_EQ(b.traversable().at(x, y), inner ? 1 : 0) << x << "," << y;
    }
  // Radius 0.5 cell: nothing is within reach of the outside.
  BeliefMap c(GridGeometry{3, 3, 1.0, {}}, 0.5);
  for (int i = 0; i < 9; ++i) c.observe(i, Knowledge::Free);
  for (auto t : c.traversable()) EXPECT_EQ(t, 1);
}

TEST(BeliefMap, ChangedBoxCoversEveryDerivedChange) {
  std::mt19937 rng(9);
  const int w = 25, h = 20;
  BeliefMap b(GridGeometry{w, h, 1.0, {}}, 2.2);
  std::uniform_int_distribution<int> cell(0, w * h - 1);
  std::bernoulli_distribution obstacle(0.2);
  for (int round = 0; round < 30; ++round) {
    const BeliefMap before = b;
    b.clearChanges();
    for (int k = 0; k < 6; ++k) b.observe(cell(rng), obstacle(rng) ? Knowledge::Obstacle : Knowledge::Free);
    for (int i = 0; i < w * h; ++i) {
      const bool changed = before.at(i) != b.at(i) || before.isFrontier(i) != b.isFrontier(i) ||
                           before.isTraversable(i) != b.isTraversable(i);
      if (changed) {
        ASSERT_TRUE(b.changedBox().contains(b.geometry().cellOf(i))) << i;
      }
    }
    for (int i : b.changedCells()) ASSERT_NE(before.at(i), b.at(i));
  }
}

TEST(BeliefMap, DiskOffsets) {
  EXPECT_EQ(diskOffsets(0.0, 1.0).size(), 1u);
  EXPECT_EQ(diskOffsets(0.5, 1.0).size(), 1u);
  EXPECT_EQ(diskOffsets(1.0, 1.0).size(), 5u);
  EXPECT_EQ(diskOffsets(1.7, 1.0).size(), 9u);
  EXPECT_EQ(diskOffsets(3.0, 1.0).size(), 29u);
  EXPECT_EQ(diskOffsets(0.3, 0.1).size(), diskOffsets(3.0, 1.0).size());
}

}  // namespace
}  // namespace dc

namespace dc {
namespace {

TEST(BeliefMap, UnknownCellInAClosedWallCornerIsNoFrontier) {
  // The corner cell (0,0) between two known walls can never be seen; the free cell diagonal to it
  // must not stay a frontier because of it.
  BeliefMap b(GridGeometry{3, 3, 1.0, {0.0, 0.0}});
  b.observe(b.geometry().index({1, 1}), Knowledge::Free);
  for (Cell c : {Cell{1, 0}, Cell{2, 0}, Cell{0, 1}, Cell{0, 2}, Cell{2, 1}, Cell{1, 2}, Cell{2, 2}})
    b.observe(b.geometry().index(c), c == Cell{2, 2} ? Knowledge::Free : Knowledge::Obstacle);
  EXPECT_FALSE(b.isFrontier(b.geometry().index({1, 1})));
  EXPECT_EQ(b.unknownNeighbourCount(b.geometry().index({1, 1})), 1);
  // Open corner: with one side free the diagonal unknown counts.
  BeliefMap open(GridGeometry{3, 3, 1.0, {0.0, 0.0}});
  open.observe(open.geometry().index({1, 1}), Knowledge::Free);
  open.observe(open.geometry().index({1, 0}), Knowledge::Obstacle);
  open.observe(open.geometry().index({0, 1}), Knowledge::Free);
  EXPECT_TRUE(open.isFrontier(open.geometry().index({1, 1})));
}

}  // namespace
}  // namespace dc
