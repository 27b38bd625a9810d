#include "discoverage/sim/simulation.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "discoverage/core/line_of_sight.hpp"
#include "discoverage/core/sensor.hpp"
#include "run_checks.hpp"
#include "test_maps.hpp"

namespace dc {
namespace {


using test::randomWalledTruth;

Simulation makeSim(const TruthMap& truth, SimConfig c, std::vector<Vec2> starts) {
  auto b = makeStrategy(c.strategy, c.strategy_parameters);
  EXPECT_TRUE(b.ok()) << (b.ok() ? "" : b.error().message);
  EXPECT_TRUE(checkStarts(truth, starts, c.robot_radius).ok());
  return Simulation(truth, c, std::move(starts), std::move(b).value());
}

SimConfig smallConfig(std::string strategy) {
  SimConfig c;
  c.strategy = std::move(strategy);
  c.sensor_range = 0.4;
  c.speed = 0.1;
  c.max_iterations = 3000;
  return c;
}

TEST(Simulation, ExploresTheRoomsMapCompletely) {
  for (const char* name : {"discoverage", "mindist"}) {
    const TruthMap truth = test::roomsMap();
    Simulation sim = makeSim(truth, smallConfig(name), {{0.55, 0.25}});
    sim.run();
    EXPECT_EQ(sim.status(), RunStatus::Complete) << name;
    EXPECT_DOUBLE_EQ(sim.history().back().explored_fraction, 1.0) << name;
    // The explored area never decreases and never beats the optimum bound.
    for (std::size_t k = 1; k < sim.history().size(); ++k) {
      EXPECT_GE(sim.history()[k].explored_m2, sim.history()[k - 1].explored_m2);
      EXPECT_LE(sim.history()[k].explored_m2, sim.history()[k].optimum_m2 + 1e-9);
    }
  }
}

TEST(Simulation, MultiRobotRunsCompleteAndReportUnemployedRobots) {
  const TruthMap truth = test::roomsMap();
  SimConfig c = smallConfig("discoverage");
  Simulation sim = makeSim(truth, c, {{0.55, 0.25}, {2.55, 0.95}, {1.45, 0.45}});
  sim.run();
  EXPECT_EQ(sim.status(), RunStatus::Complete);
  EXPECT_DOUBLE_EQ(sim.history().back().explored_fraction, 1.0);
  int unemployed = 0;
  for (const auto& m : sim.history()) unemployed += m.unemployed_robots;
  EXPECT_GE(unemployed, 0);
}

TEST(Simulation, SameSeedSameRunBitForBit) {
  const TruthMap truth = randomWalledTruth(40, 30, 0.12, 9);
  SimConfig c = smallConfig("discoverage");
  c.dynamics = DynamicsKind::Unicycle;
  c.unicycle.heading_noise = 0.05;
  c.unicycle.position_noise = 0.005;
  c.robot_count = 3;
  c.seed = 77;
  std::mt19937_64 rng(c.seed);
  const std::vector<Vec2> starts = randomStarts(truth, 3, 0.0, rng);
  ASSERT_EQ(starts.size(), 3u);
  Simulation a = makeSim(truth, c, starts);
  Simulation b = makeSim(truth, c, starts);
  a.run();
  b.run();
  ASSERT_EQ(a.trajectory().size(), b.trajectory().size());
  for (std::size_t k = 0; k < a.trajectory().size(); ++k) {
    ASSERT_EQ(a.trajectory()[k].position, b.trajectory()[k].position) << k;
    ASSERT_EQ(a.trajectory()[k].heading, b.trajectory()[k].heading) << k;
  }
  EXPECT_EQ(a.belief().knowledge(), b.belief().knowledge());
}

TEST(Simulation, RobotsNeverCrossWallsOnRandomMaps) {
  for (unsigned seed = 0; seed < 12; ++seed) {
    const TruthMap truth = randomWalledTruth(36, 28, 0.2, 300 + seed);
    SimConfig c = smallConfig(seed % 2 ? "mindist" : "discoverage");
    c.dynamics = seed % 3 == 0 ? DynamicsKind::Unicycle : DynamicsKind::Integrator;
    c.unicycle.heading_noise = 0.2;
    c.unicycle.position_noise = 0.03;
    c.speed = 0.05 + 0.02 * (seed % 4);
    c.max_iterations = 400;
    c.seed = seed;
    std::mt19937_64 rng(seed);
    const std::vector<Vec2> starts = randomStarts(truth, 1 + static_cast<int>(seed % 3), 0.0, rng);
    ASSERT_FALSE(starts.empty());
    Simulation sim = makeSim(truth, c, starts);
    sim.run();
    test::expectNeverCrossesAWall(truth, sim, "seed " + std::to_string(seed));
  }
}

TEST(Simulation, StopsAtTheIterationCap) {
  const TruthMap truth = test::roomsMap();
  SimConfig c = smallConfig("mindist");
  c.max_iterations = 5;
  Simulation sim = makeSim(truth, c, {{0.55, 0.25}});
  sim.run();
  EXPECT_EQ(sim.status(), RunStatus::MaxIterations);
  EXPECT_EQ(sim.iteration(), 5);
  EXPECT_EQ(sim.history().size(), 6u);
}

TEST(Simulation, KeepsCoveringAfterCompletionWhenAsked) {
  const TruthMap truth = test::roomsMap();
  SimConfig c = smallConfig("discoverage");
  c.coverage_iterations = 30;
  Simulation sim = makeSim(truth, c, {{0.55, 0.25}, {2.55, 0.95}});
  sim.run();
  ASSERT_EQ(sim.status(), RunStatus::Complete);
  EXPECT_EQ(sim.iteration(), sim.completedAt() + 30);
  EXPECT_EQ(sim.history().back().unemployed_robots, 2);
}

TEST(StartChecks, NameTheRobotAndTheProblem) {
  const TruthMap truth = test::drawTruth({
      "#######",
      "#..#..#",
      "#..#.##",
      "#######",
  });
  EXPECT_NE(checkStarts(truth, std::vector<Vec2>{{10.0, 1.0}}, 0.0).error().message.find("outside the map"), std::string::npos);
  EXPECT_NE(checkStarts(truth, std::vector<Vec2>{{0.5, 1.5}}, 0.0).error().message.find("inside an obstacle"), std::string::npos);
  EXPECT_NE(checkStarts(truth, std::vector<Vec2>{{1.5, 1.5}, {1.5, 1.5}}, 0.0).error().message.find("coincides"), std::string::npos);
  EXPECT_NE(checkStarts(truth, std::vector<Vec2>{{1.5, 1.5}}, 1.0).error().message.find("robot radius"), std::string::npos);
  EXPECT_TRUE(checkStarts(truth, std::vector<Vec2>{{1.5, 1.5}, {4.5, 2.5}}, 0.0).ok());
}

TEST(Motion, ClosesInOnAWallStraightAheadInsteadOfSlidingByNothing) {
  // Heading north (cos(pi/2) is 6e-17, not 0) toward a free cell with a wall behind it: the
  // robot must advance to just short of the wall, not "slide" east by 1e-17 m.
  const auto blocking = test::drawMask({"...#...", ".......", "......."});
  const GridGeometry geo{7, 3, 0.05, {0.0, 0.0}};
  const Vec2 from{3.5 * 0.05, 0.0029 * 0.05};
  const Vec2 to = moveSafely(blocking, geo, from, 0.1 * unitVector(std::numbers::pi / 2));
  EXPECT_GT(to.y, 1.99 * 0.05);
  EXPECT_LT(to.y, 2.0 * 0.05);
  EXPECT_NEAR(to.x, from.x, 1e-12);
}

TEST(Motion, SlidesAlongAWall) {
  const auto blocking = test::drawMask({"#######", ".......", "......."});
  const GridGeometry geo{7, 3, 1.0, {0.0, 0.0}};
  const Vec2 to = moveSafely(blocking, geo, {1.5, 1.5}, {1.0, 1.0});
  EXPECT_NEAR(to.x, 2.5, 1e-12);  // the x component survives in full
  EXPECT_LT(to.y, 2.0);
}

TEST(Motion, MoveSafelyNeverEntersBlockedCells) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (unsigned m = 0; m < 20; ++m) {
    const auto blocking = test::randomMask(20, 15, 0.3, 900 + m);
    const GridGeometry geo{20, 15, 0.25, {1.0, -2.0}};
    for (int k = 0; k < 300; ++k) {
      int c = static_cast<int>(unit(rng) * 300);
      if (blocking[c]) continue;
      const Vec2 from = geo.cellCentre(c) + Vec2{(unit(rng) - 0.5) * 0.2, (unit(rng) - 0.5) * 0.2};
      const Vec2 step = (unit(rng) * 1.5) * unitVector(unit(rng) * 6.3);
      const Vec2 to = moveSafely(blocking, geo, from, step);
      ASSERT_TRUE(geo.containsPoint(to));
      ASSERT_EQ(blocking.at(geo.cellAt(to)), 0);
      ASSERT_TRUE(segmentClear(blocking, geo, from, to));
      ASSERT_LE(distance(from, to), norm(step) + 1e-12);
    }
  }
}

}  // namespace
}  // namespace dc
