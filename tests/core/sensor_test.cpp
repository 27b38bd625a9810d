#include "discoverage/core/sensor.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "naive_line_of_sight.hpp"
#include "test_maps.hpp"

namespace dc {
namespace {

using test::naiveClear;

// Brute force: every cell of the map, distance test, naive segment tests (centre, then faces).
Grid<Knowledge> naiveSense(const TruthMap& truth, const Grid<std::uint8_t>& blocking, Vec2 position,
                           double range, Grid<Knowledge> known) {
  const GridGeometry& geo = truth.geometry;
  for (int i = 0; i < geo.cellCount(); ++i) {
    if (known[i] != Knowledge::Unknown) continue;
    const Vec2 c = geo.cellCentre(i);
    const double dx = c.x - position.x, dy = c.y - position.y;
    if (dx * dx + dy * dy > range * range) continue;
    const Vec2 pg = geo.toGridUnits(position);
    bool seen = naiveClear(blocking, pg, geo.toGridUnits(c));
    if (!seen && blocking[i]) {
      // A blocker also counts as seen when a face turned toward the sensor is reached.
      const Cell b = geo.cellOf(i);
      const double in = 1e-3;
      seen = (pg.x < b.x && naiveClear(blocking, pg, {b.x + in, b.y + 0.5})) ||
             (pg.x > b.x + 1 && naiveClear(blocking, pg, {b.x + 1 - in, b.y + 0.5})) ||
             (pg.y < b.y && naiveClear(blocking, pg, {b.x + 0.5, b.y + in})) ||
             (pg.y > b.y + 1 && naiveClear(blocking, pg, {b.x + 0.5, b.y + 1 - in}));
    }
    if (!seen) continue;
    known[i] = truth.cells[i] == Truth::Free ? Knowledge::Free : Knowledge::Obstacle;
  }
  return known;
}

int countDiff(const Grid<Knowledge>& a, const Grid<Knowledge>& b) {
  int n = 0;
  for (int i = 0; i < a.size(); ++i) n += a[i] != b[i];
  return n;
}

TruthMap randomTruth(int w, int h, double density, std::uint32_t seed, double res, Vec2 origin) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  TruthMap m{GridGeometry{w, h, res, origin}, Grid<Truth>(w, h, Truth::Free)};
  // Blocks of 1x1 to 3x1 cells, some void, so walls with seams and diagonal gaps both occur.
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (u(rng) >= density) continue;
      const Truth t = u(rng) < 0.2 ? Truth::Void : Truth::Obstacle;
      const int len = 1 + static_cast<int>(u(rng) * 3.0);
      const bool horizontal = u(rng) < 0.5;
      for (int k = 0; k < len; ++k) {
        const int cx = horizontal ? x + k : x, cy = horizontal ? y : y + k;
        if (m.cells.contains(cx, cy)) m.cells.at(cx, cy) = t;
      }
    }
  return m;
}

enum class PositionKind { Continuous, CellCentre, GridLine };

TEST(Sensor, MatchesBruteForceOnRandomMaps) {
  std::mt19937 rng(7);
  SensorScratch scratch;
  int checked_positions = 0;
  for (int map = 0; map < 36; ++map) {
    const double res = (map % 3 == 0) ? 0.25 : 1.0;
    const Vec2 origin = (map % 3 == 0) ? Vec2{-1.5, 2.25} : Vec2{0.0, 0.0};
    const int w = 22, h = 17;
    const TruthMap truth = randomTruth(w, h, 0.04 + 0.02 * (map % 6), 500u + map, res, origin);
    const auto blocking = blockingMask(truth);
    BeliefMap belief(truth.geometry, 0.0);
    BeliefMap reference(truth.geometry, 0.0);
    std::uniform_real_distribution<double> ux(0.0, w), uy(0.0, h), ur(0.3, 11.0);
    std::uniform_int_distribution<int> cx(0, w - 1), cy(0, h - 1), kind(0, 5), ri(1, 9);
    for (int k = 0; k < 12; ++k) {
      const int kd = kind(rng);
      const PositionKind pk =
          kd < 3 ? PositionKind::Continuous : (kd < 5 ? PositionKind::CellCentre : PositionKind::GridLine);
      Vec2 pg;  // grid units
      if (pk == PositionKind::Continuous) pg = {ux(rng), uy(rng)};
      if (pk == PositionKind::CellCentre) pg = {cx(rng) + 0.5, cy(rng) + 0.5};
      if (pk == PositionKind::GridLine) pg = {static_cast<double>(cx(rng)), uy(rng)};
      const Vec2 p = origin + res * pg;
      // Integer radii put cell centres exactly on the range boundary.
      const double range = res * ((k % 2) ? static_cast<double>(ri(rng)) : ur(rng));
      const Grid<Knowledge> expected = naiveSense(truth, blocking, p, range, belief.knowledge());
      const int expected_changes = countDiff(expected, belief.knowledge());
      const int changes = sense(truth, blocking, p, range, belief, scratch);
      ASSERT_EQ(changes, expected_changes) << "map " << map << " call " << k;
      ASSERT_EQ(countDiff(belief.knowledge(), expected), 0)
          << "map " << map << " call " << k << " p=(" << pg.x << "," << pg.y << ") range " << range;
      senseReference(truth, blocking, p, range, reference);
      ASSERT_EQ(reference.knowledge(), belief.knowledge());
      ++checked_positions;
    }
  }
  EXPECT_EQ(checked_positions, 36 * 12);
  // The angular tables decide most cells; the rest are traced. Both ways of deciding a call occur
  // (later calls find most of the disk known and trace their few targets).
  EXPECT_GT(scratch.cells_decided, scratch.rays_traced);
  EXPECT_GT(scratch.table_calls, 36u);
  EXPECT_GT(scratch.traced_calls, 36u);
}

TEST(Sensor, MatchesReferenceOnLargerMapsFromFreshBeliefs) {
  std::mt19937 rng(11);
  SensorScratch scratch;
  for (int map = 0; map < 6; ++map) {
    const TruthMap truth = randomTruth(80, 70, 0.02 + 0.03 * map, 900u + map, 0.1, {3.0, -4.0});
    const auto blocking = blockingMask(truth);
    std::uniform_real_distribution<double> ux(0.0, 80.0), uy(0.0, 70.0), ur(1.0, 30.0);
    for (int k = 0; k < 10; ++k) {
      BeliefMap fast(truth.geometry), ref(truth.geometry);
      const Vec2 pg = (k % 2) ? Vec2{std::floor(ux(rng)) + 0.5, std::floor(uy(rng)) + 0.5}
                              : Vec2{ux(rng), uy(rng)};
      const Vec2 p = truth.geometry.origin + 0.1 * pg;
      const double range = 0.1 * ur(rng);
      const int n = sense(truth, blocking, p, range, fast, scratch);
      const int m = senseReference(truth, blocking, p, range, ref);
      ASSERT_EQ(n, m);
      ASSERT_EQ(fast.knowledge(), ref.knowledge()) << "map " << map << " call " << k;
    }
  }
}

// Many fresh positions on small dense maps: stresses the margins of the angular tables, where a
// ray grazes a blocker next to its target.
TEST(Sensor, MatchesReferenceAtManyPositionsOnDenseMaps) {
  std::mt19937 rng(13);
  SensorScratch scratch;
  for (int map = 0; map < 4; ++map) {
    const TruthMap truth = randomTruth(24, 24, 0.10 + 0.04 * map, 1300u + map, 1.0, {0.0, 0.0});
    const auto blocking = blockingMask(truth);
    std::uniform_real_distribution<double> u(0.0, 24.0), ur(1.0, 9.0);
    for (int k = 0; k < 400; ++k) {
      BeliefMap fast(truth.geometry), ref(truth.geometry);
      const Vec2 p = (k % 2) ? Vec2{std::floor(u(rng)) + 0.5, std::floor(u(rng)) + 0.5} : Vec2{u(rng), u(rng)};
      const double range = ur(rng);
      ASSERT_EQ(sense(truth, blocking, p, range, fast, scratch), senseReference(truth, blocking, p, range, ref));
      ASSERT_EQ(fast.knowledge(), ref.knowledge()) << "map " << map << " p=(" << p.x << "," << p.y << ")";
    }
  }
}

TEST(Sensor, WallHidesTheRoomBehindIt) {
  const TruthMap truth = test::drawTruth({
      "#########",
      "#...#...#",
      "#...#...#",
      "#...#...#",
      "#########",
  });
  const auto blocking = blockingMask(truth);
  BeliefMap belief(truth.geometry);
  SensorScratch scratch;
  const int n = sense(truth, blocking, {1.5, 2.5}, 20.0, belief, scratch);
  const auto& k = belief.knowledge();
  EXPECT_EQ(k.at(2, 2), Knowledge::Free);
  EXPECT_EQ(k.at(3, 3), Knowledge::Free);
  EXPECT_EQ(k.at(4, 2), Knowledge::Obstacle);  // the wall itself is seen
  EXPECT_EQ(k.at(0, 2), Knowledge::Obstacle);
  for (int y = 1; y <= 3; ++y)
    for (int x = 5; x <= 7; ++x) EXPECT_EQ(k.at(x, y), Knowledge::Unknown) << x << "," << y;
  EXPECT_EQ(n, belief.knownCount());
  EXPECT_EQ(belief.knownFreeCount(), 9);
}

TEST(Sensor, ARangeOfMoreCellsThanAnIntHoldsSeesTheWholeRoom) {
  // 1e12 m on 1 µm cells is 1e18 cells of range: the window is clamped before any conversion.
  TruthMap truth = test::drawTruth({
      "#####",
      "#...#",
      "#...#",
      "#####",
  });
  truth.geometry.resolution = 1e-6;
  const auto blocking = blockingMask(truth);
  BeliefMap belief(truth.geometry), reference(truth.geometry);
  SensorScratch scratch;
  sense(truth, blocking, truth.geometry.cellCentre(Cell{2, 1}), 1e12, belief, scratch);
  sense(truth, blocking, truth.geometry.cellCentre(Cell{2, 1}), 1e-5, reference, scratch);  // 10 cells
  EXPECT_TRUE(belief.knowledge() == reference.knowledge());
  EXPECT_EQ(belief.knownCount(), 16);  // all but the four corners, hidden behind the walls
  EXPECT_EQ(belief.knownFreeCount(), 6);
}

TEST(Sensor, VoidBlocksAndBecomesObstacle) {
  const TruthMap truth = test::drawTruth({
      "#######",
      "#..~..#",
      "#######",
  });
  const auto blocking = blockingMask(truth);
  EXPECT_EQ(blocking.at(3, 1), 1);
  BeliefMap belief(truth.geometry);
  SensorScratch scratch;
  sense(truth, blocking, {1.5, 1.5}, 10.0, belief, scratch);
  const auto& k = belief.knowledge();
  EXPECT_EQ(k.at(1, 1), Knowledge::Free);
  EXPECT_EQ(k.at(2, 1), Knowledge::Free);
  EXPECT_EQ(k.at(3, 1), Knowledge::Obstacle);
  EXPECT_EQ(k.at(4, 1), Knowledge::Unknown);
  EXPECT_EQ(k.at(5, 1), Knowledge::Unknown);
}

TEST(Sensor, CellAtExactlyTheRangeIsSeen) {
  for (double res : {1.0, 0.5}) {
    const TruthMap truth{GridGeometry{9, 9, res, {0.0, 0.0}}, Grid<Truth>(9, 9, Truth::Free)};
    const auto blocking = blockingMask(truth);
    BeliefMap belief(truth.geometry);
    SensorScratch scratch;
    const Vec2 p = truth.geometry.cellCentre(Cell{4, 4});
    sense(truth, blocking, p, 3.0 * res, belief, scratch);
    const auto& k = belief.knowledge();
    EXPECT_EQ(k.at(7, 4), Knowledge::Free);  // distance exactly 3 cells
    EXPECT_EQ(k.at(4, 1), Knowledge::Free);
    EXPECT_EQ(k.at(6, 6), Knowledge::Free);  // sqrt(8)
    EXPECT_EQ(k.at(8, 4), Knowledge::Unknown);
    EXPECT_EQ(k.at(7, 5), Knowledge::Unknown);  // sqrt(10)
    EXPECT_EQ(belief.knownCount(), 29);         // lattice points in the disk of radius 3
  }
}

TEST(Sensor, OutsideTheMapSeesNothingAndKnownCellsAreKept) {
  const TruthMap truth = test::drawTruth({"....", "....", "...."});
  const auto blocking = blockingMask(truth);
  BeliefMap belief(truth.geometry);
  SensorScratch scratch;
  EXPECT_EQ(sense(truth, blocking, {-0.5, 1.5}, 10.0, belief, scratch), 0);
  EXPECT_EQ(sense(truth, blocking, {4.0, 1.5}, 10.0, belief, scratch), 0);
  belief.observe(truth.geometry.index(Cell{1, 1}), Knowledge::Obstacle);  // a wrong first observation wins
  EXPECT_EQ(sense(truth, blocking, {0.5, 0.5}, 10.0, belief, scratch), 11);
  EXPECT_EQ(belief.knowledge().at(1, 1), Knowledge::Obstacle);
  EXPECT_EQ(sense(truth, blocking, {0.5, 0.5}, 10.0, belief, scratch), 0);
}

}  // namespace
}  // namespace dc

namespace dc {
namespace {

TEST(Sensor, SeesAWallAtAGrazingAngle) {
  // A long wall along the top; from the far left, the lines to the centres of the distant wall
  // cells all touch the neighbouring wall cell, but the rays hit their bottom faces.
  const TruthMap truth = test::drawTruth({
      "####################",
      "....................",
      "....................",
  });
  const Grid<std::uint8_t> blocking = blockingMask(truth);
  BeliefMap belief(truth.geometry);
  SensorScratch scratch;
  sense(truth, blocking, {0.5, 0.5}, 15.0, belief, scratch);
  for (int x = 1; x < 15; ++x) EXPECT_EQ(belief.knowledge().at(x, 2), Knowledge::Obstacle) << x;
  BeliefMap reference(truth.geometry);
  senseReference(truth, blocking, {0.5, 0.5}, 15.0, reference);
  EXPECT_EQ(reference.knowledge(), belief.knowledge());
}

}  // namespace
}  // namespace dc
