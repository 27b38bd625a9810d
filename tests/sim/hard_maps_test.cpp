// Exploration makes progress on maps with narrow structures: every strategy, dynamics, radius and
// team size completes on seeded generated maps (include/discoverage/sim/map_generators.hpp).

#include "discoverage/sim/map_generators.hpp"

#include <gtest/gtest.h>

#include <array>
#include <span>
#include <sstream>
#include <string>

#include "discoverage/sim/experiment.hpp"
#include "test_maps.hpp"

namespace dc {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr int kAddressSanitizer = 1;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr int kAddressSanitizer = 1;
#else
constexpr int kAddressSanitizer = 0;
#endif
#else
constexpr int kAddressSanitizer = 0;
#endif

int freeCells(const TruthMap& m) { return m.freeCellCount(); }

TEST(HardMaps, AreDeterministicBorderedAndConnected) {
  for (const HardMapKind kind : {HardMapKind::DashedWalls, HardMapKind::Shelving, HardMapKind::Pinholes,
                                 HardMapKind::Comb, HardMapKind::DiagonalSlits}) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      const HardMapParams p{kind, 40 + static_cast<int>(seed % 7) * 6, 44, 0.05, seed};
      const TruthMap a = generateHardMap(p), b = generateHardMap(p);
      ASSERT_EQ(a.cells.size(), b.cells.size());
      for (int i = 0; i < a.cells.size(); ++i) ASSERT_EQ(a.cells[i], b.cells[i]);
      const int w = a.geometry.width, h = a.geometry.height;
      for (int x = 0; x < w; ++x) {
        EXPECT_EQ(a.cells.at(x, 0), Truth::Obstacle);
        EXPECT_EQ(a.cells.at(x, h - 1), Truth::Obstacle);
      }
      for (int y = 0; y < h; ++y) {
        EXPECT_EQ(a.cells.at(0, y), Truth::Obstacle);
        EXPECT_EQ(a.cells.at(w - 1, y), Truth::Obstacle);
      }
      // One free region holding a fair share of the map: everything free is reachable from a start.
      int any = -1;
      for (int i = 0; i < a.cells.size() && any < 0; ++i)
        if (a.cells[i] == Truth::Free) any = i;
      ASSERT_GE(any, 0);
      const Grid<std::uint8_t> reach = reachableFreeCells(a, std::array{a.geometry.cellCentre(any)});
      int reached = 0;
      for (const std::uint8_t v : reach) reached += v;
      EXPECT_EQ(reached, freeCells(a)) << toString(kind) << " seed " << seed;
      EXPECT_GT(freeCells(a) * 2, w * h) << toString(kind) << " seed " << seed;
    }
  }
}

TEST(HardMaps, KindsDifferAndSeedsMatter) {
  const TruthMap a = generateHardMap({HardMapKind::Comb, 50, 50, 0.05, 3});
  const TruthMap b = generateHardMap({HardMapKind::Comb, 50, 50, 0.05, 4});
  const TruthMap c = generateHardMap({HardMapKind::Shelving, 50, 50, 0.05, 3});
  int ab = 0, ac = 0;
  for (int i = 0; i < a.cells.size(); ++i) {
    ab += a.cells[i] != b.cells[i];
    ac += a.cells[i] != c.cells[i];
  }
  EXPECT_GT(ab, 20);
  EXPECT_GT(ac, 20);
}

// The property: with S strategies there are 8 S configurations (strategy x dynamics x radius x team
// size); case i runs on a map of kind i % 5 at resolution (i / 40 S) % 3 the configuration
// (i / 5) % 8 S, so that the 120 S cases are every configuration on every kind at every
// resolution; under the sanitizers, every fifth. Returns the runs that did not complete.
int incompleteHardMapRuns(std::span<const char* const> strategies, std::ostringstream& report) {
  static constexpr double kResolutions[] = {0.05, 0.1, 0.025};
  const int s = static_cast<int>(strategies.size());
  const int configurations = 8 * s, cases = 120 * s, stride = kAddressSanitizer ? 5 : 1;
  int failures = 0;
  for (int i = 0; i < cases; i += stride) {
    const auto seed = static_cast<std::uint64_t>(i + 1);
    const int combo = (i / 5) % configurations;
    HardMapParams p;
    p.kind = static_cast<HardMapKind>(i % 5);
    p.seed = seed;
    p.width = 40 + static_cast<int>((seed * 7919) % 41);
    p.height = 40 + static_cast<int>((seed * 104729) % 41);
    p.resolution = kResolutions[(i / (5 * configurations)) % 3];
    SimConfig c;
    c.strategy = strategies[static_cast<std::size_t>(combo % s)];
    c.dynamics = (combo / s) % 2 == 0 ? DynamicsKind::Integrator : DynamicsKind::Unicycle;
    // A radius of one cell: the 1-2-cell gaps close, 3-cell ones stay open.
    c.robot_radius = (combo / (2 * s)) % 2 == 0 ? 0.0 : p.resolution;
    c.robot_count = (combo / (4 * s)) % 2 == 0 ? 1 : 3;
    c.sensor_range = 1.0;
    c.speed = 0.1;
    c.seed = seed;
    auto made = makeSimulation(generateHardMap(p), c);
    EXPECT_TRUE(made.ok()) << made.error().message;
    if (!made.ok()) return cases;
    Simulation& sim = *made.value();
    sim.run();
    if (sim.status() != RunStatus::Complete) {
      ++failures;
      report << "  " << toString(p.kind) << " seed " << seed << " " << p.width << "x" << p.height
             << " @" << p.resolution << " m: " << c.strategy << " " << toString(c.dynamics)
             << " radius " << c.robot_radius << " robots " << c.robot_count << " -> "
             << toString(sim.status()) << " at " << sim.iteration() << ", explored "
             << sim.history().back().explored_fraction << "\n";
    } else if (sim.history().back().explored_fraction != 1.0) {
      // A completed run has seen its whole explorable area, whatever the radius.
      ++failures;
      report << "  " << toString(p.kind) << " seed " << seed << " radius " << c.robot_radius
             << ": complete at explored " << sim.history().back().explored_fraction << "\n";
    }
  }
  return failures;
}

TEST(HardMaps, EveryStrategyDynamicsRadiusAndTeamCompletes) {
  static constexpr const char* kStrategies[] = {"discoverage", "mindist", "coordinated"};
  std::ostringstream report;
  const int failures = incompleteHardMapRuns(kStrategies, report);
  EXPECT_EQ(failures, 0) << failures
                         << " runs did not complete, or completed below the whole explorable area:\n"
                         << report.str();
}

// The end-game variant (include/discoverage/explore/discoverage_endgame_strategy.hpp), alone so
// that the cases above stay as they are.
TEST(HardMaps, TheEndgameVariantCompletesWithEveryDynamicsRadiusAndTeam) {
  static constexpr const char* kStrategies[] = {"discoverage-endgame"};
  std::ostringstream report;
  const int failures = incompleteHardMapRuns(kStrategies, report);
  EXPECT_EQ(failures, 0) << failures
                         << " runs did not complete, or completed below the whole explorable area:\n"
                         << report.str();
}

// Two runs of examples/hard_maps_sweep.sh that stalled when the recovery counted rounds, not
// moves, and wanted a cycle to return to a hundredth of a cell: a unicycle in front of a pinhole
// that turns half a circle between two poses 0.1 m apart and creeps by 0.9 mm per cycle (12 rounds
// a cycle), and one that visits four poses by turns (22 rounds a cycle).
TEST(HardMaps, UnicycleCyclesWithTurnsAreBroken) {
  struct Case {
    HardMapKind kind;
    std::uint64_t seed;
    Vec2 start;
  };
  for (const Case& k : {Case{HardMapKind::Pinholes, 3, {2.4375, 2.3125}},
                        Case{HardMapKind::Shelving, 4, {1.5875, 0.6875}}}) {
    SimConfig c;
    c.strategy = "discoverage-endgame";
    c.dynamics = DynamicsKind::Unicycle;
    c.sensor_range = 1.0;
    c.speed = 0.1;
    c.starts = {k.start};
    auto made = makeSimulation(generateHardMap({k.kind, 100, 100, 0.025, k.seed}), c);
    ASSERT_TRUE(made.ok()) << made.error().message;
    Simulation& sim = *made.value();
    sim.run();
    EXPECT_EQ(sim.status(), RunStatus::Complete) << toString(k.kind) << " seed " << k.seed;
    EXPECT_EQ(sim.history().back().explored_fraction, 1.0) << toString(k.kind);
  }
}

// Heads right left of x = 0.5 m and left elsewhere: from x = 0.45 m with v = 0.1 m it flips
// between 0.45 and 0.55 for ever, seeing nothing new.
class FlipStrategy : public Strategy {
 public:
  std::string_view name() const override { return "flip"; }
  void decide(const TeamView& view, std::span<Decision> decisions) override {
    for (int i = 0; i < view.robotCount(); ++i)
      decisions[static_cast<std::size_t>(i)] = {RobotMode::Explore, view.positions[static_cast<std::size_t>(i)].x < 0.5 ? 0.0 : 3.14159, 1.0};
  }
};

TEST(OscillationRecovery, ACyclingRobotFollowsThePathUntilTheBeliefChanges) {
  const TruthMap corridor = test::drawTruth({"########################",
                                             "#......................#",
                                             "#......................#",
                                             "########################"},
                                            0.1);
  SimConfig c;
  c.sensor_range = 0.3;
  c.speed = 0.1;
  c.max_iterations = 2000;
  c.stall_iterations = 50;
  Simulation sim(corridor, c, {{0.45, 0.15}}, std::make_unique<FlipStrategy>());
  bool recovered = false;
  while (sim.step()) recovered = recovered || sim.decisions()[0].stop_at_goal;
  EXPECT_TRUE(recovered);
  EXPECT_EQ(sim.status(), RunStatus::Complete);
  EXPECT_DOUBLE_EQ(sim.history().back().explored_fraction, 1.0);
}

}  // namespace
}  // namespace dc
