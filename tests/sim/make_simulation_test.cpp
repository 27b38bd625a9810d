#include <gtest/gtest.h>

#include <memory>

#include "discoverage/explore/registry.hpp"
#include "discoverage/sim/experiment.hpp"
#include "test_maps.hpp"

namespace dc {
namespace {

TruthMap room() {
  return test::drawTruth(
      {
          "####################",
          "#..................#",
          "#......####........#",
          "#......#...........#",
          "#..................#",
          "####################",
      },
      0.1);
}

SimConfig threeRobots() {
  SimConfig c;
  c.robot_count = 3;
  c.sensor_range = 0.3;
  c.speed = 0.05;
  c.seed = 7;
  return c;
}

TEST(MakeSimulation, BuildsWithRandomSeededStarts) {
  Result<std::unique_ptr<Simulation>> a = makeSimulation(room(), threeRobots());
  Result<std::unique_ptr<Simulation>> b = makeSimulation(room(), threeRobots());
  ASSERT_TRUE(a.ok()) << a.error().message;
  ASSERT_TRUE(b.ok());
  const Simulation& sim = *a.value();
  EXPECT_EQ(sim.robotCount(), 3);
  EXPECT_EQ(sim.iteration(), 0);
  EXPECT_EQ(sim.config().strategy, "discoverage");
  for (int i = 0; i < 3; ++i) EXPECT_EQ(sim.robots()[i].position, b.value()->robots()[i].position);
}

TEST(MakeSimulation, ErrorsSayWhere) {
  SimConfig c = threeRobots();
  c.speed = -1.0;
  Result<std::unique_ptr<Simulation>> r = makeSimulation(room(), c);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().where, "configuration");
  EXPECT_NE(r.error().message.find("speed"), std::string::npos);

  c = threeRobots();
  c.strategy = "no_such_strategy";
  r = makeSimulation(room(), c);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().where, "strategy");

  c = threeRobots();
  c.starts = {{0.85, 0.35}};  // inside the block
  r = makeSimulation(room(), c);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().where, "starts");
  EXPECT_NE(r.error().message.find("obstacle"), std::string::npos);

  c = threeRobots();
  c.robot_count = 1000;  // more robots than free cells
  r = makeSimulation(room(), c);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("not enough free cells"), std::string::npos);

  EXPECT_EQ(makeSimulation(room(), threeRobots(), nullptr).error().where, "strategy");
}

TEST(MakeSimulation, NumbersOutsideWhatTheTypesHoldAreRefused) {
  SimConfig fast = threeRobots();
  fast.speed = 0.5;  // > range 0.3
  Result<std::unique_ptr<Simulation>> made = makeSimulation(room(), fast);
  ASSERT_FALSE(made.ok());
  EXPECT_NE(made.error().message.find("speed: must not exceed the sensing range"), std::string::npos)
      << made.error().message;
  for (const double resolution : {1e-300, 1e300}) {
    TruthMap odd = room();
    odd.geometry.resolution = resolution;
    made = makeSimulation(std::move(odd), threeRobots());
    ASSERT_FALSE(made.ok());
    EXPECT_EQ(made.error().where, "map");
  }
  TruthMap far = room();
  far.geometry.origin = {1e308, 0.0};
  made = makeSimulation(std::move(far), threeRobots());
  ASSERT_FALSE(made.ok());
  EXPECT_EQ(made.error().message, "origin must lie within 1e9 m of (0, 0) in x and y");
}

TEST(MakeSimulation, TheAutomaticStallLimitIsBoundedNotWrapped) {
  SimConfig slow;
  slow.speed = 1e-8;
  EXPECT_EQ(effectiveStallLimit(slow, 20.0, 10.0), 1'000'000'000);
  slow.speed = 1e-6;
  EXPECT_EQ(effectiveStallLimit(slow, 20.0, 10.0), 60'000'000);
  slow.speed = 10.0;
  EXPECT_EQ(effectiveStallLimit(slow, 20.0, 10.0), 200);
}

TEST(MakeSimulation, TheAutomaticIterationCapGrowsWithTheExplorableAreaPerRobot) {
  SimConfig c;  // max_iterations 0: auto; r = 2 m, v = 0.1 m/iteration, one robot: 0.4 m² per iteration
  ASSERT_EQ(c.max_iterations, 0);
  EXPECT_EQ(effectiveIterationCap(c, 0.0), kAutoCapMinimum);
  EXPECT_EQ(effectiveIterationCap(c, 100.0), kAutoCapMinimum);  // 50 · 250 iterations is below the minimum
  EXPECT_EQ(effectiveIterationCap(c, 1000.0), 125000);          // 50 · 1000 / 0.4
  c.robot_count = 4;
  EXPECT_EQ(effectiveIterationCap(c, 1000.0), 31250);
  c.speed = 1e-9;
  EXPECT_EQ(effectiveIterationCap(c, 1000.0), 1'000'000'000);
  c.max_iterations = 7;  // given: used as it is
  EXPECT_EQ(effectiveIterationCap(c, 1000.0), 7);
}

TEST(MakeSimulation, ARunStopsAtItsIterationCap) {
  SimConfig c = threeRobots();
  auto made = makeSimulation(room(), c);
  ASSERT_TRUE(made.ok()) << made.error().message;
  EXPECT_EQ(made.value()->iterationCap(), effectiveIterationCap(c, made.value()->explorableArea()));
  c.max_iterations = 3;
  c.sensor_range = 0.1;  // far from complete after 3 iterations
  made = makeSimulation(room(), c);
  ASSERT_TRUE(made.ok()) << made.error().message;
  Simulation& sim = *made.value();
  EXPECT_EQ(sim.iterationCap(), 3);
  while (sim.step()) {
  }
  EXPECT_EQ(sim.status(), RunStatus::MaxIterations);
  EXPECT_EQ(sim.iteration(), 3);
}

TEST(MakeSimulation, TheRunNamesTheStrategyObjectNotTheConfig) {
  SimConfig c = threeRobots();
  c.strategy = "mindist";  // ignored: the object below decides
  c.robot_count = 9;       // ignored: the starts decide
  c.starts = {{0.25, 0.25}, {1.55, 0.35}};
  auto b = makeStrategy("discoverage", {{"theta", 0.25}});
  ASSERT_TRUE(b.ok());
  Result<std::unique_ptr<Simulation>> r = makeSimulation(room(), c, std::move(b).value());
  ASSERT_TRUE(r.ok()) << r.error().message;
  const SimConfig& used = r.value()->config();
  EXPECT_EQ(used.strategy, "discoverage");
  EXPECT_EQ(used.robot_count, 2);
  ASSERT_FALSE(used.strategy_parameters.empty());
  EXPECT_EQ(used.strategy_parameters[0].first, "theta");
  EXPECT_EQ(used.strategy_parameters[0].second, 0.25);
  // The recorded configuration builds the same strategy again.
  const auto again = makeStrategy(used.strategy, used.strategy_parameters);
  ASSERT_TRUE(again.ok()) << (again.ok() ? "" : again.error().message);
  EXPECT_EQ(again.value()->parameterValues(), r.value()->strategy().parameterValues());
}

TEST(MakeSimulation, DecisionsOfTheLastStepAreReadable) {
  Result<std::unique_ptr<Simulation>> r = makeSimulation(room(), threeRobots());
  ASSERT_TRUE(r.ok());
  Simulation& sim = *r.value();
  ASSERT_EQ(sim.decisions().size(), 3u);
  for (const Decision& d : sim.decisions()) EXPECT_EQ(d.mode, RobotMode::Idle);
  ASSERT_TRUE(sim.step());
  int exploring = 0;
  for (int i = 0; i < 3; ++i) {
    const Decision& d = sim.decisions()[i];
    const Vec2 from = sim.decisionPositions()[i];
    EXPECT_EQ(from, sim.trajectory()[static_cast<std::size_t>(i)].position);  // iteration 0
    EXPECT_EQ(sim.robots()[i].mode, d.mode);
    if (d.mode != RobotMode::Explore) continue;
    ++exploring;
    EXPECT_GT(d.goal_distance, 0.0);
    // The integrator moved the robot toward its goal point by v (no obstacle in the way here or
    // a shorter move).
    const Vec2 goal = goalPoint(from, d);
    EXPECT_NEAR(distance(from, goal), d.goal_distance, 1e-12);
    EXPECT_LE(distance(sim.robots()[i].position, goal), distance(from, goal) + 1e-12);
  }
  EXPECT_GT(exploring, 0);
}

}  // namespace
}  // namespace dc
