#include "discoverage/control/controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "discoverage/sim/experiment.hpp"
#include "test_maps.hpp"

namespace dc {
namespace {


// The belief in the ROS convention: -1 unknown, 0 free, 100 obstacle.
std::vector<std::int8_t> occupancy(const BeliefMap& b) {
  std::vector<std::int8_t> out(static_cast<std::size_t>(b.geometry().cellCount()));
  for (int i = 0; i < b.geometry().cellCount(); ++i)
    out[static_cast<std::size_t>(i)] =
        b.at(i) == Knowledge::Unknown ? -1 : (b.at(i) == Knowledge::Free ? 0 : 100);
  return out;
}

std::vector<Pose> poses(const Simulation& sim) {
  std::vector<Pose> out;
  for (const RobotState& r : sim.robots()) out.push_back({r.position, r.heading});
  return out;
}

void expectSameDecision(const Decision& a, const Decision& b, int iteration, int robot) {
  EXPECT_EQ(a.mode, b.mode) << "iteration " << iteration << " robot " << robot;
  EXPECT_EQ(a.heading, b.heading) << "iteration " << iteration << " robot " << robot;
  EXPECT_EQ(a.goal_distance, b.goal_distance) << "iteration " << iteration << " robot " << robot;
}

// Drives two controllers from the simulation's own belief and poses — one fed the whole map every
// iteration, one fed only the window that changed — and checks both against the simulation's
// decisions at every iteration of a whole run.
void checkAgainstSimulation(SimConfig c) {
  Result<std::unique_ptr<Simulation>> made = makeSimulation(test::roomsMap(), c);
  ASSERT_TRUE(made.ok()) << made.error().message;
  Simulation& sim = *made.value();
  Result<Controller> whole = Controller::make(controllerConfig(c));
  Result<Controller> windowed = Controller::make(controllerConfig(c));
  ASSERT_TRUE(whole.ok() && windowed.ok());
  const GridGeometry& geo = sim.belief().geometry();
  std::vector<std::int8_t> map = occupancy(sim.belief());
  ASSERT_TRUE(windowed.value().setMap({geo, map}).ok());
  int explored_iterations = 0;
  int steps = 0;
  while (true) {
    map = occupancy(sim.belief());
    ASSERT_TRUE(whole.value().setMap({geo, map}).ok());
    const std::vector<Pose> p = poses(sim);
    const Result<std::span<const RobotCommand>> a = whole.value().decide(p);
    ASSERT_TRUE(a.ok()) << a.error().message;
    const std::vector<RobotCommand> from_whole(a.value().begin(), a.value().end());
    const Result<std::span<const RobotCommand>> b = windowed.value().decide(p);
    ASSERT_TRUE(b.ok()) << b.error().message;
    if (!sim.step()) break;
    ++steps;
    const int k = sim.iteration() - 1;
    ASSERT_EQ(sim.decisions().size(), from_whole.size());
    for (int r = 0; r < sim.robotCount(); ++r) {
      expectSameDecision(from_whole[r].decision, sim.decisions()[r], k, r);
      expectSameDecision(b.value()[r].decision, sim.decisions()[r], k, r);
      EXPECT_EQ(from_whole[r].goal, goalPoint(p[r].position, sim.decisions()[r]));
      if (c.dynamics == DynamicsKind::Unicycle && from_whole[r].unicycle.turning) {
        // Without noise the simulated robot turned by exactly the commanded turn.
        EXPECT_EQ(sim.robots()[r].heading, wrapAngle(p[r].heading + from_whole[r].unicycle.turn));
      }
    }
    if (!whole.value().explorationComplete()) ++explored_iterations;
    if (::testing::Test::HasFailure()) return;
    // What sensing changed this iteration, as a SLAM map update would carry it.
    const CellBox box = sim.belief().changedBox();
    if (box.empty()) continue;
    map = occupancy(sim.belief());
    std::vector<std::int8_t> window;
    for (int y = box.min_y; y <= box.max_y; ++y)
      for (int x = box.min_x; x <= box.max_x; ++x) window.push_back(map[static_cast<std::size_t>(geo.index({x, y}))]);
    ASSERT_TRUE(windowed.value()
                    .updateMap({box.min_x, box.min_y, box.max_x - box.min_x + 1, box.max_y - box.min_y + 1, window})
                    .ok());
  }
  EXPECT_GT(steps, 20);
  EXPECT_GT(explored_iterations, 10);
}

TEST(Controller, GivesTheSimulationsDecisionsBitForBit) {
  SimConfig c;
  c.robot_count = 3;
  c.sensor_range = 0.5;
  c.speed = 0.05;
  c.seed = 3;
  c.coverage_iterations = 20;  // the coverage fallback too
  checkAgainstSimulation(c);
  // Small frontier clusters ignored by both.
  c.seed = 4;
  c.min_frontier_size = 0.3;
  checkAgainstSimulation(c);
}

TEST(Controller, GivesTheSimulationsDecisionsWithInflationAndOtherStrategies) {
  for (const char* strategy : {"mindist", "coordinated"}) {
    SCOPED_TRACE(strategy);
    SimConfig c;
    c.strategy = strategy;
    c.robot_count = 2;
    c.sensor_range = 0.4;
    c.speed = 0.05;
    c.robot_radius = 0.05;
    c.seed = 11;
    checkAgainstSimulation(c);
  }
}

TEST(Controller, GivesTheUnicycleCommandsOfTheSimulation) {
  SimConfig c;
  c.robot_count = 2;
  c.sensor_range = 0.5;
  c.speed = 0.05;
  c.dynamics = DynamicsKind::Unicycle;
  c.seed = 5;
  c.max_iterations = 300;
  checkAgainstSimulation(c);
}

// The whole rooms map known, two unicycle robots sent to places in other rooms: driving the
// commands (turn or straight drive, as the dynamics would) brings both there through free cells
// only, where they turn Idle; an unreachable goal (inside a wall) leaves its robot Idle at once.
TEST(Controller, CommandsTowardGoalsDriveTheGeodesicPathsThere) {
  const TruthMap truth = test::roomsMap();
  std::vector<std::int8_t> cells;
  for (const Truth t : truth.cells) cells.push_back(t == Truth::Free ? 0 : 100);
  ControllerConfig config;
  config.dynamics = DynamicsKind::Unicycle;
  config.speed = 0.05;
  config.unicycle.turn_rate = 0.5;
  Result<Controller> made = Controller::make(config);
  ASSERT_TRUE(made.ok());
  Controller& c = made.value();
  ASSERT_TRUE(c.setMap({truth.geometry, cells}).ok());
  std::vector<Pose> p{{{0.25, 0.95}, 0.0}, {{2.75, 0.25}, 3.0}};
  const std::vector<Vec2> goals{{2.65, 0.95}, {0.35, 0.25}};  // room C, room A
  EXPECT_EQ(c.commandsToward(p, goals, 0.02).error().where, "goals");  // no decide() yet
  ASSERT_TRUE(c.decide(p).ok());
  EXPECT_EQ(c.commandsToward(p, std::span(goals).first(1), 0.02).error().where, "goals");
  EXPECT_EQ(c.commandsToward(p, goals, -1.0).error().where, "goals");
  const GridGeometry& g = truth.geometry;
  int iterations = 0;
  for (; iterations < 2000; ++iterations) {
    ASSERT_TRUE(c.decide(p).ok());
    const auto commands = c.commandsToward(p, goals, 0.02);
    ASSERT_TRUE(commands.ok()) << commands.error().message;
    bool all_idle = true;
    for (std::size_t r = 0; r < p.size(); ++r) {
      const RobotCommand& rc = commands.value()[r];
      if (rc.decision.mode == RobotMode::Idle) continue;
      all_idle = false;
      EXPECT_EQ(rc.decision.mode, RobotMode::Cover);
      if (rc.unicycle.turning)
        p[r].heading = wrapAngle(p[r].heading + rc.unicycle.turn);
      else
        p[r].position += rc.unicycle.forward * unitVector(p[r].heading);
      ASSERT_EQ(truth.cells.at(g.cellAt(p[r].position)), Truth::Free)
          << "robot " << r << " at iteration " << iterations;
    }
    if (all_idle) break;
  }
  EXPECT_LT(iterations, 2000);
  for (std::size_t r = 0; r < p.size(); ++r) EXPECT_LE(distance(p[r].position, goals[r]), 0.02);
  ASSERT_TRUE(c.decide(p).ok());
  const std::vector<Vec2> wall{{0.05, 0.05}, {0.35, 0.25}};
  const auto stuck = c.commandsToward(p, wall, 0.02);
  ASSERT_TRUE(stuck.ok());
  EXPECT_EQ(stuck.value()[0].decision.mode, RobotMode::Idle);
  EXPECT_EQ(stuck.value()[0].unicycle.forward, 0.0);
}

GridGeometry tiny() { return GridGeometry{4, 3, 0.5, {-1.0, 2.0}}; }

TEST(Controller, RejectsBadInputAndKeepsItsState) {
  ControllerConfig bad;
  bad.strategy = "nope";
  EXPECT_EQ(Controller::make(bad).error().where, "strategy");
  bad = ControllerConfig{};
  bad.speed = 0.0;
  EXPECT_NE(Controller::make(bad).error().message.find("speed"), std::string::npos);
  bad = ControllerConfig{};
  bad.thresholds = {70, 60};
  EXPECT_NE(Controller::make(bad).error().message.find("free_max"), std::string::npos);

  Result<Controller> made = Controller::make(ControllerConfig{});
  ASSERT_TRUE(made.ok());
  Controller& c = made.value();
  const std::vector<Pose> one{{{0.0, 2.5}, 0.0}};
  EXPECT_EQ(c.decide(one).error().where, "map");
  EXPECT_EQ(c.updateMap({0, 0, 1, 1, std::vector<std::int8_t>{0}}).error().where, "map");
  std::vector<std::int8_t> cells(12, -1);
  EXPECT_NE(c.setMap({tiny(), std::span(cells).first(11)}).error().message.find("needs 12 values, got 11"),
            std::string::npos);
  cells[5] = 101;
  EXPECT_NE(c.setMap({tiny(), cells}).error().message.find("cell 5"), std::string::npos);
  EXPECT_FALSE(c.hasMap());
  cells.assign(12, 0);
  ASSERT_TRUE(c.setMap({tiny(), cells}).ok());
  EXPECT_NE(c.updateMap({3, 0, 2, 1, std::vector<std::int8_t>{0, 0}}).error().message.find("inside"),
            std::string::npos);
  EXPECT_EQ(c.decide({}).error().where, "poses");
  EXPECT_NE(c.decide(std::vector<Pose>{{{1.01, 2.5}, 0.0}}).error().message.find("outside the map"),
            std::string::npos);
  EXPECT_EQ(c.decide(std::vector<Pose>{{{1e300, -1e300}, 0.0}}).error().where, "poses");
  EXPECT_EQ(c.decide(std::vector<Pose>{{{0.0, 2.5}, std::nan("")}}).error().where, "poses");
  EXPECT_TRUE(c.decide(one).ok());
}

TEST(Controller, ThresholdsAndMapsThatTakeKnowledgeBack) {
  Result<Controller> made = Controller::make(ControllerConfig{});
  ASSERT_TRUE(made.ok());
  Controller& c = made.value();
  // 10 free, 19 free, 20..64 unknown, 65 and 100 obstacle, -1 unknown.
  std::vector<std::int8_t> cells{10, 19, 20, 64, 65, 100, -1, 0, 0, 0, 0, 0};
  ASSERT_TRUE(c.setMap({tiny(), cells}).ok());
  const std::vector<Knowledge> expected{Knowledge::Free,     Knowledge::Free,    Knowledge::Unknown,
                                        Knowledge::Unknown,  Knowledge::Obstacle, Knowledge::Obstacle,
                                        Knowledge::Unknown};
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(c.belief().at(static_cast<int>(i)), expected[i]) << i;
  // An obstacle that turns out free (a SLAM correction) is free afterwards.
  ASSERT_TRUE(c.updateMap({0, 1, 2, 1, std::vector<std::int8_t>{0, -1}}).ok());  // cells 4, 5
  EXPECT_EQ(c.belief().at(4), Knowledge::Free);
  EXPECT_EQ(c.belief().at(5), Knowledge::Unknown);
  EXPECT_EQ(c.belief().at(0), Knowledge::Free);
  ASSERT_TRUE(c.decide(std::vector<Pose>{{{-0.75, 2.25}, 0.0}}).ok());
  EXPECT_FALSE(c.explorationComplete());  // unknown cells next to free ones remain

  // All known: exploration is complete, and the robots cover; two robots, then one.
  cells.assign(12, 0);
  ASSERT_TRUE(c.setMap({tiny(), cells}).ok());
  const Result<std::span<const RobotCommand>> two =
      c.decide(std::vector<Pose>{{{-0.75, 2.25}, 0.0}, {{0.75, 3.25}, 0.0}});
  ASSERT_TRUE(two.ok());
  EXPECT_TRUE(c.explorationComplete());
  ASSERT_EQ(two.value().size(), 2u);
  for (const RobotCommand& k : two.value()) EXPECT_NE(k.decision.mode, RobotMode::Explore);
  EXPECT_EQ(c.decide(std::vector<Pose>{{{-0.75, 2.25}, 0.0}}).value().size(), 1u);
}

TEST(Controller, BlacklistedRegionsHoldNoFrontierUntilTheMapKnowsThem) {
  Result<Controller> made = Controller::make(ControllerConfig{});
  ASSERT_TRUE(made.ok());
  Controller& c = made.value();
  // tiny(): 4 x 3 cells of 0.5 m from (-1, 2). Left column free, the rest unknown.
  std::vector<std::int8_t> cells(12, -1);
  for (int y = 0; y < 3; ++y) cells[static_cast<std::size_t>(y * 4)] = 0;
  EXPECT_EQ(c.setBlacklist({}, 0.0).error().where, "blacklist");
  EXPECT_EQ(c.setBlacklist(std::vector<Vec2>{{std::nan(""), 0.0}}, 1.0).error().where, "blacklist");
  // Set before the map: kept for it. Column 1 (centres x = -0.25) within 0.3 m of x = -0.2.
  const std::vector<Vec2> column1{{-0.2, 2.25}, {-0.2, 2.75}, {-0.2, 3.25}};
  ASSERT_TRUE(c.setBlacklist(column1, 0.3).ok());
  ASSERT_TRUE(c.setMap({tiny(), cells}).ok());
  EXPECT_EQ(c.blacklist().size(), 3u);
  for (int y = 0; y < 3; ++y) {
    EXPECT_EQ(c.belief().at(y * 4 + 1), Knowledge::Obstacle) << y;  // blacklisted, unknown
    EXPECT_EQ(c.belief().at(y * 4 + 2), Knowledge::Unknown) << y;   // beyond the radius
    EXPECT_EQ(c.belief().at(y * 4), Knowledge::Free) << y;          // known: unaffected
  }
  const std::vector<Pose> one{{{-0.75, 2.75}, 0.0}};
  ASSERT_TRUE(c.decide(one).ok());
  EXPECT_TRUE(c.explorationComplete());  // the only frontier faced column 1
  EXPECT_NE(c.decide(one).value()[0].decision.mode, RobotMode::Explore);

  // The map learns cell (1, 1) is free: known again, and its unknown neighbour (2, 1) is frontier.
  ASSERT_TRUE(c.updateMap({1, 1, 1, 1, std::vector<std::int8_t>{0}}).ok());
  EXPECT_EQ(c.belief().at(5), Knowledge::Free);
  ASSERT_TRUE(c.decide(one).ok());
  EXPECT_FALSE(c.explorationComplete());

  // Cleared: the unknown cells are unknown again.
  ASSERT_TRUE(c.setMap({tiny(), cells}).ok());
  ASSERT_TRUE(c.setBlacklist({}, 0.3).ok());
  EXPECT_TRUE(c.blacklist().empty());
  for (int y = 0; y < 3; ++y) EXPECT_EQ(c.belief().at(y * 4 + 1), Knowledge::Unknown) << y;
  const Result<std::span<const RobotCommand>> again = c.decide(one);
  ASSERT_TRUE(again.ok());
  EXPECT_FALSE(c.explorationComplete());
  EXPECT_EQ(again.value()[0].decision.mode, RobotMode::Explore);
  // A centre far off the grid blacklists nothing and converts nothing out of range.
  ASSERT_TRUE(c.setBlacklist(std::vector<Vec2>{{1e300, -1e300}}, 0.5).ok());
  for (int y = 0; y < 3; ++y) EXPECT_EQ(c.belief().at(y * 4 + 1), Knowledge::Unknown) << y;
}

// 30 x 7 cells of 0.1 m from (0, 0): a dead-end corridor on row 3 (x = 1..4) whose end (0, 3) is
// unknown, so its only frontier cell is (1, 3); a room x = 5..28 whose right side x = 29 is
// unknown, a frontier of 7 cells (0.7 m) along x = 28.
std::vector<std::int8_t> pocketAndRoom(GridGeometry& geo) {
  geo = GridGeometry{30, 7, 0.1, {0.0, 0.0}};
  std::vector<std::int8_t> cells(static_cast<std::size_t>(geo.cellCount()), 100);
  for (int y = 0; y < 7; ++y)
    for (int x = 5; x < 30; ++x) cells[static_cast<std::size_t>(geo.index({x, y}))] = x == 29 ? -1 : 0;
  for (int x = 1; x < 5; ++x) cells[static_cast<std::size_t>(geo.index({x, 3}))] = 0;
  cells[static_cast<std::size_t>(geo.index({0, 3}))] = -1;
  return cells;
}

TEST(Controller, IgnoresFrontierClustersSmallerThanMinFrontierSize) {
  ControllerConfig bad;
  bad.min_frontier_size = -0.1;
  EXPECT_NE(Controller::make(bad).error().message.find("min_frontier_size"), std::string::npos);
  bad.min_frontier_size = std::numeric_limits<double>::infinity();
  EXPECT_EQ(Controller::make(bad).error().where, "configuration");

  GridGeometry geo;
  std::vector<std::int8_t> cells = pocketAndRoom(geo);
  const std::vector<Pose> robot{{{0.65, 0.35}, 0.0}};  // cell (6, 3): the pocket is 5 cells west
  ControllerConfig config;
  config.strategy = "mindist";
  Result<Controller> keep_all = Controller::make(config);
  config.min_frontier_size = 0.3;  // between the pocket's 0.1 m and the room's 0.7 m
  Result<Controller> ignore_small = Controller::make(config);
  ASSERT_TRUE(keep_all.ok() && ignore_small.ok());
  for (Controller* c : {&keep_all.value(), &ignore_small.value()}) ASSERT_TRUE(c->setMap({geo, cells}).ok());

  // Nearest frontier: the pocket, unless it is ignored; then the room's far side.
  const RobotCommand west = keep_all.value().decide(robot).value()[0];
  EXPECT_EQ(west.decision.mode, RobotMode::Explore);
  EXPECT_LT(std::cos(west.decision.heading), -0.99);
  EXPECT_TRUE(keep_all.value().planner().ignoredFrontierCells().empty());
  const auto holds = [](const Controller& c, int cell) {
    return std::ranges::count(c.planner().frontierPartition().cells, cell) == 1;
  };
  const int pocket = geo.index({1, 3});
  EXPECT_TRUE(holds(keep_all.value(), pocket));
  const RobotCommand east = ignore_small.value().decide(robot).value()[0];
  EXPECT_EQ(east.decision.mode, RobotMode::Explore);
  EXPECT_GT(std::cos(east.decision.heading), 0.99);
  EXPECT_TRUE(std::ranges::equal(ignore_small.value().planner().ignoredFrontierCells(),
                                 std::vector<int>{pocket}));
  // (The search that mindist bounds reaches only part of the room's frontier.)
  EXPECT_FALSE(holds(ignore_small.value(), pocket));
  EXPECT_GT(ignore_small.value().planner().frontierPartition().total(), 0);
  EXPECT_FALSE(ignore_small.value().explorationComplete());

  // The room's side becomes known: only the pocket is left, which is no work when ignored.
  for (int y = 0; y < 7; ++y) cells[static_cast<std::size_t>(geo.index({29, y}))] = 100;
  for (Controller* c : {&keep_all.value(), &ignore_small.value()}) ASSERT_TRUE(c->setMap({geo, cells}).ok());
  ASSERT_TRUE(keep_all.value().decide(robot).ok());
  EXPECT_FALSE(keep_all.value().explorationComplete());
  const RobotCommand done = ignore_small.value().decide(robot).value()[0];
  EXPECT_TRUE(ignore_small.value().explorationComplete());
  EXPECT_NE(done.decision.mode, RobotMode::Explore);
}

TEST(MotionCommand, EnumNamesReadBack) {
  for (const auto& [value, name] : kDynamicsKindNames.entries) EXPECT_EQ(parseDynamicsKind(toString(value)), value);
  for (const auto& [value, name] : kRobotModeNames.entries) EXPECT_EQ(parseRobotMode(toString(value)), value);
  EXPECT_EQ(parseDynamicsKind("bicycle"), std::nullopt);
  EXPECT_EQ(kRobotModeNames.alternatives(), "explore, cover or idle");
}

TEST(MotionCommand, BangBangTurnsThenDrives) {
  const UnicycleParams u;  // turn 0.5 rad/iteration, tolerance 0.2 rad, gain 0.5
  const Decision d{RobotMode::Explore, 1.0, 0.3};
  UnicycleCommand c = unicycleCommand(u, 0.1, 0.0, d);
  EXPECT_TRUE(c.turning);
  EXPECT_EQ(c.turn, 0.5);
  EXPECT_EQ(c.forward, 0.0);
  c = unicycleCommand(u, 0.1, 0.9, d);  // within tolerance: drive min(v, gain * distance)
  EXPECT_FALSE(c.turning);
  EXPECT_EQ(c.forward, 0.1);
  c = unicycleCommand(u, 0.1, 0.9, Decision{RobotMode::Cover, 1.0, 0.05});
  EXPECT_EQ(c.forward, 0.025);
  c = unicycleCommand(u, 0.1, 3.0, Decision{RobotMode::Explore, -3.0, 1.0});  // across +-pi
  EXPECT_TRUE(c.turning);
  EXPECT_GT(c.turn, 0.0);
  EXPECT_FALSE(unicycleCommand(u, 0.1, 0.0, Decision{}).turning);  // idle: the zero command
  EXPECT_EQ(integratorStep(0.1, Decision{RobotMode::Cover, 0.0, 0.04}), 0.04);
  EXPECT_EQ(integratorStep(0.1, Decision{RobotMode::Explore, 0.0, 0.04}), 0.1);
  EXPECT_EQ(integratorStep(0.1, Decision{RobotMode::Idle, 0.0, 0.04}), 0.0);
}

}  // namespace
}  // namespace dc
