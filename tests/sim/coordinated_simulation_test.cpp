// End-to-end runs of the coordinated strategy (tests/explore/coordinated_strategy_test.cpp checks
// its decisions; this file needs the simulator, hence the sim test target).
#include <gtest/gtest.h>

#include "discoverage/explore/coordinated_strategy.hpp"
#include "discoverage/explore/registry.hpp"
#include "discoverage/sim/simulation.hpp"
#include "test_maps.hpp"

namespace dc {
namespace {

TruthMap smallRooms() {
  return test::drawTruth(
      {
          "##########################",
          "#.......#........#.......#",
          "#.......#........#.......#",
          "#................#.......#",
          "#.......#....##..........#",
          "###.#####........#.......#",
          "#.......####.#####.......#",
          "#........................#",
          "#.......#........#.......#",
          "##########################",
      },
      0.1);
}

Simulation makeRun(std::vector<Vec2> starts, const char* strategy = "coordinated") {
  SimConfig c;
  c.strategy = strategy;
  c.sensor_range = 0.4;
  c.speed = 0.1;
  c.max_iterations = 3000;
  const TruthMap truth = smallRooms();
  EXPECT_TRUE(checkStarts(truth, starts, c.robot_radius).ok());
  auto b = makeStrategy(c.strategy, {});
  EXPECT_TRUE(b.ok()) << (b.ok() ? "" : b.error().message);
  return Simulation(truth, c, std::move(starts), std::move(b).value());
}

TEST(CoordinatedSimulation, ExploresSmallRoomsCompletely) {
  for (const std::vector<Vec2>& starts : {std::vector<Vec2>{{0.15, 0.15}},
                                          std::vector<Vec2>{{0.15, 0.15}, {0.25, 0.15}, {2.35, 0.75}}}) {
    Simulation sim = makeRun(starts);
    sim.run();
    EXPECT_EQ(sim.status(), RunStatus::Complete) << starts.size() << " robots";
    EXPECT_DOUBLE_EQ(sim.history().back().explored_fraction, 1.0) << starts.size() << " robots";
  }
}

TEST(CoordinatedSimulation, SameStartsSameRun) {
  const std::vector<Vec2> starts{{0.15, 0.15}, {2.35, 0.75}};
  Simulation a = makeRun(starts);
  Simulation b = makeRun(starts);
  a.run();
  b.run();
  ASSERT_EQ(a.trajectory().size(), b.trajectory().size());
  for (std::size_t k = 0; k < a.trajectory().size(); ++k)
    ASSERT_EQ(a.trajectory()[k].position, b.trajectory()[k].position) << k;
}

// One robot has nothing to coordinate: its best target, 1 - beta * d / d_max, is the nearest
// frontier cell, and it steers to it as MinDist does. (It also uses the shared field as its own.)
TEST(CoordinatedSimulation, ALoneRobotDrivesTheMinDistRun) {
  for (const Vec2 start : {Vec2{0.15, 0.15}, Vec2{2.35, 0.75}, Vec2{1.25, 0.45}}) {
    Simulation coordinated = makeRun({start});
    Simulation mindist = makeRun({start}, "mindist");
    coordinated.run();
    mindist.run();
    EXPECT_EQ(coordinated.status(), RunStatus::Complete);
    ASSERT_EQ(coordinated.trajectory().size(), mindist.trajectory().size()) << start.x << "," << start.y;
    for (std::size_t k = 0; k < coordinated.trajectory().size(); ++k)
      ASSERT_EQ(coordinated.trajectory()[k].position, mindist.trajectory()[k].position) << k;
  }
}

}  // namespace
}  // namespace dc
