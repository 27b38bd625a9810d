// Limited communication (include/discoverage/sim/communication.hpp): own maps, links, latency,
// loss, bandwidth, relay, and robots out of step.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "discoverage/core/line_of_sight.hpp"
#include "discoverage/core/sensor.hpp"
#include "discoverage/sim/simulation.hpp"
#include "run_checks.hpp"
#include "test_maps.hpp"

namespace dc {
namespace {

using test::randomWalledTruth;

constexpr unsigned kStaleCases = 24;

// Every robot stays where it is: what a robot knows then depends on communication alone.
class StandStill final : public Strategy {
 public:
  std::string_view name() const override { return "stand-still"; }
  void decide(const TeamView& view, std::span<Decision> decisions) override {
    ASSERT_EQ(decisions.size(), view.positions.size());
    for (Decision& d : decisions) d = Decision{};
  }
};

SimConfig smallConfig(const char* strategy) {
  SimConfig c;
  c.strategy = strategy;
  c.sensor_range = 0.4;
  c.speed = 0.1;
  c.max_iterations = 400;
  return c;
}

Simulation makeSim(const TruthMap& truth, SimConfig c, std::vector<Vec2> starts,
                   std::unique_ptr<Strategy> strategy = nullptr) {
  if (!strategy) {
    auto b = makeStrategy(c.strategy, c.strategy_parameters);
    EXPECT_TRUE(b.ok()) << (b.ok() ? "" : b.error().message);
    strategy = std::move(b).value();
  }
  c.starts = starts;
  EXPECT_TRUE(validateConfig(c).ok()) << validateConfig(c).error().message;
  EXPECT_TRUE(checkStarts(truth, starts, c.robot_radius).ok());
  return Simulation(truth, c, std::move(starts), std::move(strategy));
}

CommConfig unlimited() {
  CommConfig m;
  m.model = CommModel::Limited;
  return m;
}

void expectSameRun(const Simulation& a, const Simulation& b, const std::string& what) {
  ASSERT_EQ(a.iteration(), b.iteration()) << what;
  EXPECT_EQ(a.status(), b.status()) << what;
  ASSERT_EQ(a.trajectory().size(), b.trajectory().size()) << what;
  for (std::size_t k = 0; k < a.trajectory().size(); ++k) {
    ASSERT_EQ(a.trajectory()[k].position, b.trajectory()[k].position) << what << " state " << k;
    ASSERT_EQ(a.trajectory()[k].heading, b.trajectory()[k].heading) << what << " state " << k;
    ASSERT_EQ(a.trajectory()[k].mode, b.trajectory()[k].mode) << what << " state " << k;
  }
  EXPECT_EQ(a.belief().knowledge(), b.belief().knowledge()) << what;
  EXPECT_EQ(a.belief().frontierCells(), b.belief().frontierCells()) << what;
}

TEST(Communication, LimitedWithoutLimitsEqualsIdealBitForBit) {
  const TruthMap rooms = test::roomsMap();
  const TruthMap random = randomWalledTruth(40, 30, 0.12, 5);
  std::mt19937_64 rng(3);
  const std::vector<Vec2> random_starts = randomStarts(random, 3, 0.0, rng);
  ASSERT_EQ(random_starts.size(), 3u);
  const std::vector<std::pair<const TruthMap*, std::vector<Vec2>>> cases = {
      {&rooms, {{0.55, 0.25}, {2.55, 0.95}, {1.45, 0.45}}}, {&random, random_starts}};
  for (const auto& [truth, starts] : cases)
    for (const char* strategy : {"discoverage", "mindist", "coordinated"}) {
      const std::string what = std::string(strategy) + (truth == &rooms ? " rooms" : " random");
      SimConfig c = smallConfig(strategy);
      Simulation ideal = makeSim(*truth, c, starts);
      c.comm = unlimited();
      Simulation limited = makeSim(*truth, c, starts);
      ASSERT_NE(limited.knowledge(), nullptr);
      ideal.step();
      limited.step();
      // Identical knowledge: one planning round serves the whole team.
      EXPECT_EQ(limited.knowledge()->plannerRounds(), 1) << what;
      ideal.run();
      limited.run();
      expectSameRun(ideal, limited, what);
      int found = 0;
      for (int r = 0; r < limited.robotCount(); ++r) {
        EXPECT_EQ(limited.knowledge()->map(r).knowledge(), ideal.belief().knowledge()) << what << " robot " << r;
        found += limited.knowledge()->foundCells(r);
      }
      // Every cell is found once: a robot hears of what the others found before it senses again.
      // Only explorable cells count (the same denominator as explored_fraction).
      int known_explorable = 0;
      const CellBits& explorable = ideal.explorableCells();
      for (int i = 0; i < explorable.size(); ++i)
        known_explorable += explorable[i] && ideal.belief().at(i) == Knowledge::Free;
      EXPECT_EQ(limited.knowledge()->overlapCells(), 0) << what;
      EXPECT_EQ(found, known_explorable) << what;
      EXPECT_EQ(limited.knowledge()->countedFree(0), known_explorable) << what;
    }
}

TEST(Communication, ARobotOutOfRangeLearnsNothingFromTheOthers) {
  const TruthMap truth = test::roomsMap();
  for (const char* strategy : {"discoverage", "mindist"}) {
    SimConfig c = smallConfig(strategy);
    c.comm = unlimited();
    c.comm.range = 0.3;
    Simulation team = makeSim(truth, c, {{0.55, 0.25}, {2.55, 0.95}});
    SimConfig solo_config = c;
    solo_config.comm = CommConfig{};
    Simulation solo = makeSim(truth, solo_config, {{0.55, 0.25}});
    int compared = 0;
    int others_only = 0;  // cells the team knows that robot 0 does not
    while (!team.knowledge()->inContact(0, 1)) {
      others_only = std::max(others_only, team.belief().knownCount() - team.knowledge()->map(0).knownCount());
      ASSERT_EQ(team.robots()[0].position, solo.robots()[0].position) << strategy << " iteration " << team.iteration();
      ASSERT_EQ(team.knowledge()->map(0).knowledge(), solo.belief().knowledge()) << strategy << " iteration " << team.iteration();
      EXPECT_EQ(team.knowledge()->heard(0, 1).sent_at, -1);
      ++compared;
      if (!team.step() || !solo.step()) break;
    }
    EXPECT_GT(compared, 20) << strategy;
    EXPECT_GT(team.knowledge()->foundCells(1), 0) << strategy;
    // The other robot did find cells meanwhile.
    EXPECT_GT(others_only, 20) << strategy;
  }
}

TEST(Communication, LatencyDelaysKnowledgeByExactlyThatManyIterations) {
  const TruthMap truth = test::roomsMap();
  for (const int latency : {0, 1, 4}) {
    SimConfig c = smallConfig("discoverage");
    c.comm = unlimited();
    c.comm.latency = latency;
    c.stall_iterations = 1000;
    c.max_iterations = latency + 3;
    Simulation sim = makeSim(truth, c, {{0.55, 0.25}, {2.55, 0.95}}, std::make_unique<StandStill>());
    const BeliefMap& own = sim.knowledge()->map(1);
    const int alone = own.knownCount();
    do {
      const int k = sim.iteration();
      if (k < latency) {
        EXPECT_EQ(own.knownCount(), alone) << "latency " << latency << " iteration " << k;
        EXPECT_EQ(sim.knowledge()->heard(1, 0).sent_at, -1);
      } else {
        EXPECT_EQ(own.knowledge(), sim.belief().knowledge()) << "latency " << latency << " iteration " << k;
        EXPECT_EQ(sim.knowledge()->heard(1, 0).sent_at, k - latency);
      }
    } while (sim.step());
    if (latency > 0) {
      EXPECT_GT(sim.belief().knownCount(), alone);
    }
  }
}

TEST(Communication, MessageLossIsSeededAndReproducible) {
  const TruthMap truth = test::roomsMap();
  SimConfig c = smallConfig("discoverage");
  c.comm = unlimited();
  c.comm.loss = 0.5;
  c.comm.latency = 2;
  const std::vector<Vec2> starts = {{0.55, 0.25}, {2.55, 0.95}, {1.45, 0.45}};
  Simulation a = makeSim(truth, c, starts);
  Simulation b = makeSim(truth, c, starts);
  a.run();
  b.run();
  expectSameRun(a, b, "same seed");
  const CommCounters& n = a.knowledge()->counters();
  EXPECT_EQ(n.messages_lost, b.knowledge()->counters().messages_lost);
  EXPECT_GT(n.messages_lost, n.messages_sent / 4);
  EXPECT_LT(n.messages_lost, n.messages_sent * 3 / 4);
  c.seed = 2;
  Simulation other = makeSim(truth, c, starts);
  other.run();
  EXPECT_NE(other.knowledge()->counters().messages_lost, n.messages_lost);
}

TEST(Communication, BandwidthLimitsTheCellsPerLinkAndIteration) {
  const TruthMap truth = test::roomsMap();
  SimConfig c = smallConfig("discoverage");
  c.comm = unlimited();
  c.comm.bandwidth = 3;
  c.stall_iterations = 1000;
  c.max_iterations = 60;
  Simulation sim = makeSim(truth, c, {{0.55, 0.25}, {2.55, 0.95}}, std::make_unique<StandStill>());
  sim.run();
  const auto& h = sim.commHistory();
  ASSERT_EQ(h.size(), static_cast<std::size_t>(sim.iteration() + 1));
  for (std::size_t k = 1; k < h.size(); ++k) {
    const std::uint64_t messages = h[k].messages_sent - h[k - 1].messages_sent;
    EXPECT_EQ(messages, 2u) << k;  // one each way
    EXPECT_LE(h[k].cells_sent - h[k - 1].cells_sent, 3 * messages) << k;
  }
  // The queues drain in the end: both robots know everything the team found.
  EXPECT_EQ(sim.knowledge()->map(0).knowledge(), sim.belief().knowledge());
  EXPECT_EQ(sim.knowledge()->map(1).knowledge(), sim.belief().knowledge());
  // ... but not at once: the first iterations see only a few cells each.
  EXPECT_LT(sim.ownFractionHistory()[2 * 2 + 1], sim.history()[2].explored_fraction);
}

TEST(Communication, RelayJoinsTwoRobotsThroughAThird) {
  const TruthMap truth = test::roomsMap();
  for (const bool relay : {false, true}) {
    SimConfig c = smallConfig("discoverage");
    c.comm = unlimited();
    c.comm.range = 0.75;
    c.comm.relay = relay;
    c.stall_iterations = 1000;
    c.max_iterations = 3;
    Simulation sim = makeSim(truth, c, {{0.55, 0.95}, {1.25, 0.95}, {1.95, 0.95}}, std::make_unique<StandStill>());
    sim.run();
    const TeamKnowledge& k = *sim.knowledge();
    EXPECT_TRUE(k.directLink(0, 1) && k.directLink(1, 2));
    EXPECT_FALSE(k.directLink(0, 2));
    EXPECT_EQ(k.inContact(0, 2), relay);
    EXPECT_EQ(k.heard(0, 2).sent_at >= 0, relay);
    EXPECT_EQ(k.heard(2, 0).sent_at >= 0, relay);
    EXPECT_EQ(sim.commHistory().back().links, relay ? 3 : 2);
  }
}

TEST(Communication, LineOfSightBlocksLinksThroughWalls) {
  const TruthMap truth = test::roomsMap();
  // Either side of the wall at x = 0.9 m, 0.6 m apart.
  for (const bool los : {false, true}) {
    SimConfig c = smallConfig("discoverage");
    c.comm = unlimited();
    c.comm.range = 1.0;
    c.comm.line_of_sight = los;
    c.max_iterations = 1;
    Simulation sim = makeSim(truth, c, {{0.65, 0.45}, {1.25, 0.45}}, std::make_unique<StandStill>());
    EXPECT_EQ(sim.knowledge()->directLink(0, 1), !los);
  }
}

TEST(Communication, NoRunCrossesAWallUnderAnySetting) {
  for (unsigned seed = 0; seed < 10; ++seed) {
    const TruthMap truth = randomWalledTruth(36, 28, 0.2, 500 + seed);
    SimConfig c = smallConfig(seed % 3 == 0 ? "mindist" : seed % 3 == 1 ? "discoverage" : "coordinated");
    c.dynamics = seed % 2 ? DynamicsKind::Unicycle : DynamicsKind::Integrator;
    c.unicycle.heading_noise = 0.2;
    c.unicycle.position_noise = 0.03;
    c.max_iterations = 300;
    c.seed = seed;
    c.comm = unlimited();
    c.comm.range = seed % 4 == 0 ? std::numeric_limits<double>::infinity() : 0.3 + 0.2 * (seed % 3);
    c.comm.line_of_sight = seed % 2 == 0;
    c.comm.relay = seed % 3 == 0;
    c.comm.latency = static_cast<int>(seed % 3);
    c.comm.loss = 0.1 * (seed % 4);
    c.comm.bandwidth = static_cast<int>(seed % 5) * 4;
    c.decision_periods = {1 + static_cast<int>(seed % 3)};
    c.random_phase = seed % 2 == 1;
    std::mt19937_64 rng(seed);
    const std::vector<Vec2> starts = randomStarts(truth, 2 + static_cast<int>(seed % 3), 0.0, rng);
    ASSERT_FALSE(starts.empty());
    Simulation sim = makeSim(truth, c, starts);
    sim.run();
    test::expectNeverCrossesAWall(truth, sim, "seed " + std::to_string(seed));
  }
}

// Robots that lose contact behind walls: with the last heard positions kept for ever, frontiers
// near a robot heard long ago stay in that robot's cell of the partition, and robots can wait on
// each other's stale positions until the stall limit. Forgetting them after forgetAfter() ends
// that: every run completes.
int stalledRunsBehindWalls(int forget_after, std::ostringstream& report) {
  int stalled = 0;
  for (unsigned seed = 0; seed < kStaleCases; ++seed) {
    const TruthMap truth = randomWalledTruth(44, 32, 0.22, 900 + seed);
    SimConfig c = smallConfig(seed % 3 == 0 ? "mindist" : seed % 3 == 1 ? "discoverage" : "coordinated");
    c.max_iterations = 4000;
    c.seed = seed;
    c.comm = unlimited();
    c.comm.range = 0.8;
    c.comm.line_of_sight = true;
    c.comm.relay = true;
    c.comm.forget_after = forget_after;
    std::mt19937_64 rng(seed);
    const std::vector<Vec2> starts = randomStarts(truth, 3, 0.0, rng);
    if (starts.empty()) continue;
    Simulation sim = makeSim(truth, c, starts);
    sim.run();
    if (sim.status() != RunStatus::Complete) {
      ++stalled;
      report << "  seed " << seed << " " << c.strategy << ": " << toString(sim.status()) << " at "
             << sim.iteration() << "\n";
    }
  }
  return stalled;
}

TEST(Communication, StalePositionsDoNotHoldFrontiersForEver) {
  std::ostringstream kept, forgotten;
  // The failure this guards against must show without forgetting, or the test proves nothing.
  EXPECT_GT(stalledRunsBehindWalls(1'000'000'000, kept), 0) << "no run stalled with stale positions kept";
  EXPECT_EQ(stalledRunsBehindWalls(0, forgotten), 0) << forgotten.str();
}

TEST(Communication, PositionsAreForgottenAfterTheirAgeAndNeverWhileInContact) {
  CommConfig c;
  EXPECT_EQ(forgetAfter(c, 2.0, 0.1), 20);  // one sensing range at speed v
  c.forget_after = 7;
  EXPECT_EQ(forgetAfter(c, 2.0, 0.1), 7);
  c.latency = 9;  // a robot in contact hears positions latency iterations old
  EXPECT_EQ(forgetAfter(c, 2.0, 0.1), 10);
}

TEST(OutOfStep, ARobotKeepsItsCommandBetweenItsDecisions) {
  const TruthMap truth = test::roomsMap();
  for (const CommModel model : {CommModel::Ideal, CommModel::Limited}) {
    SimConfig c = smallConfig("discoverage");
    c.comm.model = model;
    c.decision_periods = {1, 3};
    c.max_iterations = 60;
    Simulation sim = makeSim(truth, c, {{0.55, 0.25}, {2.55, 0.95}});
    std::vector<Decision> before(sim.decisions().begin(), sim.decisions().end());
    int changes = 0;
    while (true) {
      const int k = sim.iteration();
      if (!sim.step()) break;
      const Decision d = sim.decisions()[1];
      if (k % 3 != 0) {
        EXPECT_EQ(d.heading, before[1].heading) << k;
        EXPECT_EQ(d.goal_distance, before[1].goal_distance) << k;
      } else {
        changes += d.heading != before[1].heading;
      }
      before.assign(sim.decisions().begin(), sim.decisions().end());
    }
    EXPECT_GT(changes, 3);
  }
}

TEST(OutOfStep, RandomPhasesAreSeededAndWithinThePeriod) {
  SimConfig c;
  c.robot_count = 6;
  c.decision_periods = {5};
  c.random_phase = true;
  const std::vector<int> a = decisionPhases(c, 6);
  EXPECT_EQ(a, decisionPhases(c, 6));
  for (const int p : a) EXPECT_TRUE(p >= 0 && p < 5);
  c.seed = 9;
  EXPECT_NE(a, decisionPhases(c, 6));
  c.random_phase = false;
  EXPECT_EQ(decisionPhases(c, 6), std::vector<int>(6, 0));
}

TEST(CommConfig, BadSettingsNameTheKey) {
  auto message = [](auto change) {
    SimConfig c;
    change(c);
    const Status s = validateConfig(c);
    return s.ok() ? std::string() : s.error().message;
  };
  EXPECT_NE(message([](SimConfig& c) { c.robot_count = kMaxGeodesicSources + 1; }).find("robots: at most 32767"),
            std::string::npos);
  EXPECT_EQ(message([](SimConfig& c) { c.robot_count = kMaxGeodesicSources; }), "");
  EXPECT_NE(message([](SimConfig& c) { c.comm.range = -1.0; }).find("comm.range"), std::string::npos);
  EXPECT_NE(message([](SimConfig& c) { c.comm.latency = -1; }).find("comm.latency"), std::string::npos);
  EXPECT_NE(message([](SimConfig& c) { c.comm.loss = 1.5; }).find("comm.loss"), std::string::npos);
  EXPECT_NE(message([](SimConfig& c) { c.comm.bandwidth = -2; }).find("comm.bandwidth"), std::string::npos);
  EXPECT_NE(message([](SimConfig& c) { c.comm.forget_after = -1; }).find("comm.forget_after"), std::string::npos);
  EXPECT_NE(message([](SimConfig& c) { c.decision_periods = {0}; }).find("robots.period"), std::string::npos);
  EXPECT_NE(message([](SimConfig& c) { c.robot_count = 3; c.decision_periods = {1, 2}; }).find("robots.period"),
            std::string::npos);
  EXPECT_EQ(message([](SimConfig& c) { c.comm.range = std::numeric_limits<double>::infinity(); }), "");
}

}  // namespace
}  // namespace dc
