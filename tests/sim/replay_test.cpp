#include "discoverage/sim/replay.hpp"

#include <gtest/gtest.h>

#include "discoverage/sim/simulation.hpp"
#include "test_maps.hpp"

namespace dc {
namespace {

TEST(Replay, RebuildsTheBeliefAndFieldsOfARun) {
  const TruthMap truth = test::drawTruth(
      {
          "####################",
          "#........#.........#",
          "#........#....##...#",
          "#..................#",
          "####.#####.........#",
          "#........#.........#",
          "#..................#",
          "####################",
      },
      0.1);
  SimConfig c;
  c.sensor_range = 0.4;
  c.robot_radius = 0.05;
  c.max_iterations = 40;
  auto b = makeStrategy("discoverage", {});
  Simulation sim(truth, c, {{0.25, 0.25}, {1.55, 0.35}}, std::move(b).value());
  for (int k = 0; k < 25 && sim.step(); ++k) {
  }
  const int robots = 2;
  const ReplayedState mid = replayState(truth, sim.config(), sim.trajectory(), robots);
  EXPECT_EQ(mid.iteration, sim.iteration());
  EXPECT_EQ(mid.belief.knowledge(), sim.belief().knowledge());
  EXPECT_EQ(mid.belief.traversable(), sim.belief().traversable());
  EXPECT_EQ(mid.belief.frontierCells().size(), sim.belief().frontierCells().size());
  // The fields Simulation computes for the same positions.
  sim.currentView();
  EXPECT_EQ(mid.field.owner, sim.field().owner);
  EXPECT_EQ(mid.field.distance, sim.field().distance);
  EXPECT_EQ(mid.frontiers.cells, sim.frontierPartition().cells);

  // An earlier iteration knows at most as much.
  const BeliefMap early = replayBelief(truth, c.sensor_range, c.robot_radius, sim.trajectory(), robots, 3);
  EXPECT_LT(early.knownCount(), mid.belief.knownCount());
  EXPECT_EQ(early.knownFreeCount() * truth.geometry.cellArea(), sim.history()[3].explored_m2);
}

}  // namespace
}  // namespace dc
