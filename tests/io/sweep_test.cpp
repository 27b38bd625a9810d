#include "discoverage/io/sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "discoverage/io/errors.hpp"

namespace dc::io {
namespace {

std::string errorOf(std::string_view yaml) {
  try {
    parseSweep(yaml, "sweep.yaml", "/base");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Sweep, ParsesEveryKeyAndExpandsVariants) {
  const Sweep s = parseSweep(R"(
maps:
  - maps/office.txt
  - {file: /abs/two_rooms.txt, name: rooms}
strategies:
  - mindist
  - {name: discoverage, theta: [0.3, 0.5], sigma: [auto, 1.5]}
team_sizes: [1, 4]
ranges: 1.5
speeds: [0.05, 0.1]
starts: 20
seed: 9
robots:
  radius: 0.035
  dynamics: unicycle
  unicycle: {turn_rate: 0.3, heading_noise: 0.01}
geodesic: any-angle
limits: {max_iterations: 500, stall_iterations: 50, coverage_iterations: 3}
)",
                             "sweep.yaml", "/base");
  EXPECT_EQ(s.spec.maps, (std::vector<std::string>{"office", "rooms"}));
  EXPECT_EQ(s.map_paths[0], std::filesystem::path("/base/maps/office.txt"));
  EXPECT_EQ(s.map_paths[1], std::filesystem::path("/abs/two_rooms.txt"));
  ASSERT_EQ(s.spec.strategies.size(), 5u);
  EXPECT_EQ(s.spec.strategies[0].label, "mindist");
  EXPECT_EQ(s.spec.strategies[1].label, "discoverage(theta=0.3,sigma=auto)");
  EXPECT_EQ(s.spec.strategies[2].label, "discoverage(theta=0.3,sigma=1.5)");
  EXPECT_EQ(s.spec.strategies[3].label, "discoverage(theta=0.5,sigma=auto)");
  EXPECT_EQ(s.spec.strategies[4].label, "discoverage(theta=0.5,sigma=1.5)");
  EXPECT_EQ(s.spec.strategies[2].parameters, (ParameterOverrides{{"theta", 0.3}, {"sigma", 1.5}}));
  EXPECT_EQ(s.spec.strategies[1].parameters[1].second, 0.0);  // auto
  EXPECT_EQ(s.spec.team_sizes, (std::vector<int>{1, 4}));
  EXPECT_EQ(s.spec.ranges, (std::vector<double>{1.5}));
  EXPECT_EQ(s.spec.speeds, (std::vector<double>{0.05, 0.1}));
  EXPECT_EQ(s.spec.starts, 20);
  EXPECT_EQ(s.spec.seed, 9u);
  EXPECT_EQ(s.spec.base.robot_radius, 0.035);
  EXPECT_EQ(s.spec.base.dynamics, DynamicsKind::Unicycle);
  EXPECT_EQ(s.spec.base.unicycle.turn_rate, 0.3);
  EXPECT_EQ(s.spec.base.unicycle.heading_noise, 0.01);
  EXPECT_EQ(s.spec.base.distance_mode, DistanceMode::AnyAngle);
  EXPECT_EQ(s.spec.base.max_iterations, 500);
  EXPECT_EQ(s.spec.base.stall_iterations, 50);
  EXPECT_EQ(s.spec.base.coverage_iterations, 3);
  EXPECT_EQ(sweepSize(s.spec), 2u * 5 * 2 * 1 * 2 * 20);
}

TEST(Sweep, DefaultsAndDerivedMapNames) {
  const Sweep s =
      parseSweep("maps: [a/two_rooms.txt]\nstrategies: [mindist]\nteam_sizes: 3\n", "s", "/b");
  EXPECT_EQ(s.spec.maps, std::vector<std::string>{"two-rooms"});  // '_' is the id separator
  EXPECT_EQ(s.spec.team_sizes, std::vector<int>{3});
  EXPECT_EQ(s.spec.ranges, std::vector<double>{2.0});
  EXPECT_EQ(s.spec.speeds, std::vector<double>{0.1});
  EXPECT_EQ(s.spec.starts, 1);
  EXPECT_EQ(s.spec.seed, 1u);
}

TEST(Sweep, ErrorsNameFileLineAndKey) {
  const std::string base = "maps: [m.txt]\nstrategies: [mindist]\nteam_sizes: [1]\n";
  EXPECT_EQ(errorOf(base + "speed: 0.1\n"),
            "sweep.yaml:4: speed: unknown key (expected one of: maps, strategies, "
            "team_sizes, ranges, speeds, starts, seed, robots, geodesic, limits, comm); did you mean "
            "'speeds'?");
  EXPECT_EQ(errorOf(base + "ranges: [1, -2]\n"), "sweep.yaml:4: ranges: must be > 0");
  EXPECT_EQ(errorOf(base + "ranges: [1, 1]\n"), "sweep.yaml:4: ranges: value listed twice");
  EXPECT_EQ(errorOf(base + "ranges: [1, 0.3]\nspeeds: [0.5]\n"),
            "sweep.yaml:5: speeds: speed 0.5 m per iteration exceeds the sensing range 0.3 m: a robot would "
            "pass cells it never senses");
  EXPECT_EQ(errorOf(base + "starts: 0\n"), "sweep.yaml:4: starts: must be between 1 and 1000000");
  EXPECT_EQ(errorOf(base + "starts: many\n"), "sweep.yaml:4: starts: expected a whole number");
  EXPECT_EQ(errorOf(base + "limits: {max_iters: 3}\n"),
            "sweep.yaml:4: limits.max_iters: unknown key (expected one of: max_iterations, "
            "stall_iterations, "
            "coverage_iterations)");
  EXPECT_EQ(errorOf(base + "robots: {dynamics: car}\n"),
            "sweep.yaml:4: robots.dynamics: expected integrator or unicycle, got 'car'");
  EXPECT_EQ(errorOf(base + "robots: {range: 2}\n"),
            "sweep.yaml:4: robots.range: unknown key (expected one of: dynamics, radius, unicycle)");
  EXPECT_EQ(errorOf(base + "robot_radius: 0.1\n"),
            "sweep.yaml:4: robot_radius: moved under robots: (robots: {radius: ...}), as in scenario files");
  EXPECT_EQ(errorOf(base + "? [a]\n: 1\n"), "sweep.yaml:4: key: keys must be plain names");
  EXPECT_EQ(errorOf("maps: [m.txt]\nstrategies:\n  - name: mindist\n    ? [a]\n    : 1\nteam_sizes: [1]\n"),
            "sweep.yaml:4: strategies: keys must be plain names");
  EXPECT_EQ(errorOf("maps: [m.txt]\nstrategies: [mindist]\nteam_sizes: [1, 0]\n"),
            "sweep.yaml:3: team_sizes: must be between 1 and 100000");
  EXPECT_EQ(errorOf("maps: [m.txt]\nteam_sizes: [1]\n"),
            "sweep.yaml: strategies: missing (required)");
  EXPECT_NE(
      errorOf("maps: [m.txt]\nstrategies:\n  - {name: discoverage, thetta: 1}\nteam_sizes: [1]\n")
          .find("sweep.yaml:3: strategies.thetta: "),
      std::string::npos);
  EXPECT_NE(errorOf("maps: [m.txt]\nstrategies:\n  - {name: discoverage, theta: [0.3, "
                    "-1]}\nteam_sizes: [1]\n")
                .find("sweep.yaml:3: strategies.theta: "),
            std::string::npos);
  EXPECT_NE(errorOf("maps: [m.txt]\nstrategies: [wander]\nteam_sizes: [1]\n")
                .find("sweep.yaml:2: strategies.name: "),
            std::string::npos);
  EXPECT_EQ(errorOf("maps: [m.txt]\nstrategies: [mindist, mindist]\nteam_sizes: [1]\n"),
            "sweep.yaml:2: strategies: variant 'mindist' is listed twice");
  EXPECT_EQ(errorOf("maps: [a/m.txt, b/m.txt]\nstrategies: [mindist]\nteam_sizes: [1]\n"),
            "sweep.yaml:1: maps: two maps are named 'm'; give one a different name:");
  EXPECT_EQ(
      errorOf("maps:\n  - {file: m.txt, name: my_map}\nstrategies: [mindist]\nteam_sizes: [1]\n"),
      "sweep.yaml:2: maps.name: use letters, digits, '.' and '-' only");
  EXPECT_EQ(errorOf("maps: []\nstrategies: [mindist]\nteam_sizes: [1]\n"),
            "sweep.yaml:1: maps: expected a non-empty list of map files");
  EXPECT_NE(errorOf("maps: [m.txt\n").find("sweep.yaml:"), std::string::npos);  // YAML syntax
  EXPECT_EQ(errorOf(base + "starts: 1000000\nranges: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]\n"),
            "sweep.yaml: the sweep has more than 10000000 runs");
}

TEST(Sweep, CommunicationRangeLossAndLatencyAreAxes) {
  const Sweep s = parseSweep(R"(
maps: [m.txt]
strategies: [mindist, discoverage]
team_sizes: 3
comm: {model: limited, range: [inf, 5, 2.5], loss: [0, 0.3], latency: 2, line_of_sight: true}
)",
                             "sweep.yaml", "/base");
  EXPECT_EQ(s.spec.base.comm.model, CommModel::Limited);
  EXPECT_TRUE(s.spec.base.comm.line_of_sight);
  ASSERT_EQ(s.spec.comm_ranges.size(), 3u);
  EXPECT_TRUE(std::isinf(s.spec.comm_ranges[0]));
  EXPECT_EQ(s.spec.comm_ranges[1], 5.0);
  EXPECT_EQ(s.spec.comm_ranges[2], 2.5);
  EXPECT_EQ(s.spec.comm_losses, (std::vector<double>{0.0, 0.3}));
  EXPECT_EQ(s.spec.comm_latencies, (std::vector<int>{2}));
  const std::vector<RunSpec> runs = expandSweep(s.spec);
  ASSERT_EQ(runs.size(), 2u * 3 * 2);
  EXPECT_EQ(runs[0].id, "m_n3_s0_mindist_r2_v0.1_cinf_l0_d2");
  EXPECT_EQ(runs[1].id, "m_n3_s0_mindist_r2_v0.1_cinf_l0.3_d2");  // loss inside range
  EXPECT_EQ(runs[2].id, "m_n3_s0_mindist_r2_v0.1_c5_l0_d2");
  const SimConfig c = runConfig(s.spec, runs[3]);
  EXPECT_EQ(c.comm.range, 5.0);
  EXPECT_EQ(c.comm.loss, 0.3);
  EXPECT_EQ(c.comm.latency, 2);
  EXPECT_TRUE(c.comm.line_of_sight);

  // Without a comm section the ids and the run count are those of a sweep before the axes.
  const Sweep plain = parseSweep("maps: [m.txt]\nstrategies: [mindist]\nteam_sizes: 1\n", "s", "/");
  ASSERT_EQ(expandSweep(plain.spec).size(), 1u);
  EXPECT_EQ(expandSweep(plain.spec)[0].id, "m_n1_s0_mindist_r2_v0.1");
}

TEST(Sweep, CommunicationAxisErrorsNameTheKey) {
  const std::string base = "maps: [m.txt]\nstrategies: [mindist]\nteam_sizes: [1]\n";
  const std::pair<const char*, const char*> cases[] = {
      {"{model: limited, range: [5, -1]}", "comm.range: must be >= 0 m or inf"},
      {"{model: limited, loss: [0, 1.5]}", "comm.loss: must be a probability from 0 to 1"},
      {"{model: limited, latency: [-1]}", "comm.latency: must be between 0 and 1000000000"},
      {"{model: limited, range: [5, 5]}", "comm.range: value listed twice"},
      {"{range: [5, 10]}",
       "comm.range: is read under model: limited only; add model: limited to the comm section"},
      {"{model: limited, relay: [true]}", "comm.relay: expected true or false"},
  };
  for (const auto& [comm, message] : cases)
    EXPECT_EQ(errorOf(base + "comm: " + comm + "\n"), std::string("sweep.yaml:4: ") + message);
  EXPECT_EQ(errorOf(base + "comm: {model: limited, rnage: [5]}\n").rfind("sweep.yaml:4: comm.rnage: unknown key", 0),
            0u);
}

}  // namespace
}  // namespace dc::io
