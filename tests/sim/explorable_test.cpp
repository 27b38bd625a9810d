#include "discoverage/sim/explorable.hpp"

#include <gtest/gtest.h>

#include <array>
#include <random>
#include <string>
#include <vector>

#include "discoverage/core/belief_map.hpp"
#include "discoverage/core/sensor.hpp"
#include "discoverage/explore/registry.hpp"
#include "discoverage/sim/simulation.hpp"
#include "run_checks.hpp"
#include "test_maps.hpp"

namespace dc {
namespace {

int count(const Grid<std::uint8_t>& g) {
  int n = 0;
  for (const std::uint8_t v : g) n += v != 0;
  return n;
}

// The definition taken literally: every cell checks every blocker and the border for the
// configuration space, connectivity grows by whole-grid sweeps until nothing changes.
Grid<std::uint8_t> naiveExplorable(const TruthMap& t, std::span<const Vec2> starts, double radius) {
  const GridGeometry& g = t.geometry;
  const int w = g.width, h = g.height;
  const double r2 = radius * radius * (1.0 + 1e-9) / (g.resolution * g.resolution);
  auto freeAt = [&](int x, int y) { return t.cells.contains(x, y) && t.cells.at(x, y) == Truth::Free; };
  Grid<std::uint8_t> space(w, h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      bool ok = freeAt(x, y);
      const int m = static_cast<int>(radius / g.resolution) + 2;
      for (int by = y - m; by <= y + m && ok; ++by)
        for (int bx = x - m; bx <= x + m && ok; ++bx) {
          const double d2 = double(bx - x) * (bx - x) + double(by - y) * (by - y);
          if (d2 <= r2 && !freeAt(bx, by)) ok = false;
        }
      space.at(x, y) = ok;
    }
  Grid<std::uint8_t> reach(w, h, 0);
  for (const Vec2 p : starts)
    if (space.at(g.cellAt(p))) reach.at(g.cellAt(p)) = 1;
  for (bool grew = true; grew;) {
    grew = false;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (reach.at(x, y) || !space.at(x, y)) continue;
        const bool nb = (reach.contains(x + 1, y) && reach.at(x + 1, y)) || (reach.contains(x - 1, y) && reach.at(x - 1, y)) ||
                        (reach.contains(x, y + 1) && reach.at(x, y + 1)) || (reach.contains(x, y - 1) && reach.at(x, y - 1));
        if (nb) reach.at(x, y) = 1, grew = true;
      }
  }
  Grid<std::uint8_t> out(w, h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!freeAt(x, y)) continue;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (!reach.contains(x + dx, y + dy) || !reach.at(x + dx, y + dy)) continue;
          if (dx != 0 && dy != 0 && !freeAt(x + dx, y) && !freeAt(x, y + dy)) continue;
          out.at(x, y) = 1;
        }
    }
  return out;
}

// Cells seen from the centre of any cell of `from` (senseReference, the sensing contract).
Grid<std::uint8_t> seenFrom(const TruthMap& t, const Grid<std::uint8_t>& from, double range) {
  const Grid<std::uint8_t> blocking = blockingMask(t);
  BeliefMap b(t.geometry);
  for (int i = 0; i < from.size(); ++i)
    if (from[i]) senseReference(t, blocking, t.geometry.cellCentre(i), range, b);
  Grid<std::uint8_t> out(t.geometry.width, t.geometry.height, 0);
  for (int i = 0; i < out.size(); ++i) out[i] = b.at(i) == Knowledge::Free;
  return out;
}

// A room 1 m cells, robot radius 1 cell: the band next to the walls is one cell wide. The niche in
// the top wall (1 cell wide, 3 deep) is narrower than the robot; the corridor bending right at the
// bottom left leads behind a corner.
TruthMap nicheRoom() {
  return test::drawTruth({
      "###########",
      "#####.#####",
      "#####.#####",
      "#####.#####",
      "#.........#",
      "#.........#",
      "#.........#",
      "#.........#",
      "#.........#",
      "#.#########",
      "#.....#####",
      "###########",
  });
}

TEST(Explorable, ANicheNarrowerThanTheRobotIsNotExplorableThoughVisibleFromOutside) {
  const TruthMap t = nicheRoom();
  const std::array starts{Vec2{5.5, 5.5}};
  const Grid<std::uint8_t> space = connectedCells(configurationSpace(t, 1.0), t.geometry, starts);
  // The room's 9 x 5 less its one-cell band, and the band cell below the niche (its upper
  // neighbour is the free niche).
  EXPECT_EQ(count(space), 7 * 3 + 1);
  EXPECT_TRUE(space.at(5, 7));
  const Grid<std::uint8_t> e = explorableCells(t, starts, 1.0);
  // The whole room (its corners touch R diagonally beside a free cell) and the niche's first cell.
  EXPECT_EQ(count(e), 9 * 5 + 1);
  EXPECT_TRUE(e.at(1, 7) && e.at(9, 3) && e.at(5, 8));
  // The rest of the niche is seen from the configuration cells straight below it, but its
  // frontier lies in the band, where no robot can go: not explorable.
  const Grid<std::uint8_t> seen = seenFrom(t, space, 20.0);
  for (int y = 9; y <= 10; ++y) {
    EXPECT_TRUE(seen.at(5, y)) << y;
    EXPECT_FALSE(e.at(5, y)) << y;
  }
  // The corridor's cells: the entrance (1, 2) touches the band only, and the cells around the
  // corner are hidden from the configuration space.
  EXPECT_FALSE(e.at(1, 2));
  for (int x = 2; x <= 5; ++x) {
    EXPECT_FALSE(seen.at(x, 1)) << x;
    EXPECT_FALSE(e.at(x, 1)) << x;
  }
  // Every explorable cell is Truth::Free.
  for (int i = 0; i < e.size(); ++i)
    if (e[i]) {
      EXPECT_EQ(t.cells[i], Truth::Free);
    }
}

TEST(Explorable, AtRadiusZeroItIsTheReachableFreeArea) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const TruthMap t = test::randomWalledTruth(23, 17, 0.3, seed);
    std::mt19937_64 rng(seed);
    const std::vector<Vec2> starts = randomStarts(t, 2, 0.0, rng);
    ASSERT_FALSE(starts.empty());
    const Grid<std::uint8_t> e = explorableCells(t, starts, 0.0);
    const Grid<std::uint8_t> r = reachableFreeCells(t, starts);
    for (int i = 0; i < e.size(); ++i) ASSERT_EQ(e[i], r[i]) << "seed " << seed << " cell " << i;
  }
}

TEST(Explorable, MatchesTheNaiveDefinitionOnRandomMaps) {
  int band_cells = 0;
  for (unsigned seed = 1; seed <= 30; ++seed)
    for (const double radius : {0.0, 0.1, 0.15, 0.22, 0.3}) {
      const TruthMap t = test::randomWalledTruth(29, 21, seed % 3 == 0 ? 0.08 : 0.2, seed);
      std::mt19937_64 rng(seed);
      const std::vector<Vec2> starts = randomStarts(t, 1 + static_cast<int>(seed % 3), radius, rng);
      if (starts.empty()) continue;
      const Grid<std::uint8_t> fast = explorableCells(t, starts, radius);
      const Grid<std::uint8_t> naive = naiveExplorable(t, starts, radius);
      for (int i = 0; i < fast.size(); ++i)
        ASSERT_EQ(fast[i], naive[i]) << "seed " << seed << " radius " << radius << " cell " << i;
      band_cells += count(fast) - count(connectedCells(configurationSpace(t, radius), t.geometry, starts));
    }
  EXPECT_GT(band_cells, 0);  // the ring beyond the configuration space was exercised
}

// A completed run has seen every explorable cell, whatever the radius: explored_fraction is 1.
TEST(Explorable, ACompletedRunWithARadiusHasExploredFractionExactlyOne) {
  int completed = 0, beyond = 0, smaller = 0;
  for (unsigned seed = 1; seed <= 12; ++seed)
    for (const double radius : {0.1, 0.15}) {
      const TruthMap t = test::randomWalledTruth(30, 22, 0.12, seed);
      SimConfig c;
      c.strategy = seed % 2 ? "discoverage" : "mindist";
      c.sensor_range = 0.6;
      c.speed = 0.1;
      c.robot_radius = radius;
      c.max_iterations = 3000;
      std::mt19937_64 rng(seed);
      std::vector<Vec2> starts = randomStarts(t, 1 + static_cast<int>(seed % 2), radius, rng);
      ASSERT_FALSE(starts.empty());
      auto strategy = makeStrategy(c.strategy, c.strategy_parameters);
      ASSERT_TRUE(strategy.ok());
      Simulation sim(t, c, starts, std::move(strategy).value());
      sim.run();
      for (const IterationMetrics& m : sim.history()) ASSERT_LE(m.explored_fraction, 1.0);
      const std::string what = "seed " + std::to_string(seed) + " radius " + std::to_string(radius);
      ASSERT_EQ(sim.status(), RunStatus::Complete) << what;
      ++completed;
      EXPECT_EQ(sim.history().back().explored_fraction, 1.0) << what;
      const Grid<std::uint8_t> e = sim.explorableCells().toGrid();
      for (int i = 0; i < e.size(); ++i)
        if (e[i]) {
          ASSERT_EQ(sim.belief().at(i), Knowledge::Free) << what << " cell " << i;
        }
      EXPECT_LE(sim.explorableArea(), sim.reachableFreeArea());
      beyond += sim.belief().knownFreeCount() > count(e);
      smaller += count(e) < static_cast<int>(sim.reachableFreeArea() / 0.01 + 0.5);
    }
  EXPECT_EQ(completed, 24);
  // Some runs saw free cells outside the explorable area (they do not count), and in some the
  // free area reachable by a point robot is larger: judged against it they would end below 1.
  EXPECT_GT(beyond, 0);
  EXPECT_GT(smaller, 0);
}

TEST(Explorable, LimitedCommunicationFractionsShareTheDenominator) {
  const TruthMap t = test::roomsMap();
  SimConfig c;
  c.strategy = "mindist";
  c.sensor_range = 0.5;
  c.robot_radius = 0.1;
  c.max_iterations = 3000;
  c.comm.model = CommModel::Limited;  // without limits: every robot knows the union
  const std::vector<Vec2> starts{{0.55, 0.55}, {2.45, 0.55}};
  auto strategy = makeStrategy(c.strategy, c.strategy_parameters);
  ASSERT_TRUE(strategy.ok());
  Simulation sim(t, c, starts, std::move(strategy).value());
  sim.run();
  ASSERT_EQ(sim.status(), RunStatus::Complete);
  EXPECT_EQ(sim.history().back().explored_fraction, 1.0);
  EXPECT_EQ(sim.commHistory().back().min_own_fraction, 1.0);
  for (const CommMetrics& m : sim.commHistory()) {
    EXPECT_LE(m.overlap_fraction, 1.0);
    EXPECT_GE(m.min_own_fraction, 0.0);
  }
  for (const double f : sim.ownFractionHistory()) EXPECT_LE(f, 1.0);
}

}  // namespace
}  // namespace dc
