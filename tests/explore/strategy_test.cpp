#include <algorithm>
#include <cstdio>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "discoverage/core/line_of_sight.hpp"
#include "discoverage/core/sensor.hpp"
#include "discoverage/explore/coverage_fallback.hpp"
#include "discoverage/explore/discoverage_strategy.hpp"
#include "discoverage/explore/mindist_strategy.hpp"
#include "discoverage/explore/registry.hpp"
#include "explore/scene.hpp"
#include "test_maps.hpp"

namespace dc {
namespace {

using test::Scene;
using test::decide;
using test::make;

TEST(MinDist, HeadsForTheNearestFrontierCell) {
  const Scene scene({
      "############",
      "#?.........#",
      "#?......R..?",
      "#?.........#",
      "############",
  });
  auto s = make("mindist");
  const auto d = decide(*s, scene);
  // Nearest frontier: the cell left of the '?' at the right end (x = 10, same row), straight east.
  EXPECT_EQ(d[0].mode, RobotMode::Explore);
  EXPECT_NEAR(d[0].heading, 0.0, 1e-12);
  EXPECT_EQ(MinDistStrategy::nearestFrontier(scene.view(), 0), scene.geo.index({10, 2}));
}

TEST(MinDist, NeverTargetsTheCellItStandsIn) {
  // The robot's own cell is a frontier (its diagonal neighbour is unknown); heading for its own
  // cell centre would make it circle that point for ever. It must target another frontier cell.
  Scene scene({
      "#######",
      "#?....#",
      "#.R...#",
      "#.....#",
      "#######",
  });
  scene.robots[0] = scene.robots[0] + Vec2{0.3, -0.3};
  scene.compute();
  const int own = scene.geo.index(scene.geo.cellAt(scene.robots[0]));
  ASSERT_TRUE(scene.belief.isFrontier(own));
  auto s = make("mindist");
  const int target = MinDistStrategy::nearestFrontier(scene.view(), 0);
  EXPECT_NE(target, own);
  EXPECT_TRUE(scene.belief.isFrontier(target));
  const auto d = decide(*s, scene);
  EXPECT_EQ(d[0].mode, RobotMode::Explore);
  auto dcs = make("discoverage");
  std::vector<HeadingTerm> terms;
  dynamic_cast<DisCoverageStrategy*>(dcs.get())->objectiveTerms(scene.view(), 0, terms);
  EXPECT_EQ(terms.size(), scene.belief.frontierCells().size() - 1);  // all but the own cell
}

TEST(MinDist, FollowsTheFirstSegmentAroundAWall) {
  const Scene scene({
      "#######",
      "#?....#",
      "####..#",
      "#R....#",
      "#######",
  });
  auto s = make("mindist");
  const auto d = decide(*s, scene);
  // The frontier is behind the wall: the first segment leads toward the gap, not through the wall.
  ASSERT_EQ(d[0].mode, RobotMode::Explore);
  const Vec2 e = unitVector(d[0].heading);
  const Vec2 next = scene.robots[0] + 0.9 * e;
  EXPECT_TRUE(segmentClear(scene.blocking, scene.geo, scene.robots[0], next));
  EXPECT_GT(e.x, 0.5);
}

// sigma_scale scales the adaptive sigma: a small pocket 6 cells west of the robot against a long
// frontier 8 cells east. With the paper's sigma = d_0 the long frontier's mass wins; with
// half of it the frontier beyond about 2 d_0 weighs too little and the robot clears the pocket.
TEST(DisCoverage, SigmaScaleWeighsTheFrontierNearTheNearestCell) {
  const Scene scene({
      "##################",
      "#...............?#",
      "#...............?#",
      "#...............?#",
      "?......R........?#",
      "#...............?#",
      "#...............?#",
      "#...............?#",
      "##################",
  });
  // The global argmax: the local climb (eq. 8) would stay at the peak nearest to its start.
  auto paper = make("discoverage", {{"follow_local_optimum", 0.0}});
  auto half = make("discoverage", {{"follow_local_optimum", 0.0}, {"sigma_scale", 0.5}});
  std::vector<HeadingTerm> terms;
  const auto sigmaOf = [&](Strategy& s) {
    return dynamic_cast<DisCoverageStrategy&>(s).objectiveTerms(scene.view(), 0, terms);
  };
  EXPECT_DOUBLE_EQ(sigmaOf(*half), 0.5 * sigmaOf(*paper));
  const auto a = decide(*paper, scene);
  const auto b = decide(*half, scene);
  ASSERT_EQ(a[0].mode, RobotMode::Explore);
  ASSERT_EQ(b[0].mode, RobotMode::Explore);
  EXPECT_GT(std::cos(a[0].heading), 0.5) << a[0].heading;   // east, the long frontier
  EXPECT_LT(std::cos(b[0].heading), -0.5) << b[0].heading;  // west, the pocket
}

TEST(DisCoverage, NearestOnlyEqualsMinDistOnRandomBeliefs) {
  std::mt19937 rng(11);
  auto nearest = make("discoverage", {{"nearest_only", 1.0}});
  auto mindist = make("mindist");
  int compared = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Scene scene = test::randomSensedScene(500u + static_cast<unsigned>(trial), rng, 3);
    const auto a = decide(*nearest, scene);
    const auto b = decide(*mindist, scene);
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a[i].mode, b[i].mode) << "trial " << trial << " robot " << i;
      if (a[i].mode == RobotMode::Explore) {
        EXPECT_NEAR(wrapAngle(a[i].heading - b[i].heading), 0.0, 1e-12);
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 20);
}

// A strategy's FieldDemand must not change its decisions: on the bounded field it decides bit for
// bit as on the complete one (whenever every robot explores; otherwise the simulator recomputes).
TEST(FieldDemand, BoundedFieldsGiveTheSameDecisionsAsCompleteOnes) {
  const std::vector<std::pair<const char*, ParameterOverrides>> configs{
      {"discoverage", {}},
      {"discoverage", {{"follow_local_optimum", 0.0}}},
      {"discoverage", {{"sigma", 0.3}}},
      {"discoverage", {{"weight_cutoff", 1e-3}}},
      {"discoverage", {{"sigma_scale", 0.5}}},
      {"discoverage", {{"sigma_scale", 1.5}, {"weight_cutoff", 1e-3}}},
      {"discoverage-endgame", {}},
      {"discoverage-endgame", {{"sigma_scale", 1.0}}},
      {"discoverage-endgame", {{"remnant_length", 0.5}, {"collect_range", 3.0}}},
      {"discoverage-endgame", {{"judge_range", 0.0}}},
      {"discoverage-endgame", {{"judge_range", 2.0}}},
      {"discoverage-endgame", {{"whole_frontier", 1.0}}},
      {"discoverage-endgame", {{"whole_frontier", 1.0}, {"remnant_length", 3.0}}},
      {"mindist", {}},
      {"coordinated", {}},
      {"coordinated", {{"beta", 3.0}}}};
  for (const auto& [name, overrides] : configs) {
    std::mt19937 rng(19);
    auto strategy = make(name, overrides);
    const bool coordinated = std::string_view(name) == "coordinated";
    int bounded = 0;
    int undecided = 0;  // the strategy asked for the complete field
    for (int trial = 0; trial < 60; ++trial) {
      const int robots = 1 + trial % 3;
      // The variant's bound reaches judge_range * r beyond DisCoverage's: on a larger map with
      // more of it known (the search runs over known free cells) it still ends before the end.
      const bool endgame = std::string_view(name) == "discoverage-endgame";
      Scene scene = test::randomSensedScene(700u + static_cast<unsigned>(trial), rng, robots,
                                            endgame ? 400 : 120, endgame ? 300 : 90, 1.0, endgame ? 200 : 12);
      const auto complete = decide(*strategy, scene);
      const FieldDemand demand = strategy->fieldDemand(scene.geo, robots);
      // coordinated bounds a lone robot's field only: a team's costs are normalised by the
      // largest robot-target distance, which needs every field complete.
      if (coordinated && robots > 1) {
        ASSERT_EQ(demand.factor, 0.0) << name;
        continue;
      }
      ASSERT_GT(demand.factor, 0.0) << name;
      scene.computeBounded(demand);
      if (scene.field.complete) continue;
      const auto partial = decide(*strategy, scene);
      if (!strategy->boundedFieldSufficed()) {
        ++undecided;
        continue;
      }
      if (std::any_of(partial.begin(), partial.end(),
                      [](const Decision& d) { return d.mode != RobotMode::Explore; }))
        continue;
      ++bounded;
      for (std::size_t i = 0; i < complete.size(); ++i) {
        ASSERT_EQ(partial[i].mode, complete[i].mode) << name << " trial " << trial;
        ASSERT_EQ(partial[i].heading, complete[i].heading) << name << " trial " << trial << " robot " << i;
        ASSERT_EQ(partial[i].goal_distance, complete[i].goal_distance) << name << " trial " << trial;
      }
    }
    // The comparison is about fields that really were bounded (coordinated: its 20 lone-robot
    // trials; the variant on the paper's scale bounds its field least, about 13 of 60).
    EXPECT_GT(bounded, coordinated ? 8 : 10) << name;
    const bool whole = std::any_of(overrides.begin(), overrides.end(),
                                   [](const auto& o) { return o.first == "whole_frontier"; });
    // Only the whole frontier reads past the bounded field; it must take both paths here.
    if (whole) {
      EXPECT_GT(undecided, 5) << name;
    } else {
      EXPECT_EQ(undecided, 0) << name;
    }
    std::printf("%s: %d bounded fields compared, %d left to the complete field\n", name, bounded,
                undecided);
  }
}

// The approximation itself: leaving out frontier cells of weight below 1e-9 (the default) moves
// the chosen heading by less than kTolerance on these scenes.
TEST(DisCoverage, WeightCutoffKeepsTheHeading) {
  constexpr double kTolerance = 1e-5;  // [rad]; observed 1.0e-6 (local climb), 5.6e-8 (global)
  for (const double local : {1.0, 0.0}) {
    std::mt19937 rng(23);
    auto exact = make("discoverage", {{"weight_cutoff", 0.0}, {"follow_local_optimum", local}});
    auto cut = make("discoverage", {{"follow_local_optimum", local}});
    int compared = 0;
    double worst = 0.0;
    for (int trial = 0; trial < 80; ++trial) {
      Scene scene =
          test::randomSensedScene(900u + static_cast<unsigned>(trial), rng, 1 + trial % 3, 120, 90, 1.0, 12);
      const auto a = decide(*exact, scene);
      const auto b = decide(*cut, scene);
      for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i].mode, b[i].mode);
        if (a[i].mode != RobotMode::Explore) continue;
        ++compared;
        worst = std::max(worst, std::abs(wrapAngle(a[i].heading - b[i].heading)));
      }
    }
    EXPECT_LE(worst, kTolerance) << "local " << local;
    EXPECT_GT(compared, 60);
    std::printf("weight cutoff 1e-9, local %g: worst heading change %.3g rad over %d decisions\n",
                local, worst, compared);
  }
}

TEST(DisCoverage, TurnsIntoTheSideRoomWithMoreFrontier) {
  // A corridor running east with a wide open side room to the north. The room offers many
  // frontier cells straight ahead to the north; the corridor a single far one to the east.
  Scene scene({
      "##?????????????###",
      "##?...........?###",
      "##?...........?###",
      "#######...########",
      "#........R.......?",
      "##################",
  });
  auto dc_strategy = make("discoverage", {{"follow_local_optimum", 0.0}});
  const auto d = decide(*dc_strategy, scene);
  ASSERT_EQ(d[0].mode, RobotMode::Explore);
  EXPECT_GT(std::sin(d[0].heading), 0.5) << "heading " << d[0].heading;
  // The eq. (8) local climb from a previous heading pointing north-east ends on the same peak.
  auto local = make("discoverage");
  scene.headings[0] = 1.0;
  const auto l = decide(*local, scene);
  EXPECT_NEAR(wrapAngle(l[0].heading - d[0].heading), 0.0, 1e-6);
  // MinDist with its single nearest frontier cell is free to pick either; DisCoverage must not
  // go east down the corridor.
}

TEST(DisCoverage, UsesTransformedPointsBehindWalls) {
  const Scene scene({
      "#########",
      "#???????#",
      "#.......#",
      "#######.#",
      "#R......#",
      "#########",
  });
  auto s = make("discoverage");
  std::vector<HeadingTerm> terms;
  auto* strategy = dynamic_cast<DisCoverageStrategy*>(s.get());
  ASSERT_NE(strategy, nullptr);
  const double sigma = strategy->objectiveTerms(scene.view(), 0, terms);
  ASSERT_FALSE(terms.empty());
  EXPECT_GT(sigma, 0.0);
  // Every frontier is reached through the gap at the east end: all transformed directions point
  // east-ish along the corridor, none north through the wall.
  for (const HeadingTerm& t : terms) EXPECT_LT(std::abs(t.angle), 0.6) << t.angle;
  const auto d = decide(*s, scene);
  EXPECT_LT(std::abs(d[0].heading), 0.6);
}

TEST(CoverageFallback, MovesTowardTheCentroidOfItsCell) {
  const Scene scene({
      "###########",
      "#R........#",
      "#.........#",
      "#.........#",
      "###########",
  });
  auto s = make("discoverage");
  const auto d = decide(*s, scene);
  ASSERT_EQ(d[0].mode, RobotMode::Cover);
  const Vec2 centroid{5.5, 2.5};
  EXPECT_NEAR(wrapAngle(d[0].heading - angleOf(centroid - scene.robots[0])), 0.0, 1e-9);
}

TEST(CoverageFallback, ExactTiesGoToTheLowestCellIndex) {
  // Four free cells in a row: the centroid lies exactly between the second and the third.
  const Scene scene({
      "######",
      "#R...#",
      "######",
  });
  std::vector<std::uint8_t> needs{1};
  std::vector<Decision> d(1);
  CoverageScratch cs;
  coverageDecisions(scene.view(), needs, 1e-9, d, cs);
  EXPECT_EQ(cs.targets()[0], scene.geo.index({2, 1}));
  EXPECT_EQ(d[0].mode, RobotMode::Cover);
}

// Brute force: the owned cell whose world centre is nearest to the centroid of the owned world
// centres (long double sums), the lowest index among cells within a rounding tolerance of the best.
TEST(CoverageFallback, TargetIsTheOwnedCellNearestTheCentroidOnRandomScenes) {
  std::mt19937 rng(77);
  int targets = 0;
  for (int map = 0; map < 40; ++map) {
    Scene scene = test::randomSensedScene(500u + map, rng, 1 + map % 5, 30, 22, 0.7, map % 7);
    const int n = static_cast<int>(scene.robots.size());
    std::vector<std::uint8_t> needs(static_cast<std::size_t>(n), 1);
    if (n > 1) needs[static_cast<std::size_t>(map % n)] = 0;  // left untouched
    std::vector<Decision> d(static_cast<std::size_t>(n));
    for (Decision& x : d) x.mode = RobotMode::Explore;
    CoverageScratch cs;
    coverageDecisions(scene.view(), needs, 1e-9, d, cs);
    for (int i = 0; i < n; ++i) {
      if (!needs[static_cast<std::size_t>(i)]) {
        EXPECT_EQ(d[static_cast<std::size_t>(i)].mode, RobotMode::Explore);
        continue;
      }
      long double sx = 0, sy = 0;
      long long count = 0;
      for (int q = 0; q < scene.geo.width * scene.geo.height; ++q) {
        if (scene.field.owner[q] != i) continue;
        const Vec2 c = scene.geo.cellCentre(q);
        sx += c.x;
        sy += c.y;
        ++count;
      }
      ASSERT_GT(count, 0);
      const long double cx = sx / count, cy = sy / count;
      long double best = 1e30L;
      for (int q = 0; q < scene.geo.width * scene.geo.height; ++q) {
        if (scene.field.owner[q] != i) continue;
        const Vec2 c = scene.geo.cellCentre(q);
        best = std::min(best, (c.x - cx) * (c.x - cx) + (c.y - cy) * (c.y - cy));
      }
      int expected = -1;
      for (int q = 0; q < scene.geo.width * scene.geo.height && expected < 0; ++q) {
        if (scene.field.owner[q] != i) continue;
        const Vec2 c = scene.geo.cellCentre(q);
        if ((c.x - cx) * (c.x - cx) + (c.y - cy) * (c.y - cy) <= best + 1e-9L) expected = q;
      }
      EXPECT_EQ(cs.targets()[static_cast<std::size_t>(i)], expected) << "map " << map << " robot " << i;
      ++targets;
      const Decision& di = d[static_cast<std::size_t>(i)];
      if (di.mode == RobotMode::Cover) {
        const Vec2 e = firstSegmentDirection(scene.geo, scene.robots[static_cast<std::size_t>(i)],
                                             scene.dirs, expected);
        EXPECT_EQ(di.heading, angleOf(e));
      } else {
        EXPECT_EQ(di.mode, RobotMode::Idle);
      }
    }
  }
  EXPECT_GT(targets, 60);
}

TEST(CoverageFallback, RobotWithoutFrontierCoversWhileTheOtherExplores) {
  const Scene scene({
      "##############",
      "#R.....#.....?",
      "#......#...R.?",
      "#......#.....?",
      "##############",
  });
  auto s = make("discoverage");
  const auto d = decide(*s, scene);
  EXPECT_EQ(d[0].mode, RobotMode::Cover);
  EXPECT_EQ(d[1].mode, RobotMode::Explore);
}

TEST(Registry, RejectsUnknownNamesAndOutOfRangeValues) {
  EXPECT_NE(makeStrategy("nope", {}).error().message.find("unknown strategy"), std::string::npos);
  EXPECT_NE(makeStrategy("discoverage", {{"thetta", 1.0}}).error().message.find("no parameter 'thetta'"), std::string::npos);
  EXPECT_NE(makeStrategy("discoverage", {{"theta", -1.0}}).error().message.find("outside"), std::string::npos);
  const auto ok = makeStrategy("discoverage", {{"theta", 0.3}});
  ASSERT_TRUE(ok.ok());
  EXPECT_DOUBLE_EQ(ok.value()->parameterValues()[0], 0.3);
}

// A likely typo is answered with the nearest name; a name that is no near miss is not.
TEST(Registry, SuggestsTheNameAMisspeltOneMeant) {
  const auto ends = [](const std::string& m, std::string_view tail) {
    return m.size() >= tail.size() && m.compare(m.size() - tail.size(), tail.size(), tail) == 0;
  };
  const std::string strategy = makeStrategy("discoverge", {}).error().message;
  EXPECT_TRUE(ends(strategy, "); did you mean 'discoverage'?")) << strategy;
  const std::string parameter =
      makeStrategy("discoverage-endgame", {{"collect_alon", 0.1}}).error().message;
  EXPECT_TRUE(ends(parameter, "; did you mean 'collect_alone'?")) << parameter;
  EXPECT_TRUE(ends(makeStrategy("discoverage", {{"thetta", 1.0}}).error().message,
                   "; did you mean 'theta'?"));
  EXPECT_EQ(makeStrategy("nope", {}).error().message.find("did you mean"), std::string::npos);
  EXPECT_EQ(makeStrategy("mindist", {{"speed", 1.0}}).error().message.find("did you mean"),
            std::string::npos);
}

}  // namespace
}  // namespace dc
