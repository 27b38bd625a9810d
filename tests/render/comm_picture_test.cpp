// The communication layers of map pictures (links, last heard positions, a robot's own map),
// drawn from a TeamKnowledge built by hand on a tiny corridor.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <vector>

#include "discoverage/core/sensor.hpp"
#include "discoverage/render/colours.hpp"
#include "discoverage/render/map_picture.hpp"
#include "discoverage/render/scenes.hpp"
#include "discoverage/sim/team_knowledge.hpp"
#include "test_maps.hpp"

namespace dc::render {
namespace {

constexpr double kSensorRange = 0.3;  // [m]

// 14 x 5 cells of 0.25 m: a free corridor three cells high, walls all round.
TruthMap corridor() {
  return test::drawTruth({"##############", "#............#", "#............#", "#............#", "##############"},
                         0.25);
}

RobotState at(double x) {
  RobotState s;
  s.position = {x, 0.625};
  return s;
}

struct Fixture {
  TruthMap truth = corridor();
  Grid<std::uint8_t> blocking = blockingMask(truth);
  CommConfig config = [] {
    CommConfig c;
    c.model = CommModel::Limited;
    c.range = 1.0;
    c.forget_after = 3;
    return c;
  }();
  TeamKnowledge knowledge{truth.geometry, 0.0, config, 3, 1, PlannerSettings{.speed = 0.1, .sensor_range = kSensorRange}};
  SensorScratch scratch;
  std::vector<RobotState> robots{at(0.625), at(1.375), at(2.875)};  // 0-1 in range, 2 alone

  void exchange(int iteration) { knowledge.exchange(truth, blocking, robots, kSensorRange, iteration, scratch); }
  MapScene scene(const BeliefMap& belief) const {
    MapScene s;
    s.belief = &belief;
    s.truth = &truth.cells;
    s.trajectory = robots;
    s.robot_count = 3;
    return s;
  }
};

struct Px {
  int x, y;
};
Px pixelOf(const MapLayout& l, const GridGeometry& geo, Vec2 p) {
  const double per_m = l.cell_px / geo.resolution;
  return {static_cast<int>(std::floor(l.map_left + (p.x - geo.origin.x) * per_m)),
          static_cast<int>(std::floor(l.map_top + l.map_height - (p.y - geo.origin.y) * per_m))};
}

int countColour(const Raster& r, std::uint32_t colour, int from_row) {
  int n = 0;
  for (int y = from_row; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) n += (r.at(x, y) & 0xFFFFFF) == colour;
  return n;
}

// Within `tolerance` per channel (antialiased edges).
bool near(std::uint32_t a, std::uint32_t b, int tolerance) {
  for (int shift : {0, 8, 16})
    if (std::abs(static_cast<int>((a >> shift) & 0xFF) - static_cast<int>((b >> shift) & 0xFF)) > tolerance)
      return false;
  return true;
}

TEST(CommPicture, MarksListTheDirectLinksAndWhatARobotHeard) {
  Fixture f;
  f.exchange(0);
  const CommMarks none = commMarks(f.knowledge, -1);
  EXPECT_EQ(none.links, (std::vector<RobotLink>{{0, 1}}));
  EXPECT_TRUE(none.heard.empty());
  // Robot 2 is out of range: it heard nobody.
  EXPECT_TRUE(commMarks(f.knowledge, 2).heard.empty());
  const CommMarks zero = commMarks(f.knowledge, 0);
  ASSERT_EQ(zero.heard.size(), 1u);
  EXPECT_EQ(zero.heard[0], (HeardMark{1, {1.375, 0.625}, 0, false}));
  // Robot 1 drives next to robot 2: robot 0 keeps its old position, older every iteration.
  f.robots[1] = at(2.375);
  for (int k = 1; k <= 4; ++k) {
    f.exchange(k);
    const CommMarks m = commMarks(f.knowledge, 0);
    ASSERT_EQ(m.heard.size(), 1u);
    EXPECT_EQ(m.heard[0], (HeardMark{1, {1.375, 0.625}, k, k > 3}));
    EXPECT_EQ(m.links, (std::vector<RobotLink>{{1, 2}}));
  }
}

TEST(CommPicture, LinkSegmentsCarryTheLinkColourAndToggle) {
  Fixture f;
  f.exchange(0);
  const CommMarks marks = commMarks(f.knowledge, -1);
  MapScene scene = f.scene(f.knowledge.map(0));
  scene.links = marks.links;
  const MapLayout l = mapLayout(scene);
  const Raster with = renderMapRaster(scene);
  const GridGeometry& geo = f.truth.geometry;
  const Px linked = pixelOf(l, geo, {1.0, 0.625});     // halfway between robots 0 and 1
  const Px unlinked = pixelOf(l, geo, {2.125, 0.625});  // halfway between robots 1 and 2
  EXPECT_EQ(with.at(linked.x, linked.y) & 0xFFFFFF, colours::kLink);
  EXPECT_NE(with.at(unlinked.x, unlinked.y) & 0xFFFFFF, colours::kLink);
  // The legend shows a link swatch below the map.
  EXPECT_GT(countColour(with, colours::kLink, l.map_top + l.map_height + 1), 0);

  MapStyle off;
  off.links = false;
  const Raster without = renderMapRaster(scene, off);
  EXPECT_NE(without.at(linked.x, linked.y) & 0xFFFFFF, colours::kLink);
  EXPECT_EQ(countColour(without, colours::kLink, 0), 0);
}

TEST(CommPicture, HeardPositionsAreHollowRingsInTheHeardRobotsColour) {
  Fixture f;
  f.exchange(0);
  f.robots[1] = at(2.375);
  for (int k = 1; k <= 3; ++k) f.exchange(k);
  const CommMarks marks = commMarks(f.knowledge, 0);
  MapScene scene = f.scene(f.knowledge.map(0));
  scene.heard = marks.heard;
  const MapLayout l = mapLayout(scene);
  MapStyle off;
  off.heard = false;
  const Raster with = renderMapRaster(scene);
  const Raster without = renderMapRaster(scene, off);
  const Px centre = pixelOf(l, f.truth.geometry, {1.375, 0.625});
  // The same body radius as a robot: at least 0.35 cells, here 8.4 px.
  const int ring = static_cast<int>(std::floor(centre.x + 0.35 * l.cell_px));
  EXPECT_TRUE(near(with.at(ring, centre.y) & 0xFFFFFF, toHex(robotColour(1)), 40))
      << std::hex << (with.at(ring, centre.y) & 0xFFFFFF);
  // Hollow: the cell under the centre shows through.
  EXPECT_EQ(with.at(centre.x, centre.y), without.at(centre.x, centre.y));
  // Only the mark, its age label and the legend changed.
  int changed = 0;
  for (int y = 0; y < l.map_top + l.map_height; ++y)
    for (int x = 0; x < l.width; ++x) {
      if (with.at(x, y) == without.at(x, y)) continue;
      ++changed;
      EXPECT_LT(std::hypot(x - centre.x, y - centre.y), 40.0) << x << "," << y;
    }
  EXPECT_GT(changed, 0);
}

TEST(CommPicture, OwnMapDiffersFromTheUnionExactlyWhereItLacksCells) {
  Fixture f;
  f.exchange(0);
  BeliefMap team(f.truth.geometry, 0.0);
  SensorScratch scratch;
  for (const RobotState& r : f.robots) sense(f.truth, f.blocking, r.position, kSensorRange, team, scratch);
  const BeliefMap& own = f.knowledge.map(2);  // robot 2 was out of range
  MapScene union_scene = f.scene(team), own_scene = f.scene(own);
  union_scene.trajectory = own_scene.trajectory = {};  // cells only
  const Raster u = renderMapRaster(union_scene), o = renderMapRaster(own_scene);
  const MapLayout l = mapLayout(union_scene);
  ASSERT_EQ(u.argb.size(), o.argb.size());
  const GridGeometry& geo = f.truth.geometry;
  int lacking = 0;
  for (int y = 0; y < geo.height; ++y)
    for (int x = 0; x < geo.width; ++x) {
      const int i = y * geo.width + x;
      const Vec2 c = geo.cellCentre(Cell{x, y});
      const Px p = pixelOf(l, geo, c);
      const bool lacks = own.at(i) == Knowledge::Unknown && team.at(i) != Knowledge::Unknown;
      const bool same_cell = own.at(i) == team.at(i) && own.isFrontier(i) == team.isFrontier(i);
      lacking += lacks;
      if (lacks) {
        EXPECT_EQ(o.at(p.x, p.y) & 0xFFFFFF, colours::kUnknown) << x << "," << y;
      }
      EXPECT_EQ(o.at(p.x, p.y) == u.at(p.x, p.y), same_cell) << x << "," << y;
      // What the robot knows itself, it knows as the team does.
      if (own.at(i) != Knowledge::Unknown) {
        EXPECT_EQ(own.at(i), team.at(i));
      }
    }
  EXPECT_GT(lacking, 0);
}

}  // namespace
}  // namespace dc::render
