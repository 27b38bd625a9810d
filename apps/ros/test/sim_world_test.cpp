// The simulated world behind discoverage_sim_node, without ROS (C++17 like the node).
#include "sim_world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

std::unique_ptr<dc_ros::SimWorld> office(std::vector<dc_ros::Pose2D> starts,
                                         bool known_space_motion = false) {
  dc_ros::WorldConfig config;
  config.map_path = DISCOVERAGE_TEST_OFFICE;
  config.starts = std::move(starts);
  config.sensor_range = 2.0;
  config.known_space_motion = known_space_motion;
  std::string error;
  auto w = dc_ros::SimWorld::make(config, error);
  EXPECT_TRUE(w) << error;
  return w;
}

TEST(SimWorld, RejectsAMissingMapAndStartsOffTheFreeSpace) {
  dc_ros::WorldConfig config;
  config.map_path = "/nonexistent/map.txt";
  config.starts = {{1.0, 5.0, 0.0}};
  std::string error;
  EXPECT_FALSE(dc_ros::SimWorld::make(config, error));
  EXPECT_NE(error.find("/nonexistent/map.txt"), std::string::npos) << error;
  config.map_path = DISCOVERAGE_TEST_OFFICE;
  config.starts = {{0.05, 0.05, 0.0}};  // the outer wall
  EXPECT_FALSE(dc_ros::SimWorld::make(config, error));
  EXPECT_NE(error.find("start 0"), std::string::npos) << error;
  config.starts = {{-5.0, 5.0, 0.0}};  // off the map
  EXPECT_FALSE(dc_ros::SimWorld::make(config, error));
}

TEST(SimWorld, SensesIntoTheBeliefAndReportsTheChangedWindow) {
  auto w = office({{1.0, 5.0, 0.0}});
  const dc_ros::GridInfo g = w->grid();
  EXPECT_EQ(g.width, 200);
  EXPECT_EQ(g.height, 100);
  ASSERT_EQ(w->belief().size(), 20000u);
  EXPECT_EQ(w->exploredFraction(), 0.0);
  const dc_ros::BeliefWindow first = w->sense();
  ASSERT_GT(first.width, 0);
  EXPECT_EQ(first.cells.size(), static_cast<std::size_t>(first.width * first.height));
  // The window lies within r = 2 m (20 cells) of the robot's cell (10, 50) and matches the belief.
  EXPECT_GE(first.x0, 0);
  EXPECT_LE(first.x0 + first.width, 10 + 21);
  EXPECT_GE(first.y0, 50 - 21);
  for (int y = 0; y < first.height; ++y)
    for (int x = 0; x < first.width; ++x)
      EXPECT_EQ(first.cells[static_cast<std::size_t>(y * first.width + x)],
                w->belief()[static_cast<std::size_t>((first.y0 + y) * 200 + first.x0 + x)]);
  EXPECT_EQ(w->belief()[50 * 200 + 10], 0);  // its own cell is free
  const double explored = w->exploredFraction();
  EXPECT_GT(explored, 0.0);
  EXPECT_EQ(w->sense().width, 0);  // nothing new from the same place
  // Moving on shows more.
  for (int i = 0; i < 20; ++i) EXPECT_TRUE(w->move(0, 0.1, 0.0));
  EXPECT_NEAR(w->pose(0).x, 3.0, 1e-9);
  EXPECT_GT(w->sense().width, 0);
  EXPECT_GT(w->exploredFraction(), explored);
}

TEST(SimWorld, TurnsThenDrivesAndNeverEntersAWall) {
  auto w = office({{1.0, 5.0, 0.0}});
  const double half_pi = std::acos(0.0);
  EXPECT_TRUE(w->move(0, 0.0, half_pi));
  EXPECT_NEAR(w->pose(0).yaw, half_pi, 1e-12);
  // Drive 20 m toward +y: the outer wall stops the robot inside the map, on free space.
  bool cut = false;
  for (int i = 0; i < 200; ++i) cut = !w->move(0, 0.1, 0.0) || cut;
  EXPECT_TRUE(cut);
  EXPECT_LT(w->pose(0).y, 10.0 - 0.1);
  EXPECT_GT(w->pose(0).y, 5.0);
  EXPECT_NEAR(w->pose(0).x, 1.0, 1e-9);
}

// Known-space motion (as dc::Simulation moves): a robot that senses once at (1, 5) and then
// drives along +x without sensing again stops at the edge of what it saw, r = 2 m ahead; the
// truth would let it go on.
TEST(SimWorld, KnownSpaceMotionStopsWhereTheKnowledgeEnds) {
  auto known = office({{1.0, 5.0, 0.0}}, true);
  auto truth = office({{1.0, 5.0, 0.0}});
  known->sense();
  truth->sense();
  int cut = 0;
  for (int i = 0; i < 30; ++i) {
    cut += known->moveAll({{0.1, 0.0}});
    EXPECT_EQ(truth->moveAll({{0.1, 0.0}}), 0);
  }
  EXPECT_GT(cut, 0);
  EXPECT_LE(known->pose(0).x, 3.0 + 0.1);
  EXPECT_GT(known->pose(0).x, 2.5);
  EXPECT_NEAR(truth->pose(0).x, 4.0, 1e-9);
  const dc_ros::GridInfo g = known->grid();
  const int cx = static_cast<int>((known->pose(0).x - g.origin_x) / g.resolution);
  const int cy = static_cast<int>((known->pose(0).y - g.origin_y) / g.resolution);
  EXPECT_EQ(known->belief()[static_cast<std::size_t>(cy * g.width + cx)], 0);
}

// The move_base stand-in's steps: along a known free path to a goal, at most `speed` per step,
// Arrived within the tolerance; a goal beyond the known map is Unreachable and nothing moves.
TEST(SimWorld, StepTowardFollowsAKnownPathOrReportsItUnreachable) {
  auto w = office({{1.0, 5.0, 0.0}}, true);
  w->sense();
  EXPECT_EQ(w->stepToward(0, 18.0, 5.0, 0.1, 0.05), dc_ros::GoalProgress::Unreachable);
  EXPECT_EQ(w->pose(0).x, 1.0);
  dc_ros::GoalProgress p = dc_ros::GoalProgress::Moving;
  int steps = 0;
  for (; steps < 100 && p == dc_ros::GoalProgress::Moving; ++steps) {
    const dc_ros::Pose2D before = w->pose(0);
    p = w->stepToward(0, 2.5, 5.5, 0.1, 0.05);
    EXPECT_LE(std::hypot(w->pose(0).x - before.x, w->pose(0).y - before.y), 0.1 + 1e-12);
    w->sense();
  }
  EXPECT_EQ(p, dc_ros::GoalProgress::Arrived);
  EXPECT_LT(steps, 40);
  EXPECT_LE(std::hypot(w->pose(0).x - 2.5, w->pose(0).y - 5.5), 0.05);
}

}  // namespace
