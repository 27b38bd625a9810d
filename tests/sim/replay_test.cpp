#include "discoverage/sim/replay.hpp"

#include <gtest/gtest.h>

#include "discoverage/sim/simulation.hpp"
#include "test_maps.hpp"

namespace dc {
namespace {

// Two rooms joined by a door and a gap, 20 x 8 cells of 0.1 m.
TruthMap twoRooms() {
  return test::drawTruth(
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
}

TEST(Replay, RebuildsTheBeliefAndFieldsOfARun) {
  const TruthMap truth = twoRooms();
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

TEST(Replay, RebuildsEachRobotsKnowledgeOfALimitedRun) {
  const TruthMap truth = twoRooms();
  SimConfig c;
  c.sensor_range = 0.4;
  c.robot_radius = 0.05;
  c.max_iterations = 60;
  c.comm.model = CommModel::Limited;
  c.comm.range = 0.6;
  c.comm.line_of_sight = true;
  c.comm.latency = 1;
  c.comm.loss = 0.3;
  auto b = makeStrategy("discoverage", {});
  Simulation sim(truth, c, {{0.25, 0.25}, {1.55, 0.35}, {0.45, 0.55}}, std::move(b).value());
  const int robots = 3;
  int links_seen = 0, separations = 0;
  for (int k = 0; k < 30 && sim.step(); ++k) {
    const TeamKnowledge& live = *sim.knowledge();
    const std::unique_ptr<TeamKnowledge> replayed =
        replayKnowledge(truth, sim.config(), sim.trajectory(), robots, sim.iteration());
    ASSERT_EQ(replayed->latestIteration(), sim.iteration());
    EXPECT_EQ(replayed->forgetAfterIterations(), live.forgetAfterIterations());
    for (int r = 0; r < robots; ++r) {
      ASSERT_EQ(replayed->map(r).knowledge(), live.map(r).knowledge()) << "robot " << r << " iteration " << k;
      for (int o = 0; o < robots; ++o) {
        if (o == r) continue;
        EXPECT_EQ(replayed->directLink(r, o), live.directLink(r, o));
        links_seen += live.directLink(r, o);
        separations += !live.directLink(r, o);
        EXPECT_EQ(replayed->heard(r, o).sent_at, live.heard(r, o).sent_at);
        EXPECT_EQ(replayed->heard(r, o).position, live.heard(r, o).position);
      }
    }
  }
  // Both cases occurred, so the comparison covered links and their absence.
  EXPECT_GT(links_seen, 0);
  EXPECT_GT(separations, 0);
  // An earlier iteration: the state the run had then, not the latest one.
  const std::unique_ptr<TeamKnowledge> early = replayKnowledge(truth, sim.config(), sim.trajectory(), robots, 2);
  EXPECT_EQ(early->latestIteration(), 2);
  EXPECT_LT(early->map(0).knownCount(), sim.knowledge()->map(0).knownCount());
}

}  // namespace
}  // namespace dc
