#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string_view>
#include <vector>

#include "discoverage/explore/discoverage_endgame_strategy.hpp"
#include "explore/scene.hpp"

namespace dc {
namespace {

using test::Scene;
using test::decide;
using test::make;
using Rule = DisCoverageEndgameStrategy::Rule;

// The rules' tests compare against the paper objective (`discoverage`), so they use its distance
// scale, sigma_scale 1, unless they set their own; the variant's default scale has its own test.
DisCoverageEndgameStrategy makeEndgame(ParameterOverrides o) {
  if (std::none_of(o.begin(), o.end(), [](const auto& p) { return p.first == "sigma_scale"; }))
    o.emplace_back("sigma_scale", 1.0);
  auto s = make("discoverage-endgame", o);
  return *dynamic_cast<DisCoverageEndgameStrategy*>(s.get());
}

double angleGap(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * std::numbers::pi)); }

// The scene with the bounded fields that `s` asks for.
Scene boundedBy(const Strategy& s, const Scene& scene) {
  Scene bounded = scene;
  bounded.computeBounded(s.fieldDemand(scene.geo, static_cast<int>(scene.robots.size())));
  return bounded;
}

// A single-cell remnant 2 m west in a dead end; the open unknown area 3 m east (sensing radius 3 m:
// remnants are clusters up to 3 m long). The paper
// objective heads for the mass east and would come back for the remnant later; the variant takes
// the remnant first (within collect_range * r = 3 m).
TEST(DisCoverageEndgame, CollectsANearRemnantItWouldLeaveBehind) {
  const Scene scene({
      "############",
      "#####...????",
      "#####...????",
      "#?..R...????",
      "#####...????",
      "#####...????",
      "############",
  });
  const auto paper = decide(*make("discoverage"), scene);
  ASSERT_LT(angleGap(paper[0].heading, 0.0), 1.0);  // the premise: DisCoverage heads east
  auto s = makeEndgame({});
  int nearest = -1;
  double largest = 0.0;
  EXPECT_EQ(s.classify(scene.view(), 0, nearest, largest), Rule::Collect);
  EXPECT_EQ(nearest, scene.geo.index({2, 3}));
  EXPECT_DOUBLE_EQ(largest, 5.0);  // the east frontier column, 5 cells of 1 m
  const auto d = decide(s, scene);
  EXPECT_EQ(d[0].mode, RobotMode::Explore);
  EXPECT_NEAR(angleGap(d[0].heading, std::numbers::pi), 0.0, 1e-9);
  EXPECT_TRUE(d[0].stop_at_goal);  // steered as MinDist steers

  // Beyond the collect range, or with a remnant length (0.2 r = 0.6 m) below one cell, the objective
  // decides.
  for (const ParameterOverrides& o : {ParameterOverrides{{"collect_range", 0.5}},
                                      ParameterOverrides{{"remnant_length", 0.2}}}) {
    auto far = makeEndgame(o);
    EXPECT_EQ(far.classify(scene.view(), 0, nearest, largest), Rule::Objective);
    const auto e = decide(far, scene);
    EXPECT_EQ(e[0].heading, paper[0].heading);
    EXPECT_EQ(e[0].goal_distance, paper[0].goal_distance);
  }
}

// A short frontier beside a gap in a seen wall is a remnant; one as short across an opening with
// unknown space beyond, between the opening's sides, is not (wall_gap, default 1). The collection
// waives the test for pieces up to collect_length sensing radii (default 0.5): with 2 (6 m) it
// takes the opening (5 m) too, by length alone. With wall_gap 0 the hand-over takes it.
TEST(DisCoverageEndgame, TakesWallGapsForRemnantsButNotOpenings) {
  // The open unknown area east draws the objective; the gap (one cell) and the opening (three
  // cells, its middle cell away from the sides) lie south of the robot, nearer.
  std::vector<std::string_view> gap_rows{
      "#############",
      "#.......?????",
      "#...R...?????",
      "#.......?????",
      "#.......?????",
      "###?#########",
  };
  std::vector<std::string_view> opening_rows{
      "#############",
      "#.......?????",
      "#...R...?????",
      "#.......?????",
      "#.......?????",
      "##???########",
      "#?????#######",
      "#?????#######",
  };
  const Scene gap(gap_rows);
  const Scene opening(opening_rows);
  // The gap lies less than a quarter turn off the objective's heading: collected in any direction.
  const ParameterOverrides wide{{"remnant_length", 3.0}, {"collect_range", 3.0}, {"handover", 0.0},
                                {"collect_behind", 0.0}};
  int nearest = -1;
  double largest = 0.0;
  auto s = makeEndgame(wide);
  EXPECT_EQ(s.classify(gap.view(), 0, nearest, largest), Rule::Collect);
  EXPECT_EQ(gap.geo.cellOf(nearest).y, 1);  // beside the gap, in the row above the wall
  EXPECT_EQ(s.classify(opening.view(), 0, nearest, largest), Rule::Objective);
  const auto paper = decide(*make("discoverage"), opening);
  EXPECT_EQ(decide(s, opening)[0].heading, paper[0].heading);
  ParameterOverrides by_length = wide;
  by_length.push_back({"collect_length", 2.0});
  auto l = makeEndgame(by_length);
  EXPECT_EQ(l.classify(gap.view(), 0, nearest, largest), Rule::Collect);
  EXPECT_EQ(l.classify(opening.view(), 0, nearest, largest), Rule::Collect);
  EXPECT_EQ(opening.geo.cellOf(nearest).y, 3);  // beside the opening, in the row above it
  // Still no piece longer than a remnant: with remnant_length 1 (3 m) the opening is not one.
  auto longer = makeEndgame({{"remnant_length", 1.0}, {"collect_range", 3.0}, {"handover", 0.0},
                             {"collect_behind", 0.0}, {"collect_length", 2.0}});
  EXPECT_EQ(longer.classify(opening.view(), 0, nearest, largest), Rule::Objective);

  // Without the open area only the gap, or the opening, is left. The hand-over (no collection)
  // takes the gap for a remnant and steers to it, not the opening: the objective decides there.
  // With wall_gap 0 it hands over for both.
  for (auto* rows : {&gap_rows, &opening_rows})
    for (std::size_t y = 1; y <= 4; ++y) (*rows)[y] = y == 2 ? "#...R.......#" : "#...........#";
  const Scene gap_only(gap_rows);
  const Scene opening_only(opening_rows);
  const ParameterOverrides handover_only{{"remnant_length", 3.0}, {"collect_range", 0.0}};
  auto h = makeEndgame(handover_only);
  EXPECT_EQ(h.classify(gap_only.view(), 0, nearest, largest), Rule::Handover);
  EXPECT_EQ(gap_only.geo.cellOf(nearest).y, 1);
  EXPECT_EQ(h.classify(opening_only.view(), 0, nearest, largest), Rule::Objective);
  EXPECT_EQ(decide(h, opening_only)[0].heading,
            decide(*make("discoverage"), opening_only)[0].heading);
  ParameterOverrides handover_by_length = handover_only;
  handover_by_length.push_back({"wall_gap", 0.0});
  auto hl = makeEndgame(handover_by_length);
  EXPECT_EQ(hl.classify(opening_only.view(), 0, nearest, largest), Rule::Handover);
}

// A remnant that lies ahead, less than collect_behind (a quarter turn) off the objective's heading,
// is passed on the way and seen from there: the objective decides. A remnant behind is collected
// (CollectsANearRemnantItWouldLeaveBehind); with collect_behind 0 this one is too, once the open
// area beyond it, along the same way, is no reason to leave it (collect_alone 0).
TEST(DisCoverageEndgame, CollectsOnlyWhatItWouldLeaveBehind) {
  // A wall gap (a one-cell pocket beside the corridor) 2 m ahead, the open unknown area beyond.
  const Scene scene({
      "############",
      "#####...????",
      "#####...????",
      "#R......????",
      "###?#...????",
      "#####...????",
      "############",
  });
  const auto paper = decide(*make("discoverage"), scene);
  ASSERT_LT(angleGap(paper[0].heading, 0.0), 0.5);  // the premise: DisCoverage heads east
  int nearest = -1;
  double largest = 0.0;
  auto s = makeEndgame({});
  EXPECT_EQ(s.classify(scene.view(), 0, nearest, largest), Rule::Objective);
  const auto d = decide(s, scene);
  EXPECT_EQ(d[0].heading, paper[0].heading);
  EXPECT_EQ(d[0].goal_distance, paper[0].goal_distance);
  auto any_direction = makeEndgame({{"collect_behind", 0.0}, {"collect_alone", 0.0}});
  EXPECT_EQ(any_direction.classify(scene.view(), 0, nearest, largest), Rule::Collect);
  EXPECT_EQ(scene.geo.cellOf(nearest).x, 2);  // beside the pocket, next to the robot
  EXPECT_TRUE(decide(any_direction, scene)[0].stop_at_goal);
}

// A remnant behind the robot on the way to more frontier is passed again when the robot goes
// back for that frontier: with another weighted frontier cell beyond it, along a path leaving
// within collect_alone (pi/8) of the remnant's, the objective decides. With collect_alone 0 the
// remnant is collected, as in CollectsANearRemnantItWouldLeaveBehind.
TEST(DisCoverageEndgame, LeavesARemnantItPassesOnTheWayBack) {
  // A wall gap 2 m west of the robot in the corridor's south wall; the corridor's dead end 7 m
  // west holds a one-cell pocket, the open unknown area lies 3 m east.
  std::vector<std::string_view> rows{
      "################",
      "##########...???",
      "##########...???",
      "#?.......R...???",
      "######?###...???",
      "##########...???",
      "################",
  };
  const Scene scene(rows);
  const auto paper = decide(*make("discoverage"), scene);
  ASSERT_LT(angleGap(paper[0].heading, 0.0), 1.0);  // the premise: DisCoverage heads east
  int nearest = -1;
  double largest = 0.0;
  auto s = makeEndgame({});
  EXPECT_EQ(s.classify(scene.view(), 0, nearest, largest), Rule::Objective);
  EXPECT_EQ(nearest, scene.geo.index({7, 3}));  // beside the wall gap, 2 m west
  EXPECT_EQ(decide(s, scene)[0].heading, paper[0].heading);
  auto alone_off = makeEndgame({{"collect_alone", 0.0}});
  EXPECT_EQ(alone_off.classify(scene.view(), 0, nearest, largest), Rule::Collect);
  EXPECT_NEAR(angleGap(decide(alone_off, scene)[0].heading, std::numbers::pi), 0.0, 1e-9);

  // Without the pocket in the dead end nothing lies beyond: the remnant is collected.
  rows[3] = "##.......R...???";
  const Scene alone(rows);
  EXPECT_EQ(s.classify(alone.view(), 0, nearest, largest), Rule::Collect);
}

// Only remnants are left: one frontier cell 3 m west, clusters of three cells 4-6 m and 9-11 m
// east. DisCoverage heads east for their mass; the variant hands over to the nearest cell.
TEST(DisCoverageEndgame, HandsOverToTheNearestFrontierWhenOnlyRemnantsAreLeft) {
  const Scene scene({
      "##################",
      "#########?####?###",
      "?...R............#",
      "##################",
  });
  const auto paper = decide(*make("discoverage"), scene);
  ASSERT_LT(angleGap(paper[0].heading, 0.0), 0.5);
  auto s = makeEndgame({{"collect_range", 0.0}});  // remnants: up to 1 r = 3 m
  int nearest = -1;
  double largest = 0.0;
  EXPECT_EQ(s.classify(scene.view(), 0, nearest, largest), Rule::Handover);
  EXPECT_EQ(nearest, scene.geo.index({1, 1}));
  EXPECT_DOUBLE_EQ(largest, 3.0);
  EXPECT_NEAR(angleGap(decide(s, scene)[0].heading, std::numbers::pi), 0.0, 1e-9);

  // A cluster longer than the remnant length is an area to head for: no hand-over.
  auto shorter = makeEndgame({{"remnant_length", 0.8}, {"collect_range", 0.0}});  // 2.4 m
  EXPECT_EQ(shorter.classify(scene.view(), 0, nearest, largest), Rule::Objective);
  EXPECT_EQ(decide(shorter, scene)[0].heading, paper[0].heading);
  auto off = makeEndgame({{"collect_range", 0.0}, {"handover", 0.0}});
  EXPECT_EQ(off.classify(scene.view(), 0, nearest, largest), Rule::Objective);
}

// Robot 0 has no frontier in its Voronoi cell; robot 1's one frontier cell lies 10 m east of it
// and 12 m east of robot 0 (sensing radius 3 m). The variant sends robot 0 there
// (include/discoverage/explore/frontier_seek.hpp); with seek_frontier 0 it covers its cell as the
// paper's robots do.
TEST(DisCoverageEndgame, ARobotWithoutFrontierSeeksAnotherRobotsFrontier) {
  const Scene scene({
      "##################",
      "#..R.R..........?#",
      "##################",
  });
  ASSERT_TRUE(scene.part.of(0).empty());
  const auto seeking = decide(*make("discoverage-endgame"), scene);
  EXPECT_EQ(seeking[0].mode, RobotMode::Cover);
  EXPECT_DOUBLE_EQ(seeking[0].heading, 0.0);
  EXPECT_DOUBLE_EQ(seeking[0].goal_distance, 12.0);
  EXPECT_TRUE(seeking[0].stop_at_goal);
  EXPECT_EQ(seeking[1].mode, RobotMode::Explore);
  auto s = makeEndgame({});
  (void)decide(s, scene);
  EXPECT_TRUE(s.seeks(0));
  EXPECT_FALSE(s.seeks(1));  // it has frontier cells

  const auto paper = decide(*make("discoverage"), scene);
  const auto covering = decide(*make("discoverage-endgame", {{"seek_frontier", 0.0}}), scene);
  EXPECT_EQ(covering[0].mode, paper[0].mode);
  EXPECT_EQ(covering[0].heading, paper[0].heading);
  EXPECT_EQ(covering[0].goal_distance, paper[0].goal_distance);
  EXPECT_DOUBLE_EQ(covering[0].goal_distance, 1.0);  // toward its cell's centroid, 1 m west
  auto off = makeEndgame({{"seek_frontier", 0.0}});
  (void)decide(off, scene);
  EXPECT_FALSE(off.seeks(0));
  // 2 m farther than the owner: beyond a compete of 0.5 r.
  const auto strict = decide(*make("discoverage-endgame", {{"seek_compete", 0.5}}), scene);
  EXPECT_EQ(strict[0].goal_distance, paper[0].goal_distance);
}

// A wall gap 3 m east of the robot in a corridor, and a room whose frontier, 47 m east and 5 m long,
// is not a remnant. On the variant's scale (sigma 1.5 m) the objective weighs nothing beyond about
// 10 m, so every cluster it sees is a remnant and it hands over; with whole_frontier the room's
// frontier counts too, and the objective decides (the gap lies ahead, on the way: no collection).
TEST(DisCoverageEndgame, TheWholeFrontierKeepsTheHandoverForTheEnd) {
  const Scene scene({
      "###################################################",
      "############################################.....??",
      "#####?######################################.....??",
      "#R...............................................??",
      "############################################.....??",
      "############################################.....??",
      "###################################################",
  });
  int nearest = -1;
  double largest = 0.0;
  auto local = makeEndgame({{"sigma_scale", 0.5}});
  EXPECT_EQ(local.classify(scene.view(), 0, nearest, largest), Rule::Handover);
  EXPECT_EQ(nearest, scene.geo.index({4, 3}));
  EXPECT_DOUBLE_EQ(largest, 3.0);  // the gap's three corridor cells
  auto whole = makeEndgame({{"sigma_scale", 0.5}, {"whole_frontier", 1.0}});
  EXPECT_EQ(whole.classify(scene.view(), 0, nearest, largest), Rule::Objective);
  EXPECT_EQ(nearest, scene.geo.index({4, 3}));
  EXPECT_DOUBLE_EQ(largest, 5.0);  // the room's frontier column
  auto paper = make("discoverage", {{"sigma_scale", 0.5}});
  EXPECT_EQ(decide(whole, scene)[0].heading, decide(*paper, scene)[0].heading);
  EXPECT_TRUE(whole.boundedFieldSufficed());
  // The field the objective needs ends before the room: there the gap is all of the frontier
  // the default sees, and it hands over as before; the whole frontier is not settled by it, and
  // the strategy says so until it has the complete field.
  ASSERT_GT(whole.fieldDemand(scene.geo, 1).factor, 0.0);
  const Scene bounded = boundedBy(whole, scene);
  ASSERT_FALSE(bounded.field.complete);
  EXPECT_EQ(local.classify(bounded.view(), 0, nearest, largest), Rule::Handover);
  EXPECT_EQ(whole.classify(bounded.view(), 0, nearest, largest), Rule::Undecided);
  decide(whole, bounded);
  EXPECT_FALSE(whole.boundedFieldSufficed());
  EXPECT_EQ(decide(whole, scene)[0].heading, decide(*paper, scene)[0].heading);
  EXPECT_TRUE(whole.boundedFieldSufficed());
}

// The hand-over's view does not shrink with the nearest frontier distance: a wall gap one cell
// north of the robot puts d_0 at 1 m, so on the variant's scale (sigma 0.5 m) the objective weighs
// nothing beyond about 3 m, and the room's frontier 5-6 m east, not a remnant (its unknown cells
// lie in the open), is not among the weighed cells. judge_range 1 (r = 6 m) judges it too: no
// hand-over; judge_range 0 sees only the gap and hands over. The bounded field, which ends in the
// corridor west, decides the same.
TEST(DisCoverageEndgame, JudgesTheFrontierWithinASensingRadiusNotOnlyWhatTheObjectiveWeighs) {
  Scene scene({
      "################################",
      "#########################....???",
      "#######################?#....???",
      "#......................R.....???",
      "#########################....???",
      "#########################....???",
      "################################",
  });
  scene.sensor_range = 6.0;
  const ParameterOverrides handover_only{{"sigma_scale", 0.5}, {"collect_range", 0.0}};
  ParameterOverrides weighed_only = handover_only;
  weighed_only.push_back({"judge_range", 0.0});
  auto judged = makeEndgame(handover_only);  // judge_range 1, the default
  auto weighed = makeEndgame(weighed_only);
  int nearest = -1;
  double largest = 0.0;
  EXPECT_EQ(weighed.classify(scene.view(), 0, nearest, largest), Rule::Handover);
  EXPECT_EQ(scene.geo.cellOf(nearest).y, 3);  // beside the gap, in the robot's row
  EXPECT_DOUBLE_EQ(largest, 1.0);
  EXPECT_EQ(judged.classify(scene.view(), 0, nearest, largest), Rule::Objective);
  EXPECT_DOUBLE_EQ(largest, 5.0);  // the room's frontier column
  auto paper = make("discoverage", {{"sigma_scale", 0.5}});
  EXPECT_EQ(decide(judged, scene)[0].heading, decide(*paper, scene)[0].heading);
  // Within 3 m (judge_range 0.5) the room is out of reach again.
  ParameterOverrides half = handover_only;
  half.push_back({"judge_range", 0.5});
  EXPECT_EQ(makeEndgame(half).classify(scene.view(), 0, nearest, largest), Rule::Handover);

  EXPECT_DOUBLE_EQ(judged.fieldDemand(scene.geo, 1).margin_ranges, 1.0);
  const Scene bounded = boundedBy(judged, scene);
  ASSERT_FALSE(bounded.field.complete);
  EXPECT_EQ(judged.classify(bounded.view(), 0, nearest, largest), Rule::Objective);
  EXPECT_EQ(decide(judged, bounded)[0].heading, decide(judged, scene)[0].heading);
  EXPECT_TRUE(judged.boundedFieldSufficed());
}

// With whole_frontier a bounded field settles a rule only when its part of the frontier does:
// a cluster longer than a remnant (a long arc near the robot) settles that there is no hand-over.
// The frontier across the room's east side is 7 cells long (its column and two corridor cells),
// beyond a remnant of 0.5 r = 1.5 m, and the second room farther east is left out of the field.
TEST(DisCoverageEndgame, ALongClusterNearTheRobotSettlesTheWholeFrontier) {
  const Scene scene({
      "########################################################",
      "#.....?#############################################..??",
      "#.....?#############################################..??",
      "#..R...................................................?",
      "#.....?#############################################..??",
      "#.....?#############################################..??",
      "########################################################",
  });
  auto whole = makeEndgame({{"whole_frontier", 1.0}, {"remnant_length", 0.5}});
  const Scene bounded = boundedBy(whole, scene);
  ASSERT_FALSE(bounded.field.complete);
  int nearest = -1;
  double largest = 0.0;
  EXPECT_EQ(whole.classify(bounded.view(), 0, nearest, largest), Rule::Objective);
  EXPECT_DOUBLE_EQ(largest, 7.0);
  const auto on_bounded = decide(whole, bounded);
  EXPECT_TRUE(whole.boundedFieldSufficed());
  const auto on_complete = decide(whole, scene);
  EXPECT_EQ(on_bounded[0].heading, on_complete[0].heading);
}

// remnant_length = 0 with seek_frontier 0 (the paper's coverage fallback) is the paper method with
// the same sigma_scale, decision for decision: the paper's 1, and the variant's default 0.5.
TEST(DisCoverageEndgame, ZeroRemnantLengthDecidesAsDisCoverage) {
  for (const double scale : {1.0, 0.5}) {
    std::mt19937 rng(31);
    auto paper = make("discoverage", {{"sigma_scale", scale}});
    ParameterOverrides o{{"remnant_length", 0.0}, {"seek_frontier", 0.0}};
    if (scale == 1.0) o.emplace_back("sigma_scale", 1.0);
    auto variant = make("discoverage-endgame", o);
    for (int trial = 0; trial < 40; ++trial) {
      const Scene scene = test::randomSensedScene(900u + static_cast<unsigned>(trial), rng,
                                                  1 + trial % 4, 60, 45, 0.8, 6);
      const auto a = decide(*paper, scene);
      const auto b = decide(*variant, scene);
      for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i].mode, b[i].mode) << scale << " " << trial;
        ASSERT_EQ(a[i].heading, b[i].heading) << scale << " " << trial;
        ASSERT_EQ(a[i].goal_distance, b[i].goal_distance) << scale << " " << trial;
      }
    }
  }
}

// The clusters against a naive flood fill over all of the robot's frontier cells but its own.
void expectLargestClusterMatchesAFloodFill(const ParameterOverrides& o) {
  std::mt19937 rng(37);
  auto s = makeEndgame(o);
  int checked = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Scene scene =
        test::randomSensedScene(950u + static_cast<unsigned>(trial), rng, 1 + trial % 3, 50, 40, 0.7, 8);
    const TeamView view = scene.view();
    for (int r = 0; r < view.robotCount(); ++r) {
      std::vector<int> cells;
      for (int q : view.frontiers.of(r))
        if (!view.isOwnCell(r, q)) cells.push_back(q);
      std::vector<char> seen(cells.size(), 0);
      int best = 0;
      for (std::size_t k = 0; k < cells.size(); ++k) {
        if (seen[k]) continue;
        std::vector<std::size_t> stack{k};
        seen[k] = 1;
        int size = 0;
        while (!stack.empty()) {
          const Cell c = scene.geo.cellOf(cells[stack.back()]);
          stack.pop_back();
          ++size;
          for (std::size_t j = 0; j < cells.size(); ++j) {
            const Cell m = scene.geo.cellOf(cells[j]);
            if (!seen[j] && std::abs(m.x - c.x) <= 1 && std::abs(m.y - c.y) <= 1) {
              seen[j] = 1;
              stack.push_back(j);
            }
          }
        }
        best = std::max(best, size);
      }
      int nearest = -1;
      double largest = -1.0;
      (void)s.classify(view, r, nearest, largest);
      ASSERT_DOUBLE_EQ(largest, best * scene.geo.resolution) << trial << " robot " << r;
      checked += best > 1;
    }
  }
  EXPECT_GT(checked, 20);  // clusters of several cells were really compared
}

// With cutoff 0 every frontier cell but the robot's own is a term.
TEST(DisCoverageEndgame, LargestClusterMatchesAFloodFill) {
  expectLargestClusterMatchesAFloodFill({{"weight_cutoff", 0.0}});
}

// With whole_frontier every frontier cell is clustered, whatever it weighs.
TEST(DisCoverageEndgame, TheWholeFrontiersLargestClusterMatchesAFloodFill) {
  expectLargestClusterMatchesAFloodFill({{"whole_frontier", 1.0}, {"sigma_scale", 0.5}});
}

}  // namespace
}  // namespace dc
