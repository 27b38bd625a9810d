// Bounded searches (GeodesicStop) and the incremental reuse of fields and scratch between calls.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "discoverage/core/direction_field.hpp"
#include "discoverage/core/geodesic.hpp"
#include "test_maps.hpp"

namespace dc {
namespace {

constexpr float kInfF = std::numeric_limits<float>::infinity();

std::vector<int> randomTargets(const Grid<std::uint8_t>& trav, int count, std::mt19937& rng) {
  std::uniform_int_distribution<int> cell(0, trav.size() - 1);
  std::vector<int> out;
  while (static_cast<int>(out.size()) < count) {
    const int c = cell(rng);
    if (trav[c]) out.push_back(c);
  }
  return out;
}

// The bound the stop rule promises, from the complete field: max over sources of
// factor * (nearest owned target outside the source's cell) + margin; +inf if a source has none.
double promisedBound(const GeodesicField& full, const GridGeometry& geo, std::span<const Vec2> src,
                     std::span<const int> targets, const GeodesicStop& stop) {
  std::vector<double> nearest(src.size(), std::numeric_limits<double>::infinity());
  for (const int t : targets) {
    const int own = full.owner[t];
    if (own < 0 || geo.index(geo.cellAt(src[static_cast<std::size_t>(own)])) == t) continue;
    nearest[static_cast<std::size_t>(own)] =
        std::min(nearest[static_cast<std::size_t>(own)], static_cast<double>(full.distance[t]));
  }
  double bound = 0.0;
  for (const double d : nearest) bound = std::max(bound, stop.factor * d + stop.margin);
  return bound;
}

TEST(GeodesicStop, ReachedCellsAreExactAndEverythingWithinTheBoundIsReached) {
  std::mt19937 rng(5);
  int stopped_runs = 0;
  for (const DistanceMode mode : {DistanceMode::Octile, DistanceMode::AnyAngle}) {
    GeodesicField full, bounded;
    GeodesicScratch full_scratch, bounded_scratch;
    for (int map = 0; map < 30; ++map) {
      const int w = 30 + map % 7, h = 24 + map % 5;
      const auto trav = test::invertMask(test::randomMask(w, h, 0.15, 300u + map));
      const GridGeometry geo{w, h, 0.05 + 0.01 * (map % 4), {0.3, -0.2}};
      const auto src = test::randomFreePoints(trav, geo, 1 + map % 4, rng);
      const auto targets = randomTargets(trav, 1 + map % 6, rng);
      const GeodesicStop stop{targets, 1.0 + 0.5 * (map % 3), geo.resolution * (map % 2)};
      computeGeodesicField(trav, geo, src, mode, full, full_scratch);
      computeGeodesicField(trav, geo, src, mode, bounded, bounded_scratch, stop);
      const double bound = promisedBound(full, geo, src, targets, stop);
      ASSERT_TRUE(full.complete);
      EXPECT_EQ(bounded.complete, std::isinf(bound) || bounded.order.size() == full.order.size())
          << "map " << map;
      if (!bounded.complete) {
        ++stopped_runs;
        EXPECT_GE(bounded.reach, bound * (1.0 - 1e-6)) << "map " << map;
      }
      for (int i = 0; i < trav.size(); ++i) {
        if (bounded.owner[i] >= 0) {
          ASSERT_EQ(bounded.distance[i], full.distance[i]) << "map " << map << " cell " << i;
          ASSERT_EQ(bounded.owner[i], full.owner[i]);
          ASSERT_EQ(bounded.parent(i), full.parent(i));
        } else {
          ASSERT_EQ(bounded.distance[i], kInfF);
          ASSERT_EQ(bounded.parent(i), -1);
          // Unreached by the bounded search: beyond both the promise and the reported reach.
          ASSERT_TRUE(full.owner[i] < 0 || (full.distance[i] > bound * (1.0 - 1e-6) &&
                                            full.distance[i] >= bounded.reach * (1.0f - 1e-6f)))
              << "map " << map << " cell " << i << " d " << full.distance[i] << " bound " << bound;
        }
      }
      std::vector<int> in_order(static_cast<std::size_t>(trav.size()), 0);
      for (const int v : bounded.order) ++in_order[static_cast<std::size_t>(v)];
      for (int i = 0; i < trav.size(); ++i) ASSERT_EQ(in_order[i], bounded.owner[i] >= 0 ? 1 : 0);
    }
  }
  EXPECT_GT(stopped_runs, 20);  // the test is about stopped searches
}

TEST(GeodesicStop, ASourceWithoutTargetsKeepsTheSearchComplete) {
  const auto trav = test::invertMask(test::drawMask({
      "..........",
      "..........",
      "..........",
  }));
  const GridGeometry geo{10, 3, 1.0, {0.0, 0.0}};
  const std::vector<Vec2> src{{0.5, 1.5}, {9.5, 1.5}};
  // Cell 11 = (1, 1) next to source 0; source 1 owns no target, and source 0's own cell does not count.
  const std::vector<int> targets{11, 10};
  GeodesicField field;
  GeodesicScratch scratch;
  computeGeodesicField(trav, geo, src, DistanceMode::Octile, field, scratch, {targets, 1.0, 0.0});
  EXPECT_TRUE(field.complete);
  EXPECT_EQ(field.order.size(), 30u);
  // With a target for source 1 too, the far middle is cut off.
  const std::vector<int> both{11, 18};
  computeGeodesicField(trav, geo, src, DistanceMode::Octile, field, scratch, {both, 1.0, 0.0});
  EXPECT_FALSE(field.complete);
  EXPECT_LT(field.order.size(), 30u);
  EXPECT_LT(field.owner.at(4, 1), 0);
  EXPECT_EQ(field.owner.at(1, 1), 0);
  EXPECT_EQ(field.owner.at(8, 1), 1);
}

// Fields and scratch reused along a simulated exploration (known area grows from a small pocket,
// sources move, searches alternate between bounded and complete) equal fresh ones at every step;
// this exercises the cell-by-cell clearing of small fields, the mask comparison of the keys and
// both ways of resolving first corners.
TEST(GeodesicStop, ReuseAlongAnExplorationEqualsFreshComputation) {
  std::mt19937 rng(77);
  const int w = 70, h = 50;
  const auto world = test::invertMask(test::randomMask(w, h, 0.12, 4242u));
  const GridGeometry geo{w, h, 0.1, {0.0, 0.0}};
  for (const DistanceMode mode : {DistanceMode::Octile, DistanceMode::AnyAngle}) {
    Grid<std::uint8_t> known(w, h, 0);
    GeodesicField reused;
    GeodesicScratch scratch;
    DirectionField reused_dir;
    DirectionScratch dir_scratch;
    for (int step = 0; step < 40; ++step) {
      // Reveal a growing disk around a wandering centre; sometimes forget a few cells.
      const int cx = 10 + step, cy = 25 + static_cast<int>(10 * std::sin(step * 0.3));
      const int r = 4 + step / 2;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r) known.at(x, y) = world.at(x, y);
      if (step % 7 == 3)
        for (const int c : randomTargets(known, 5, rng)) known[c] = 0;
      const auto src = test::randomFreePoints(known, geo, 1 + step % 3, rng);
      const auto targets = randomTargets(known, 3, rng);
      const GeodesicStop stop = step % 2 == 0 ? GeodesicStop{targets, 2.0, 0.1} : GeodesicStop{};
      computeGeodesicField(known, geo, src, mode, reused, scratch, stop);
      GeodesicField fresh;
      GeodesicScratch fresh_scratch;
      computeGeodesicField(known, geo, src, mode, fresh, fresh_scratch, stop);
      ASSERT_EQ(reused.distance, fresh.distance) << "step " << step;
      ASSERT_EQ(reused.owner, fresh.owner) << "step " << step;
      ASSERT_EQ(reused.parent_move, fresh.parent_move) << "step " << step;
      ASSERT_EQ(reused.pivot, fresh.pivot) << "step " << step;
      ASSERT_EQ(reused.order, fresh.order) << "step " << step;
      ASSERT_EQ(reused.complete, fresh.complete) << "step " << step;
      const auto blocking = test::invertMask(known);
      computeDirectionField(blocking, geo, src, reused, reused_dir, dir_scratch);
      DirectionField fresh_dir;
      DirectionScratch fresh_dir_scratch;
      computeDirectionField(blocking, geo, src, fresh, fresh_dir, fresh_dir_scratch);
      ASSERT_EQ(reused_dir.first_corner, fresh_dir.first_corner) << "step " << step;
      ASSERT_EQ(reused_dir.visible, fresh_dir.visible) << "step " << step;
    }
  }
}

}  // namespace
}  // namespace dc
