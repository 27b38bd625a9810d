// The adapter between the C++17 node and the engine, without ROS: compiled as C++17 like the
// node, so this file also shows that explore_adapter.hpp needs nothing newer.
#include "explore_adapter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace {

// 4 m x 1 m corridor at 0.1 m cells, walls around; the left metre known free, the rest unknown.
struct Corridor {
  dc_ros::GridInfo info{40, 10, 0.1, -1.0, 2.0};
  std::vector<std::int8_t> cells;
  Corridor() : cells(400, -1) {
    for (int y = 0; y < 10; ++y)
      for (int x = 0; x < 10; ++x)
        cells[static_cast<std::size_t>(y * 40 + x)] = (x == 0 || y == 0 || y == 9) ? 100 : 0;
  }
};

std::unique_ptr<dc_ros::ExploreAdapter> make(dc_ros::AdapterConfig config = {}) {
  std::string error;
  auto a = dc_ros::ExploreAdapter::make(config, error);
  EXPECT_TRUE(a) << error;
  return a;
}

TEST(ExploreAdapter, RejectsABadConfigurationWithAMessage) {
  dc_ros::AdapterConfig config;
  config.speed = 0.0;
  std::string error;
  EXPECT_FALSE(dc_ros::ExploreAdapter::make(config, error));
  EXPECT_NE(error.find("speed"), std::string::npos) << error;
  config = {};
  config.strategy = "no-such-strategy";
  EXPECT_FALSE(dc_ros::ExploreAdapter::make(config, error));
  EXPECT_NE(error.find("strategy"), std::string::npos) << error;
  EXPECT_NE(dc_ros::ExploreAdapter::strategyNames().find("discoverage"), std::string::npos);
}

TEST(ExploreAdapter, DecidesTowardTheUnknownEndInTheMapFrame) {
  auto a = make();
  Corridor c;
  std::string error;
  std::vector<dc_ros::Command> commands;
  EXPECT_FALSE(a->decide({{-0.5, 2.5, 0.0}}, commands, error));  // no map yet
  EXPECT_NE(error.find("map"), std::string::npos);
  ASSERT_TRUE(a->setMap(c.info, c.cells.data(), c.cells.size(), error)) << error;
  ASSERT_TRUE(a->decide({{-0.5, 2.5, 0.0}}, commands, error)) << error;
  ASSERT_EQ(commands.size(), 1u);
  EXPECT_EQ(commands[0].mode, dc_ros::Mode::Explore);
  EXPECT_LT(std::abs(commands[0].heading), 0.3);  // the frontier is at +x
  EXPECT_GT(commands[0].goal_x, -0.5);
  // The goal sent to a navigation stack stays in the known part (x < 0: world x of cell 10).
  EXPECT_LE(commands[0].clear_goal_x, commands[0].goal_x);
  EXPECT_LT(commands[0].clear_goal_x, 0.0);
  EXPECT_GT(commands[0].clear_goal_x, -0.5);
  EXPECT_FALSE(commands[0].turning);  // facing +x already: drive
  EXPECT_GT(commands[0].forward, 0.0);
  EXPECT_FALSE(a->explorationComplete());
  EXPECT_FALSE(a->frontierCells(0).empty());
  EXPECT_TRUE(a->frontierCells(1).empty());  // no such robot
  // The owner grid has the map's size, robot 0 owns its own cell.
  const std::vector<std::int32_t> owners = a->owners();
  ASSERT_EQ(owners.size(), c.cells.size());
  EXPECT_EQ(owners[5 * 40 + 5], 0);
  EXPECT_EQ(owners[5 * 40 + 30], -1);  // unknown: unreachable
}

TEST(ExploreAdapter, IgnoresFrontierClustersBelowMinFrontierSize) {
  dc_ros::AdapterConfig config;
  config.min_frontier_size = -1.0;
  std::string error;
  EXPECT_FALSE(dc_ros::ExploreAdapter::make(config, error));
  EXPECT_NE(error.find("min_frontier_size"), std::string::npos) << error;
  // The corridor's frontier is column x = 9, rows 1..8: 8 cells of 0.1 m = 0.8 m.
  Corridor c;
  for (const double size : {0.5, 0.9}) {
    config.min_frontier_size = size;
    auto a = make(config);
    ASSERT_TRUE(a->setMap(c.info, c.cells.data(), c.cells.size(), error)) << error;
    std::vector<dc_ros::Command> commands;
    ASSERT_TRUE(a->decide({{-0.5, 2.5, 0.0}}, commands, error)) << error;
    EXPECT_EQ(a->explorationComplete(), size > 0.8) << size;
    EXPECT_EQ(a->frontierCells(0).empty(), size > 0.8) << size;
  }
}

TEST(ExploreAdapter, UnicycleFacingAwayTurnsWithinTheRate) {
  dc_ros::AdapterConfig config;
  config.turn_rate = 0.3;
  auto a = make(config);
  Corridor c;
  std::string error;
  ASSERT_TRUE(a->setMap(c.info, c.cells.data(), c.cells.size(), error)) << error;
  std::vector<dc_ros::Command> commands;
  ASSERT_TRUE(a->decide({{-0.5, 2.5, 3.0}}, commands, error)) << error;
  EXPECT_TRUE(commands[0].turning);
  EXPECT_NEAR(std::abs(commands[0].turn), 0.3, 1e-12);
  EXPECT_EQ(commands[0].forward, 0.0);
}

TEST(ExploreAdapter, MapUpdatesAndErrorsLeaveTheAdapterUsable) {
  auto a = make();
  Corridor c;
  std::string error;
  EXPECT_FALSE(a->setMap(c.info, c.cells.data(), c.cells.size() - 1, error));
  EXPECT_FALSE(a->hasMap());
  ASSERT_TRUE(a->setMap(c.info, c.cells.data(), c.cells.size(), error));
  EXPECT_EQ(a->grid().width, 40);
  EXPECT_DOUBLE_EQ(a->grid().origin_y, 2.0);
  // The rest of the corridor becomes known: walls, free floor, a closed end.
  std::vector<std::int8_t> window;
  for (int y = 0; y < 10; ++y)
    for (int x = 10; x < 40; ++x) window.push_back((y == 0 || y == 9 || x == 39) ? 100 : 0);
  EXPECT_FALSE(a->updateMap(35, 0, 30, 10, window.data(), window.size(), error));  // off the grid
  ASSERT_TRUE(a->updateMap(10, 0, 30, 10, window.data(), window.size(), error)) << error;
  std::vector<dc_ros::Command> commands;
  ASSERT_TRUE(a->decide({{-0.5, 2.5, 0.0}, {1.5, 2.5, 0.0}}, commands, error)) << error;
  EXPECT_EQ(commands.size(), 2u);
  EXPECT_TRUE(a->explorationComplete());
  EXPECT_NE(commands[0].mode, dc_ros::Mode::Explore);
  EXPECT_FALSE(a->decide({{-5.0, 2.5, 0.0}}, commands, error));  // off the map
  EXPECT_NE(error.find("poses"), std::string::npos);
}

TEST(ExploreAdapter, ABlacklistedFrontierIsNoTargetUntilCleared) {
  dc_ros::AdapterConfig config;
  config.blacklist_radius = 0.3;
  auto a = make(config);
  Corridor c;
  std::string error;
  ASSERT_TRUE(a->setMap(c.info, c.cells.data(), c.cells.size(), error));
  std::vector<dc_ros::Command> commands;
  ASSERT_TRUE(a->decide({{-0.5, 2.5, 0.0}}, commands, error));
  ASSERT_FALSE(a->explorationComplete());
  // The only frontier is the column x = 9 (world x -0.05), rows 1..8: blacklist it with points
  // just beyond it in the unknown.
  for (double y = 2.15; y < 2.95; y += 0.2) EXPECT_TRUE(a->addToBlacklist(0.05, y));
  EXPECT_FALSE(a->addToBlacklist(std::nan(""), 2.5));
  EXPECT_EQ(a->blacklist().size(), 4u);
  ASSERT_TRUE(a->decide({{-0.5, 2.5, 0.0}}, commands, error));
  EXPECT_TRUE(a->explorationComplete());
  a->clearBlacklist();
  EXPECT_TRUE(a->blacklist().empty());
  ASSERT_TRUE(a->decide({{-0.5, 2.5, 0.0}}, commands, error));
  EXPECT_FALSE(a->explorationComplete());
  EXPECT_EQ(commands[0].mode, dc_ros::Mode::Explore);
}

TEST(ExploreAdapter, DescribesTheStrategyWithItsParameters) {
  dc_ros::AdapterConfig config;
  config.strategy = "mindist";
  auto a = make(config);
  EXPECT_EQ(a->describeStrategy().rfind("mindist", 0), 0u) << a->describeStrategy();
  EXPECT_STREQ(dc_ros::modeName(dc_ros::Mode::Cover), "cover");
}

}  // namespace
