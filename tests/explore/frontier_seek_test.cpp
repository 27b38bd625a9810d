#include "discoverage/explore/frontier_seek.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "discoverage/core/direction_field.hpp"
#include "explore/scene.hpp"

namespace dc {
namespace {

using test::Scene;

struct Seek {
  std::vector<Decision> decisions;
  std::vector<std::uint8_t> wanted;
};

// seekFrontierDecisions for the robots of `wanted` (1 = seeks), the others untouched.
Seek seek(const Scene& scene, SeekOptions options, std::vector<std::uint8_t> wanted) {
  Seek out{std::vector<Decision>(scene.robots.size()), std::move(wanted)};
  SeekScratch scratch;
  seekFrontierDecisions(scene.view(), options, out.wanted, out.decisions, scratch);
  return out;
}

// A corridor, 1 m cells, sensing radius 2 m: robot 0 at x = 1, robot 1 at x = 5, the frontier
// cell at x = 15 in robot 1's cell, 10 m from it and 14 m from robot 0.
Scene corridor(std::string_view row) {
  Scene scene({"##################", row, "##################"});
  scene.sensor_range = 2.0;
  return scene;
}

TEST(FrontierSeek, HeadsForAnotherRobotsFrontierItIsNearlyAsNearTo) {
  const Scene scene = corridor("#R...R..........?#");
  ASSERT_EQ(scene.part.of(0).size(), 0u);
  ASSERT_EQ(scene.part.of(1).size(), 1u);
  // 4 m farther than the owner: within a compete of 2.5 r, not of 1 r.
  const Seek near = seek(scene, {1.0, 2.5}, {1, 0});
  EXPECT_EQ(near.wanted[0], 0);
  EXPECT_EQ(near.decisions[0].mode, RobotMode::Cover);
  EXPECT_DOUBLE_EQ(near.decisions[0].heading, 0.0);
  EXPECT_DOUBLE_EQ(near.decisions[0].goal_distance, 14.0);  // the cell is in sight: its centre
  EXPECT_TRUE(near.decisions[0].stop_at_goal);
  EXPECT_EQ(near.decisions[1].mode, RobotMode::Idle);  // not wanted: untouched

  const Seek far = seek(scene, {1.0, 1.0}, {1, 0});
  EXPECT_EQ(far.wanted[0], 1);  // left to the coverage fallback
  EXPECT_EQ(far.decisions[0].mode, RobotMode::Idle);
  // compete 0: any distance.
  EXPECT_EQ(seek(scene, {1.0, 0.0}, {1, 0}).wanted[0], 0);
}

TEST(FrontierSeek, LeavesAFrontierToAnOwnerThatSeesItSoon) {
  // The owner stands 2 m from the frontier cell: not beyond one sensing radius.
  const Scene scene = corridor("#R...........R..?#");
  EXPECT_EQ(seek(scene, {1.0, 0.0}, {1, 0}).wanted[0], 1);
  EXPECT_EQ(seek(scene, {0.5, 0.0}, {1, 0}).wanted[0], 0);
}

TEST(FrontierSeek, ALoneRobotOrABoundedFieldSeeksNothing) {
  const Scene lone = corridor("#R..............?#");
  EXPECT_EQ(seek(lone, {0.0, 0.0}, {1}).wanted[0], 1);
  // Both robots own a frontier cell 1 m away, so a search bounded by that ends early.
  Scene scene({"##?#?#############", "#R...R...........#", "##################"});
  scene.sensor_range = 2.0;
  EXPECT_EQ(seek(scene, {0.0, 0.0}, {1, 0}).wanted[0], 0);
  scene.compute({scene.belief.frontierCells(), 1.0, 0.0});
  ASSERT_FALSE(scene.field.complete);
  EXPECT_EQ(seek(scene, {0.0, 0.0}, {1, 0}).wanted[0], 1);
}

// The bounded, straight-line-filtered searches choose as a complete single-source field does:
// the nearest qualifying frontier cell of another robot, the lowest index on ties. Every robot
// seeks here, also those with frontier cells of their own (which are not targets).
TEST(FrontierSeek, MatchesTheChoiceOnCompleteFields) {
  std::mt19937 rng(5);
  int sought = 0, left = 0;
  for (unsigned map = 0; map < 30; ++map) {
    const Scene scene = test::randomSensedScene(300u + map, rng, 4, 40, 30, 0.6, 6);
    const TeamView view = scene.view();
    for (const SeekOptions options :
         {SeekOptions{1.0, 1.0}, SeekOptions{0.0, 0.0}, SeekOptions{0.5, 3.0},
          SeekOptions{2.0, 0.5}, SeekOptions{0.0, 0.2}, SeekOptions{0.5, 0.1}}) {
      const Seek got = seek(scene, options, std::vector<std::uint8_t>(scene.robots.size(), 1));
      for (int i = 0; i < view.robotCount(); ++i) {
        SCOPED_TRACE("map " + std::to_string(map) + " robot " + std::to_string(i));
        const Vec2 p = scene.robots[static_cast<std::size_t>(i)];
        GeodesicField own;
        GeodesicScratch gs;
        computeGeodesicField(scene.traversable, scene.geo, std::span<const Vec2>(&p, 1),
                             DistanceMode::Octile, own, gs);
        int best = -1;
        for (const int q : view.frontiers.cells) {
          const double owner_d = scene.field.distance[q];
          if (own.owner[q] < 0 || scene.field.owner[q] == i || owner_d <= options.beyond * 0.6)
            continue;
          if (options.compete > 0.0 && own.distance[q] - owner_d > options.compete * 0.6) continue;
          if (best < 0 || own.distance[q] < own.distance[best] ||
              (own.distance[q] == own.distance[best] && q < best))
            best = q;
        }
        int corner = best < 0 ? -1 : firstCornerOf(scene.blocking, scene.geo, p, own, best);
        if (corner >= 0 && squaredNorm(directionToCorner(scene.geo, p, corner)) == 0.0) corner = -1;
        if (corner < 0) {
          EXPECT_EQ(got.wanted[static_cast<std::size_t>(i)], 1);
          ++left;
          continue;
        }
        ++sought;
        const Decision& d = got.decisions[static_cast<std::size_t>(i)];
        EXPECT_EQ(got.wanted[static_cast<std::size_t>(i)], 0);
        EXPECT_EQ(d.mode, RobotMode::Cover);
        EXPECT_EQ(d.heading, angleOf(directionToCorner(scene.geo, p, corner)));
        EXPECT_EQ(d.goal_distance, distance(p, scene.geo.cellCentre(corner)));
      }
    }
  }
  // Both outcomes are exercised.
  EXPECT_GT(sought, 50);
  EXPECT_GT(left, 50);
}

}  // namespace
}  // namespace dc
