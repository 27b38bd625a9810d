#include "discoverage/explore/coordinated_strategy.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string_view>
#include <vector>

#include "discoverage/core/sensor.hpp"
#include "discoverage/explore/mindist_strategy.hpp"
#include "discoverage/explore/registry.hpp"
#include "explore/scene.hpp"
#include "test_maps.hpp"

namespace dc {
namespace {

using test::Scene;
using test::decide;
using test::make;

CoordinatedStrategy& asCoordinated(Strategy& s) {
  auto* c = dynamic_cast<CoordinatedStrategy*>(&s);
  EXPECT_NE(c, nullptr);
  return *c;
}

// Two robots side by side across a corridor, both nearer its west end. The Voronoi boundary
// runs along the corridor, so each robot owns frontier cells at both ends.
const std::vector<std::string_view> kCorridor = {
    "####################",
    "?......R...........?",
    "?......R...........?",
    "####################",
};

TEST(Coordinated, IsRegisteredWithItsTunables) {
  const std::optional<StrategyInfo> info = findStrategy("coordinated");
  ASSERT_TRUE(info.has_value());
  ASSERT_EQ(info->parameters.size(), 2u);
  EXPECT_EQ(info->parameters[0].name, "beta");
  EXPECT_EQ(info->parameters[0].default_value, 1.0);
  EXPECT_EQ(info->parameters[1].name, "utility_range");
  EXPECT_NE(info->citation.find("Burgard"), std::string_view::npos);
  EXPECT_EQ(make("coordinated")->name(), "coordinated");
}

TEST(Coordinated, SendsSideBySideRobotsToOppositeEndsOfACorridor) {
  const Scene scene(kCorridor);
  ASSERT_EQ(scene.robots.size(), 2u);

  // MinDist in the same Voronoi situation: both robots head for the nearer, west end.
  auto mindist = make("mindist");
  const auto m = decide(*mindist, scene);
  ASSERT_EQ(m[0].mode, RobotMode::Explore);
  ASSERT_EQ(m[1].mode, RobotMode::Explore);
  EXPECT_LT(std::cos(m[0].heading), -0.9);
  EXPECT_LT(std::cos(m[1].heading), -0.9);

  // Coordinated: the first robot takes the west end, which lowers the utility of the frontier
  // cells there; the second one is sent east.
  auto s = make("coordinated");
  const auto d = decide(*s, scene);
  ASSERT_EQ(d[0].mode, RobotMode::Explore);
  ASSERT_EQ(d[1].mode, RobotMode::Explore);
  EXPECT_LT(std::cos(d[0].heading), -0.9) << d[0].heading;
  EXPECT_GT(std::cos(d[1].heading), 0.9) << d[1].heading;

  const auto a = asCoordinated(*s).assignments();
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].robot, 0);  // tie between the two: the lower robot index goes first
  EXPECT_EQ(a[0].target, scene.geo.index({1, 2}));
  EXPECT_EQ(a[1].robot, 1);
  EXPECT_EQ(a[1].target, scene.geo.index({18, 1}));
}

TEST(Coordinated, HugeBetaIgnoresUtilityAndSendsBothToTheNearestEnd) {
  const Scene scene(kCorridor);
  auto s = make("coordinated", {{"beta", 1e6}});
  const auto d = decide(*s, scene);
  EXPECT_LT(std::cos(d[0].heading), -0.9);
  EXPECT_LT(std::cos(d[1].heading), -0.9);
}

TEST(Coordinated, NoReductionBeyondTheUtilityRange) {
  // A utility range shorter than the distance between the two west frontier cells (1 m) leaves
  // the second robot's west cell at full utility: both go west again.
  const Scene scene(kCorridor);
  auto s = make("coordinated", {{"utility_range", 0.9}});
  const auto d = decide(*s, scene);
  EXPECT_LT(std::cos(d[0].heading), -0.9);
  EXPECT_LT(std::cos(d[1].heading), -0.9);
}

TEST(Coordinated, OneRobotGoesToTheNearestFrontier) {
  const Scene scene({
      "##############",
      "#?..........?#",
      "#?..R........#",
      "#?...........#",
      "##############",
  });
  auto s = make("coordinated");
  const auto d = decide(*s, scene);
  ASSERT_EQ(d[0].mode, RobotMode::Explore);
  const auto a = asCoordinated(*s).assignments();
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].target, MinDistStrategy::nearestFrontier(scene.view(), 0));
  EXPECT_LT(std::cos(d[0].heading), -0.9);  // west: the frontier column x = 2 is 2 m away
  // U = 1 - beta * d / d_max for the lone robot.
  const GeodesicField& f = asCoordinated(*s).robotField(0);
  float longest = 0.0f;
  for (int q : scene.part.cells) longest = std::max(longest, f.distance[q]);
  EXPECT_NEAR(a[0].score, 1.0 - f.distance[a[0].target] / longest, 1e-9);
}

TEST(Coordinated, WithBetaZeroEveryTargetIsWorthOneAndTheLowestCellWins) {
  const Scene scene({
      "##########",
      "#?......?#",
      "#......R.#",
      "##########",
  });
  auto s = make("coordinated", {{"beta", 0.0}});
  decide(*s, scene);
  const auto a = asCoordinated(*s).assignments();
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].target, *std::min_element(scene.part.cells.begin(), scene.part.cells.end()));
  EXPECT_DOUBLE_EQ(a[0].score, 1.0);
}

TEST(Coordinated, OneRobotMatchesMinDistOnRandomBeliefs) {
  std::mt19937 rng(5);
  auto coordinated = make("coordinated", {{"beta", 0.5}});
  int compared = 0;
  for (int trial = 0; trial < 30; ++trial) {
    Scene scene = test::randomSensedScene(700u + static_cast<unsigned>(trial), rng, 1);
    const auto d = decide(*coordinated, scene);
    const int nearest = MinDistStrategy::nearestFrontier(scene.view(), 0);
    const auto a = asCoordinated(*coordinated).assignments();
    ASSERT_EQ(a.empty(), nearest < 0) << "trial " << trial;
    if (nearest < 0) {
      EXPECT_NE(d[0].mode, RobotMode::Explore);
      continue;
    }
    // The same distance (the cell itself may differ between equally near cells).
    EXPECT_NEAR(asCoordinated(*coordinated).robotField(0).distance[a[0].target],
                scene.field.distance[nearest], 1e-5)
        << "trial " << trial;
    ++compared;
  }
  EXPECT_GT(compared, 15);
}

// Random beliefs sensed by several robots.
Scene randomScene(int robots, unsigned seed) {
  const int w = 30, h = 22;
  TruthMap truth{GridGeometry{w, h, 0.1, {-0.3, 0.2}}, Grid<Truth>(w, h, Truth::Free)};
  const auto mask = test::randomMask(w, h, 0.15, seed);
  for (int i = 0; i < mask.size(); ++i) truth.cells[i] = mask[i] ? Truth::Obstacle : Truth::Free;
  const Grid<std::uint8_t> truth_blocking = blockingMask(truth);
  Scene scene;
  scene.geo = truth.geometry;
  scene.belief = BeliefMap(truth.geometry, 0.0);
  scene.sensor_range = 0.5;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> cell(0, w * h - 1);
  SensorScratch ss;
  for (int k = 0; k < robots; ++k) {
    int c = cell(rng);
    while (mask[c]) c = cell(rng);
    scene.robots.push_back(truth.geometry.cellCentre(c));
    sense(truth, truth_blocking, scene.robots.back(), scene.sensor_range, scene.belief, ss);
  }
  scene.compute();
  return scene;
}

TEST(Coordinated, GreedyAssignmentUsesEachRobotOnceAndIsDeterministic) {
  int assigned_total = 0;
  for (unsigned seed = 0; seed < 25; ++seed) {
    const Scene scene = randomScene(4, 40 + seed);
    const double beta = 0.25 + 0.25 * (seed % 4);
    auto s = make("coordinated", {{"beta", beta}});
    auto t = make("coordinated", {{"beta", beta}});
    decide(*t, randomScene(2, 999));  // a different history must not matter
    const auto d1 = decide(*s, scene);
    const auto d2 = decide(*s, scene);
    const auto d3 = decide(*t, scene);
    for (std::size_t i = 0; i < d1.size(); ++i) {
      ASSERT_EQ(d1[i].mode, d2[i].mode);
      ASSERT_EQ(d1[i].heading, d2[i].heading);
      ASSERT_EQ(d1[i].goal_distance, d2[i].goal_distance);
      ASSERT_EQ(d1[i].mode, d3[i].mode);
      ASSERT_EQ(d1[i].heading, d3[i].heading);
    }

    // Each robot at most once, and exactly the assigned robots explore.
    const auto a = asCoordinated(*s).assignments();
    std::vector<int> times(scene.robots.size(), 0);
    for (const auto& x : a) ++times[static_cast<std::size_t>(x.robot)];
    for (std::size_t i = 0; i < times.size(); ++i) {
      ASSERT_LE(times[i], 1) << "seed " << seed;
      EXPECT_EQ(times[i] == 1, d1[i].mode == RobotMode::Explore) << "seed " << seed << " robot " << i;
    }
    assigned_total += static_cast<int>(a.size());

    // Reference greedy from scratch: per-robot fields computed here, U(t) = 1 - sum of P over the
    // targets assigned so far. Every choice must maximise the score among the unassigned robots.
    const int n = static_cast<int>(scene.robots.size());
    std::vector<GeodesicField> f(static_cast<std::size_t>(n));
    GeodesicScratch gs;
    double longest = 0.0;
    for (int i = 0; i < n; ++i) {
      computeGeodesicField(scene.traversable, scene.geo, std::span(&scene.robots[i], 1),
                           DistanceMode::Octile, f[static_cast<std::size_t>(i)], gs);
      for (int q : scene.part.cells) {
        const float dq = f[static_cast<std::size_t>(i)].distance[q];
        if (std::isfinite(dq)) longest = std::max(longest, static_cast<double>(dq));
      }
    }
    std::vector<int> chosen;
    std::vector<std::uint8_t> done(static_cast<std::size_t>(n), 0);
    for (const auto& x : a) {
      ASSERT_FALSE(done[static_cast<std::size_t>(x.robot)]);
      double best = -1e300;
      for (int i = 0; i < n; ++i) {
        if (done[static_cast<std::size_t>(i)]) continue;
        for (int q : scene.part.cells) {
          const double dq = f[static_cast<std::size_t>(i)].distance[q];
          if (!std::isfinite(dq) || scene.geo.cellCentre(q) == scene.robots[i]) continue;
          double u = 1.0;
          for (int c : chosen) {
            const double dist = distance(scene.geo.cellCentre(q), scene.geo.cellCentre(c));
            u -= std::max(0.0, 1.0 - dist / scene.sensor_range);
          }
          best = std::max(best, u - beta * dq / longest);
        }
      }
      EXPECT_NEAR(x.score, best, 1e-9) << "seed " << seed;
      // It heads along the first segment that robot's own direction field gives, bit for bit.
      const std::size_t r = static_cast<std::size_t>(x.robot);
      DirectionField dir;
      DirectionScratch ds;
      computeDirectionField(scene.blocking, scene.geo, std::span(&scene.robots[r], 1), f[r], dir,
                            ds);
      const Vec2 e = firstSegmentDirection(scene.geo, scene.robots[r], dir, x.target);
      EXPECT_EQ(d1[r].heading, angleOf(e)) << "seed " << seed << " robot " << r;
      EXPECT_EQ(d1[r].goal_distance,
                distance(scene.robots[r], scene.geo.cellCentre(dir.first_corner[x.target])))
          << "seed " << seed << " robot " << r;
      chosen.push_back(x.target);
      done[static_cast<std::size_t>(x.robot)] = 1;
    }
    // Nobody who could reach a target was left out.
    for (int i = 0; i < n; ++i) {
      if (done[static_cast<std::size_t>(i)]) continue;
      for (int q : scene.part.cells)
        EXPECT_FALSE(std::isfinite(f[static_cast<std::size_t>(i)].distance[q]) &&
                     !(scene.geo.cellCentre(q) == scene.robots[i]))
            << "seed " << seed << " robot " << i;
    }
  }
  EXPECT_GT(assigned_total, 40);
}

}  // namespace
}  // namespace dc
