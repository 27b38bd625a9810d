// Golden runs: the exact outcome of several seeded simulations, pinned so that performance work
// cannot change results unnoticed. Each case pins an FNV-1a hash of the final belief map, the
// iteration count and status, a hash of the whole trajectory (positions, headings and modes of
// every robot at every iteration, bit for bit) and the final positions as exact hex floats.
//
// Runs are capped (300 iterations on the office map) to stay fast under ASan; the state at the cap
// is pinned. Floating-point results do not depend on the build type (no -ffast-math, and the x86-64
// baseline has no FMA to contract into), so the same values hold in the release and asan presets.
//
// If a change is *meant* to alter results, re-pin with DISCOVERAGE_GOLDEN_PRINT=1 (prints the
// actual values) and say why in the commit message. DisCoverage's default weight_cutoff (1e-9,
// bounded computation) changed two cases; the "WithoutCutoff" cases keep the earlier values. The
// coverage fallback's exact centroid (integer sums, ties to the lowest cell index) moved one robot
// of "two_rooms coordinated 4" in the last coverage iterations (its belief and iterations held).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "discoverage/io/map_loader.hpp"
#include "discoverage/sim/experiment.hpp"
#include "discoverage/sim/simulation.hpp"

namespace dc {
namespace {

struct Fnv1a {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= p[i];
      h *= 0x100000001b3ULL;
    }
  }
  void real(double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    bytes(&bits, sizeof bits);
  }
};

std::filesystem::path testData() {
  const char* dir = std::getenv("DISCOVERAGE_TEST_DATA");
  return dir ? dir : "tests/data";
}

// The bundled maps sit next to the test data: <source>/tests/data -> <source>/data/maps.
std::filesystem::path bundledMap(const char* name) {
  return testData() / ".." / ".." / "data" / "maps" / name;
}

struct Golden {
  std::uint64_t belief_hash;
  std::uint64_t trajectory_hash;
  int iterations;
  RunStatus status;
  std::vector<Vec2> final_positions;
};

struct Outcome {
  std::uint64_t belief_hash = 0;
  std::uint64_t trajectory_hash = 0;
  int iterations = 0;
  RunStatus status = RunStatus::Running;
  std::vector<Vec2> final_positions;
};

// Hides the wrapped strategy's FieldDemand: the simulator then always computes complete fields.
class CompleteFields final : public Strategy {
 public:
  explicit CompleteFields(std::unique_ptr<Strategy> inner) : inner_(std::move(inner)) {}
  std::string_view name() const override { return inner_->name(); }
  std::span<const ParameterSpec> parameters() const override { return inner_->parameters(); }
  ParameterValues parameterValues() const override { return inner_->parameterValues(); }
  void decide(const TeamView& view, std::span<Decision> decisions) override {
    EXPECT_TRUE(view.field.complete);
    inner_->decide(view, decisions);
  }

 private:
  std::unique_ptr<Strategy> inner_;
};

// Passes everything through and counts the decisions made on bounded fields.
class CountBounded final : public Strategy {
 public:
  CountBounded(std::unique_ptr<Strategy> inner, int& count) : inner_(std::move(inner)), count_(count) {}
  std::string_view name() const override { return inner_->name(); }
  std::span<const ParameterSpec> parameters() const override { return inner_->parameters(); }
  ParameterValues parameterValues() const override { return inner_->parameterValues(); }
  FieldDemand fieldDemand(const GridGeometry& geometry, int robot_count) const override {
    return inner_->fieldDemand(geometry, robot_count);
  }
  bool boundedFieldSufficed() const override { return inner_->boundedFieldSufficed(); }
  void decide(const TeamView& view, std::span<Decision> decisions) override {
    if (!view.field.complete) ++count_;
    inner_->decide(view, decisions);
  }

 private:
  std::unique_ptr<Strategy> inner_;
  int& count_;
};

int g_bounded_decisions = 0;

Outcome runCase(const std::filesystem::path& map, SimConfig c, bool complete_fields = false) {
  const TruthMap truth = io::loadMap(map);
  const Result<std::vector<Vec2>> resolved = resolveStarts(truth, c);  // as the command line does
  EXPECT_TRUE(resolved.ok()) << (resolved.ok() ? "" : resolved.error().message);
  const std::vector<Vec2> starts = resolved.ok() ? resolved.value() : std::vector<Vec2>{};
  auto b = makeStrategy(c.strategy, c.strategy_parameters);
  EXPECT_TRUE(b.ok()) << (b.ok() ? "" : b.error().message);
  std::unique_ptr<Strategy> strategy = std::move(b).value();
  if (complete_fields) {
    strategy = std::make_unique<CompleteFields>(std::move(strategy));
  } else {
    strategy = std::make_unique<CountBounded>(std::move(strategy), g_bounded_decisions);
  }
  Simulation sim(truth, c, starts, std::move(strategy));
  sim.run();
  Outcome o;
  Fnv1a belief;
  const Grid<Knowledge>& k = sim.belief().knowledge();
  for (int i = 0; i < k.size(); ++i) {
    const auto v = static_cast<std::uint8_t>(k[i]);
    belief.bytes(&v, 1);
  }
  o.belief_hash = belief.h;
  Fnv1a traj;
  for (const RobotState& r : sim.trajectory()) {
    traj.real(r.position.x);
    traj.real(r.position.y);
    traj.real(r.heading);
    traj.real(r.path_length);
    const auto mode = static_cast<std::uint8_t>(r.mode);
    traj.bytes(&mode, 1);
  }
  o.trajectory_hash = traj.h;
  o.iterations = sim.iteration();
  o.status = sim.status();
  for (const RobotState& r : sim.robots()) o.final_positions.push_back(r.position);
  return o;
}

void expectGolden(const char* name, const Outcome& o, const Golden& g) {
  if (std::getenv("DISCOVERAGE_GOLDEN_PRINT")) {
    std::printf("%s: {0x%016llxULL, 0x%016llxULL, %d, RunStatus::%s, {", name,
                static_cast<unsigned long long>(o.belief_hash),
                static_cast<unsigned long long>(o.trajectory_hash), o.iterations,
                std::string(toString(o.status)).c_str());
    for (const Vec2 p : o.final_positions) std::printf("{%a, %a}, ", p.x, p.y);
    std::printf("}}\n");
  }
  EXPECT_EQ(o.belief_hash, g.belief_hash) << name;
  EXPECT_EQ(o.trajectory_hash, g.trajectory_hash) << name;
  EXPECT_EQ(o.iterations, g.iterations) << name;
  EXPECT_EQ(o.status, g.status) << name;
  ASSERT_EQ(o.final_positions.size(), g.final_positions.size()) << name;
  for (std::size_t r = 0; r < g.final_positions.size(); ++r) {
    EXPECT_EQ(o.final_positions[r].x, g.final_positions[r].x) << name << " robot " << r;
    EXPECT_EQ(o.final_positions[r].y, g.final_positions[r].y) << name << " robot " << r;
  }
}

SimConfig officeConfig(const char* strategy, int robots) {
  SimConfig c;  // data/scenarios/office.yaml
  c.strategy = strategy;
  c.sensor_range = 2.0;
  c.speed = 0.1;
  c.seed = 1;
  c.max_iterations = 300;
  if (robots == 1) {
    c.starts = {{1.0, 5.0}};
  } else {
    c.robot_count = robots;
  }
  return c;
}

TEST(Golden, OfficeDisCoverageOneRobot) {
  expectGolden("office discoverage 1",
               runCase(bundledMap("office.txt"), officeConfig("discoverage", 1)),
               {0x8ce2746b36f20f9bULL,
                0x3b7b80a8f22c0ce8ULL,
                300,
                RunStatus::MaxIterations,
                {{0x1.63f37236a636dp+2, 0x1.d0389bec5b5ebp+2}}});
}

TEST(Golden, OfficeDisCoverageThreeRobots) {
  expectGolden("office discoverage 3",
               runCase(bundledMap("office.txt"), officeConfig("discoverage", 3)),
               {0xc21fda58e8072a8dULL,
                0x0f0b908874d152ddULL,
                300,
                RunStatus::MaxIterations,
                {{0x1.2266666666667p+4, 0x1.e99999999999ap+2},
                 {0x1.1764fe3b7dfa5p+4, 0x1.8f7f10de04c8dp+1},
                 {0x1.6bffb5569112fp+2, 0x1.25f6d63439fe5p+3}}});
}

// weight_cutoff = 0: every frontier cell counts and the field is complete; these values predate the
// bounded computation and must never change with it.
TEST(Golden, OfficeDisCoverageThreeRobotsWithoutCutoff) {
  SimConfig c = officeConfig("discoverage", 3);
  c.strategy_parameters = {{"weight_cutoff", 0.0}};
  expectGolden("office discoverage 3 no cutoff", runCase(bundledMap("office.txt"), c),
               {0xc21fda58e8072a8dULL,
                0x450057bfb7cd9193ULL,
                300,
                RunStatus::MaxIterations,
                {{0x1.2266666666667p+4, 0x1.e99999999999ap+2},
                 {0x1.1769f8dd142a1p+4, 0x1.8f94a6c24d785p+1},
                 {0x1.6bffb5569112fp+2, 0x1.25f6d63439fe5p+3}}});
}

TEST(Golden, OfficeMinDistOneRobot) {
  expectGolden("office mindist 1", runCase(bundledMap("office.txt"), officeConfig("mindist", 1)),
               {0xf309fc7f7c413dfaULL,
                0x8b01d7fb5de65429ULL,
                300,
                RunStatus::MaxIterations,
                {{0x1.1bcba02af669dp+3, 0x1.05732702dff98p+2}}});
}

TEST(Golden, OfficeMinDistThreeRobots) {
  expectGolden("office mindist 3", runCase(bundledMap("office.txt"), officeConfig("mindist", 3)),
               {0x2353d45f1224a1d8ULL,
                0xd93ae50063c295caULL,
                300,
                RunStatus::MaxIterations,
                {{0x1.b04e9c5b89bbfp+3, 0x1.14fa697349528p+2},
                 {0x1.6cccccccd0f2bp+1, 0x1.233332fded1b5p+2},
                 {0x1.c4b5dacfbfca5p+2, 0x1.61ef1da9bd7c8p+2}}});
}

// Unicycle with heading and position noise, inflated obstacles, run to completion plus coverage.
SimConfig twoRoomsUnicycleConfig() {
  SimConfig c;
  c.strategy = "discoverage";
  c.sensor_range = 0.4;
  c.speed = 0.1;
  c.robot_radius = 0.05;
  c.dynamics = DynamicsKind::Unicycle;
  c.unicycle.heading_noise = 0.05;
  c.unicycle.position_noise = 0.005;
  c.seed = 7;
  c.starts = {{0.55, 0.25}, {2.55, 0.95}};
  c.max_iterations = 3000;
  c.coverage_iterations = 20;
  return c;
}

TEST(Golden, TwoRoomsUnicycleWithNoise) {
  const SimConfig c = twoRoomsUnicycleConfig();
  expectGolden("two_rooms unicycle", runCase(testData() / "maps" / "two_rooms.txt", c),
               {0xff521222ecb716dcULL,
                0xa13d75801b6e296cULL,
                132,
                RunStatus::Complete,
                {{0x1.1614beb369f44p+0, 0x1.5da2474a284bbp-1},
                 {0x1.352d79b9b91a3p+1, 0x1.169ccf623c592p-1}}});
}

TEST(Golden, TwoRoomsUnicycleWithNoiseWithoutCutoff) {
  SimConfig c = twoRoomsUnicycleConfig();
  c.strategy_parameters = {{"weight_cutoff", 0.0}};
  expectGolden("two_rooms unicycle no cutoff", runCase(testData() / "maps" / "two_rooms.txt", c),
               {0xff521222ecb716dcULL,
                0x4896de11788a15c0ULL,
                125,
                RunStatus::Complete,
                {{0x1.124581898fb5ap+0, 0x1.52b10f61d9722p-1},
                 {0x1.35653a788215bp+1, 0x1.12c8b7e7814d5p-1}}});
}

// The coordinated baseline and MinDist with many robots on the small map, run to completion.
TEST(Golden, TwoRoomsCoordinatedAndMinDistFourRobots) {
  for (const char* strategy : {"coordinated", "mindist"}) {
    SimConfig c;
    c.strategy = strategy;
    c.sensor_range = 0.4;
    c.speed = 0.1;
    c.robot_count = 4;
    c.seed = 3;
    c.max_iterations = 3000;
    c.coverage_iterations = 10;
    const Outcome o = runCase(testData() / "maps" / "two_rooms.txt", c);
    if (std::string(strategy) == "coordinated") {
      expectGolden("two_rooms coordinated 4", o,
                   {0xff521222ecb716dcULL,
                    0xe787c92364b7e3a5ULL,
                    30,
                    RunStatus::Complete,
                    {{0x1.399999999999ap+1, 0x1.199999999999ap-1},
                     {0x1.ccccccccccccdp-2, 0x1.4cccccccccccdp-1},
                     {0x1.1be34c93b0dd1p+0, 0x1.01d6e392b8cf5p-2},
                     {0x1.7333333333334p+0, 0x1.8p-1}}});
    } else {
      expectGolden("two_rooms mindist 4", o,
                   {0xff521222ecb716dcULL,
                    0xafbbd3de67c43609ULL,
                    34,
                    RunStatus::Complete,
                    {{0x1.399999999999ap+1, 0x1.199999999999ap-1},
                     {0x1.0deb850fbe2b8p-1, 0x1.21ba13b06f4c4p-2},
                     {0x1.199999999999ap-1, 0x1.b333333333334p-1},
                     {0x1.7333333333334p+0, 0x1.4cccccccccccdp-1}}});
    }
  }
}

// The simulator keeps its traversable/blocking masks incrementally; they must always equal the
// belief's traversable cells plus the robots' own cells (and the inverse).
TEST(Golden, IncrementalMasksEqualAFullRecompute) {
  const TruthMap truth = io::loadMap(testData() / "maps" / "two_rooms.txt");
  for (const double radius : {0.0, 0.05, 0.12}) {
    SimConfig c;
    c.sensor_range = 0.5;
    c.robot_radius = radius;
    c.max_iterations = 400;
    c.coverage_iterations = 5;
    const std::vector<Vec2> starts{{0.45, 0.45}, {2.55, 0.65}};
    ASSERT_TRUE(checkStarts(truth, starts, radius).ok());
    Simulation sim(truth, c, starts, makeStrategy("discoverage", {}).value());
    int steps = 0;
    do {
      const TeamView view = sim.currentView();
      Grid<std::uint8_t> want = sim.belief().traversable();
      for (const RobotState& r : sim.robots()) want.at(truth.geometry.cellAt(r.position)) = 1;
      for (int i = 0; i < want.size(); ++i) {
        ASSERT_EQ(view.traversable[i], want[i])
            << "radius " << radius << " step " << steps << " cell " << i;
        ASSERT_EQ(view.blocking[i], want[i] ? 0 : 1) << "radius " << radius << " step " << steps;
      }
      ++steps;
    } while (sim.step());
    EXPECT_GT(steps, 5);
  }
}

TEST(Golden, WrapAngleFastPathsMatchFmod) {
  const double two_pi = 2.0 * std::numbers::pi;
  auto reference = [&](double a) {
    a = std::fmod(a + std::numbers::pi, two_pi);
    if (a < 0.0) a += two_pi;
    return a - std::numbers::pi;
  };
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  std::vector<double> xs{0.0,
                         -0.0,
                         std::numbers::pi,
                         -std::numbers::pi,
                         two_pi,
                         -two_pi,
                         3 * std::numbers::pi,
                         -3 * std::numbers::pi,
                         std::nextafter(std::numbers::pi, 0.0),
                         1e-300,
                         -1e-300};
  for (int i = 0; i < 100000; ++i) xs.push_back(u(rng));
  for (const double x : xs) {
    const double got = wrapAngle(x), want = reference(x);
    ASSERT_EQ(std::memcmp(&got, &want, sizeof got), 0) << std::hexfloat << x;
  }
}

// Bounded computation is exact given the strategy's tunables: whole runs (exploration, the
// fallback once frontiers run out, noise) are the same bit for bit with complete fields.
TEST(Golden, BoundedFieldsChangeNoRun) {
  for (const char* strategy : {"discoverage", "mindist", "discoverage-endgame"}) {
    SimConfig c;
    c.strategy = strategy;
    c.sensor_range = 0.4;
    c.speed = 0.1;
    c.robot_count = 3;
    c.seed = 5;
    c.dynamics = DynamicsKind::Unicycle;
    c.unicycle.heading_noise = 0.05;
    c.max_iterations = 3000;
    c.coverage_iterations = 15;
    const auto map = testData() / "maps" / "two_rooms.txt";
    g_bounded_decisions = 0;
    const Outcome bounded = runCase(map, c);
    const Outcome complete = runCase(map, c, true);
    // The comparison must cover bounded fields; DisCoverage's bound spans this small map.
    if (std::string(strategy) == "mindist") {
      EXPECT_GT(g_bounded_decisions, 20);
    }
    EXPECT_EQ(bounded.status, RunStatus::Complete) << strategy;
    EXPECT_EQ(bounded.trajectory_hash, complete.trajectory_hash) << strategy;
    EXPECT_EQ(bounded.belief_hash, complete.belief_hash) << strategy;
    EXPECT_EQ(bounded.iterations, complete.iterations) << strategy;
  }
  // A short sensing range keeps sigma small, so DisCoverage's fields are bounded on the office map.
  SimConfig office = officeConfig("discoverage", 2);
  office.sensor_range = 0.6;
  g_bounded_decisions = 0;
  EXPECT_EQ(runCase(bundledMap("office.txt"), office).trajectory_hash,
            runCase(bundledMap("office.txt"), office, true).trajectory_hash);
  EXPECT_GT(g_bounded_decisions, 20);
  // The variant judging the whole frontier decides on a bounded field only when that field
  // settles its rules, and asks for the complete one otherwise: the run is the same.
  SimConfig whole = officeConfig("discoverage-endgame", 1);
  whole.strategy_parameters = {{"whole_frontier", 1.0}};
  whole.sensor_range = 0.6;
  whole.max_iterations = 3000;
  g_bounded_decisions = 0;
  const Outcome on_bounded = runCase(bundledMap("office.txt"), whole);
  const Outcome on_complete = runCase(bundledMap("office.txt"), whole, true);
  EXPECT_EQ(on_bounded.trajectory_hash, on_complete.trajectory_hash);
  EXPECT_EQ(on_bounded.iterations, on_complete.iterations);
  EXPECT_GT(g_bounded_decisions, 20);
}

}  // namespace
}  // namespace dc

namespace dc {
namespace {

// Limited communication without limits (infinite range, no latency, no loss, unlimited
// bandwidth): every robot's own map changes in the shared map's order, so the pinned runs repeat
// bit for bit, the unicycle noise included (message loss draws from its own generator).
TEST(Golden, LimitedCommunicationWithoutLimitsRepeatsTheRuns) {
  std::vector<std::pair<std::filesystem::path, SimConfig>> cases = {
      {bundledMap("office.txt"), officeConfig("discoverage", 3)},
      {bundledMap("office.txt"), officeConfig("mindist", 3)},
      {testData() / "maps" / "two_rooms.txt", twoRoomsUnicycleConfig()}};
  SimConfig coordinated;
  coordinated.strategy = "coordinated";
  coordinated.sensor_range = 0.4;
  coordinated.robot_count = 4;
  coordinated.seed = 3;
  coordinated.coverage_iterations = 10;
  cases.emplace_back(testData() / "maps" / "two_rooms.txt", coordinated);
  for (auto& [map, c] : cases) {
    const Outcome ideal = runCase(map, c);
    c.comm.model = CommModel::Limited;
    const Outcome limited = runCase(map, c);
    EXPECT_EQ(limited.belief_hash, ideal.belief_hash) << c.strategy;
    EXPECT_EQ(limited.trajectory_hash, ideal.trajectory_hash) << c.strategy;
    EXPECT_EQ(limited.iterations, ideal.iterations) << c.strategy;
    EXPECT_EQ(limited.status, ideal.status) << c.strategy;
  }
}

}  // namespace
}  // namespace dc
