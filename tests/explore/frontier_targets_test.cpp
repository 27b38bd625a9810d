#include "discoverage/explore/frontier_targets.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "discoverage/explore/mindist_strategy.hpp"
#include "explore/scene.hpp"

namespace dc {
namespace {

using test::Scene;

TEST(FrontierTargets, ListEveryOwnedFrontierCellButTheRobotsOwn) {
  std::mt19937 rng(11);
  for (unsigned map = 0; map < 6; ++map) {
    const Scene scene = test::randomSensedScene(70u + map, rng, 3, 24, 18, 0.6, 4);
    const TeamView view = scene.view();
    std::vector<FrontierTarget> targets;
    for (int i = 0; i < view.robotCount(); ++i) {
      frontierTargets(view, i, targets);
      std::size_t k = 0;
      for (const int q : view.frontiers.of(i)) {
        if (view.isOwnCell(i, q)) continue;
        ASSERT_LT(k, targets.size());
        const FrontierTarget& t = targets[k++];
        EXPECT_EQ(t.cell, q);
        EXPECT_EQ(t.distance, static_cast<double>(scene.field.distance[q]));
        const Vec2 star = starTransform(scene.geo, scene.robots[i], scene.field, scene.dirs, q);
        EXPECT_EQ(t.transformed.x, star.x);
        EXPECT_EQ(t.transformed.y, star.y);
        const Vec2 e = firstSegmentDirection(scene.geo, scene.robots[i], scene.dirs, q);
        if (squaredNorm(e) == 0.0)
          EXPECT_TRUE(std::isnan(t.heading));
        else
          EXPECT_EQ(t.heading, angleOf(e));
      }
      EXPECT_EQ(k, targets.size());
    }
  }
}

TEST(FrontierTargets, HiddenCellsAreTransformedToTheirGeodesicDistance) {
  const Scene scene({
      "#######",
      "#?....#",
      "####..#",
      "#R....#",
      "#######",
  });
  std::vector<FrontierTarget> targets;
  frontierTargets(scene.view(), 0, targets);
  ASSERT_FALSE(targets.empty());
  bool hidden = false;
  for (const FrontierTarget& t : targets) {
    const Vec2 centre = scene.geo.cellCentre(t.cell);
    if (scene.dirs.first_corner[t.cell] == t.cell) {
      EXPECT_EQ(t.transformed.x, centre.x);  // visible: unchanged (paper Def. 3)
      EXPECT_EQ(t.transformed.y, centre.y);
    } else {
      hidden = true;
      EXPECT_NEAR(distance(t.transformed, scene.robots[0]), t.distance, 1e-9);
    }
  }
  EXPECT_TRUE(hidden);  // the cells above the wall are behind it
}

TEST(FrontierTargets, SteeringTowardTheNearestCellIsMinDist) {
  std::mt19937 rng(12);
  auto mindist = test::make("mindist");
  int explored = 0;
  for (unsigned map = 0; map < 8; ++map) {
    const Scene scene = test::randomSensedScene(90u + map, rng, 2, 24, 18, 0.6, 3);
    const auto expected = test::decide(*mindist, scene);
    for (int i = 0; i < 2; ++i) {
      if (expected[i].mode != RobotMode::Explore) continue;
      Decision d;
      ASSERT_TRUE(
          steerToward(scene.view(), i, MinDistStrategy::nearestFrontier(scene.view(), i), d));
      EXPECT_EQ(d.mode, RobotMode::Explore);
      EXPECT_EQ(d.heading, expected[i].heading);
      EXPECT_EQ(d.goal_distance, expected[i].goal_distance);
      ++explored;
    }
  }
  EXPECT_GT(explored, 8);
}

}  // namespace
}  // namespace dc
