// estimateRunMemory against what a constructed run holds (Simulation::memoryBytes, capacities of
// every big structure): never below the largest amount seen over the steps of a run, and not far
// above it (within 1.5x), for each strategy, team size and distance mode.

#include "discoverage/sim/memory_estimate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "discoverage/core/belief_map.hpp"
#include "discoverage/explore/registry.hpp"
#include "discoverage/sim/experiment.hpp"
#include "test_maps.hpp"

namespace dc {
namespace {

// A map of w x h cells of 0.1 m with seeded random blocks of `density` (obstacles only where the
// mask says so, so a density of 0 is a free room).
TruthMap blocksMap(int w, int h, double density, std::uint32_t seed) {
  const Grid<std::uint8_t> mask = test::randomMask(w, h, density, seed);
  TruthMap m{GridGeometry{w, h, 0.1, {0.0, 0.0}}, Grid<Truth>(w, h, Truth::Free)};
  for (int i = 0; i < mask.size(); ++i) m.cells[i] = mask[i] ? Truth::Obstacle : Truth::Free;
  return m;
}

struct Case {
  std::string strategy;
  int robots;
  DistanceMode mode;
  int size;
  double density;
  CommModel comm = CommModel::Ideal;
};

void expectEstimateCovers(const Case& c) {
  SCOPED_TRACE(c.strategy + " robots " + std::to_string(c.robots) + " size " +
               std::to_string(c.size) + " density " + std::to_string(c.density) + " comm " +
               std::string(toString(c.comm)));
  SimConfig config;
  config.strategy = c.strategy;
  config.robot_count = c.robots;
  config.distance_mode = c.mode;
  // A long range explores much of the map within the iterations run, so the fields go from
  // bounded and sparse to large.
  config.sensor_range = 6.0;
  config.speed = 0.5;
  config.max_iterations = 150;
  // Limited: links of 4 m with a latency, so the robots part, each plans on its own map, and
  // messages wait in the inboxes.
  config.comm.model = c.comm;
  if (c.comm == CommModel::Limited) {
    config.comm.range = 4.0;
    config.comm.latency = 2;
  }
  const TruthMap truth = blocksMap(c.size, c.size, c.density, 7);
  auto strategy = makeStrategy(c.strategy, {});
  ASSERT_TRUE(strategy.ok());
  const MemoryEstimate estimate = estimateRunMemory(truth.geometry, config, *strategy.value());
  auto made = makeSimulation(truth, config);
  ASSERT_TRUE(made.ok()) << made.error().message;
  Simulation& sim = *made.value();
  std::size_t most = sim.memoryBytes();
  while (sim.step()) most = std::max(most, sim.memoryBytes());
  ::testing::Test::RecordProperty("estimate_over_held_" + c.strategy + std::to_string(c.robots),
                 std::to_string(static_cast<double>(estimate.total()) / static_cast<double>(most)));
  EXPECT_GE(estimate.total(), most);
  EXPECT_LE(static_cast<double>(estimate.total()), 1.5 * static_cast<double>(most));
}

TEST(MemoryEstimate, CoversWhatARunHoldsAndNotFarMore) {
  for (const Case& c : {Case{"discoverage", 1, DistanceMode::Octile, 300, 0.0},
                        Case{"discoverage", 4, DistanceMode::Octile, 300, 0.15},
                        Case{"mindist", 4, DistanceMode::Octile, 300, 0.0},
                        // Eight robots in a room: some are left without a frontier and seek one.
                        Case{"discoverage-endgame", 8, DistanceMode::Octile, 150, 0.0},
                        Case{"coordinated", 4, DistanceMode::Octile, 300, 0.1},
                        Case{"coordinated", 1, DistanceMode::Octile, 200, 0.0},
                        Case{"discoverage", 2, DistanceMode::AnyAngle, 100, 0.1},
                        Case{"discoverage", 4, DistanceMode::Octile, 300, 0.0, CommModel::Limited},
                        Case{"coordinated", 3, DistanceMode::Octile, 200, 0.0, CommModel::Limited}})
    expectEstimateCovers(c);
}

TEST(MemoryEstimate, GrowsWithTheMapAndForCoordinatedWithTheTeam) {
  SimConfig config;
  auto discoverage = makeStrategy("discoverage", {});
  auto coordinated = makeStrategy("coordinated", {});
  ASSERT_TRUE(discoverage.ok() && coordinated.ok());
  const GridGeometry small{1000, 1000, 0.1, {0.0, 0.0}};
  const GridGeometry large{2000, 2000, 0.1, {0.0, 0.0}};
  const auto a = estimateRunMemory(small, config, *discoverage.value()).total();
  const auto b = estimateRunMemory(large, config, *discoverage.value()).total();
  EXPECT_GT(b, 3 * a);
  config.robot_count = 4;
  const auto shared = estimateRunMemory(large, config, *discoverage.value()).total();
  const auto own = estimateRunMemory(large, config, *coordinated.value()).total();
  // Four fields of their own cost more than the shared one.
  EXPECT_GT(own, shared + 4 * estimateFieldBytes(large));
  // Under limited communication every robot holds a map and a planner of its own.
  config.comm.model = CommModel::Limited;
  const auto limited = estimateRunMemory(large, config, *discoverage.value()).total();
  EXPECT_GT(limited, shared + 4 * (BeliefMap::estimateMemoryBytes(large, 0) + estimateFieldBytes(large)));
}

TEST(MemoryEstimate, TheHistoryOfTheAutomaticCapGrowsWithTheExplorableBound) {
  SimConfig config;  // max_iterations 0: the cap grows with the explorable area
  auto strategy = makeStrategy("discoverage", {});
  ASSERT_TRUE(strategy.ok());
  const GridGeometry map{2000, 2000, 0.1, {0.0, 0.0}};  // 40 000 m²
  const auto whole = estimateRunMemory(map, config, *strategy.value()).total();
  EXPECT_EQ(estimateRunMemory(map, config, *strategy.value(), 40000.0).total(), whole);
  const auto tenth = estimateRunMemory(map, config, *strategy.value(), 4000.0).total();
  const auto none = estimateRunMemory(map, config, *strategy.value(), 0.0).total();
  EXPECT_LT(tenth, whole);
  EXPECT_LT(none, tenth);
  // The history of the automatic cap at its minimum is the history of that cap given.
  config.max_iterations = kAutoCapMinimum;
  EXPECT_EQ(estimateRunMemory(map, config, *strategy.value(), 40000.0).total(), none);
}

}  // namespace
}  // namespace dc
