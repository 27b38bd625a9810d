#include "discoverage/io/scenario.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "discoverage/io/errors.hpp"
#include "discoverage/io/run_options.hpp"

namespace dc::io {
namespace {

std::string errorOf(std::string_view yaml) {
  try {
    parseScenario(yaml, "test.yaml", "/base");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, ParsesEverySection) {
  const Scenario s = parseScenario(R"(
map: maps/office.txt
robots:
  starts: [[1.0, 2.0], [3.0, 4.0, 0.5]]
  dynamics: unicycle
  range: 1.5
  speed: 0.05
  radius: 0.035
  unicycle: {turn_rate: 0.3, heading_noise: 0.01}
strategy:
  name: discoverage
  theta: 0.4
  sigma: auto
geodesic: any-angle
min_frontier_size: 0.25
seed: 42
limits: {max_iterations: 100, stall_iterations: 50, coverage_iterations: 7}
output: {dir: out/x}
)",
                                   "test.yaml", "/base");
  EXPECT_EQ(s.map_path, std::filesystem::path("/base/maps/office.txt"));
  ASSERT_EQ(s.config.starts.size(), 2u);
  EXPECT_EQ(s.config.starts[1], (Vec2{3.0, 4.0}));
  ASSERT_EQ(s.config.start_headings.size(), 2u);
  EXPECT_DOUBLE_EQ(s.config.start_headings[1], 0.5);
  EXPECT_EQ(s.config.dynamics, DynamicsKind::Unicycle);
  EXPECT_DOUBLE_EQ(s.config.sensor_range, 1.5);
  EXPECT_DOUBLE_EQ(s.config.speed, 0.05);
  EXPECT_DOUBLE_EQ(s.config.robot_radius, 0.035);
  EXPECT_DOUBLE_EQ(s.config.unicycle.turn_rate, 0.3);
  EXPECT_DOUBLE_EQ(s.config.unicycle.heading_noise, 0.01);
  EXPECT_EQ(s.config.strategy, "discoverage");
  ASSERT_EQ(s.config.strategy_parameters.size(), 2u);
  EXPECT_EQ(s.config.strategy_parameters[1].first, "sigma");
  EXPECT_DOUBLE_EQ(s.config.strategy_parameters[1].second, 0.0);
  EXPECT_EQ(s.config.distance_mode, DistanceMode::AnyAngle);
  EXPECT_DOUBLE_EQ(s.config.min_frontier_size, 0.25);
  EXPECT_EQ(s.config.seed, 42u);
  EXPECT_EQ(s.config.max_iterations, 100);
  EXPECT_EQ(s.config.stall_iterations, 50);
  EXPECT_EQ(s.config.coverage_iterations, 7);
  EXPECT_EQ(*s.output_dir, std::filesystem::path("out/x"));
}

TEST(Scenario, UnknownKeysAreErrorsNamingKeyAndLine) {
  const std::string e = errorOf("map: a.txt\nrobots:\n  count: 2\n  rnage: 3\n");
  EXPECT_NE(e.find("test.yaml:4"), std::string::npos) << e;
  EXPECT_NE(e.find("robots.rnage"), std::string::npos) << e;
  EXPECT_NE(errorOf("mapp: a.txt\n").find("mapp"), std::string::npos);
  EXPECT_NE(errorOf("strategy: {name: discoverage, thetta: 1}\n").find("thetta"), std::string::npos);
}

TEST(Scenario, BadValuesAreErrorsNamingTheKey) {
  EXPECT_NE(errorOf("robots: {range: -1}\n").find("robots.range"), std::string::npos);
  EXPECT_NE(errorOf("robots: {speed: fast}\n").find("robots.speed: expected a number"), std::string::npos);
  EXPECT_NE(errorOf("robots: {count: 0}\n").find("at least one robot"), std::string::npos);
  EXPECT_NE(errorOf("robots: {dynamics: tank}\n").find("robots.dynamics"), std::string::npos);
  EXPECT_NE(errorOf("robots: {starts: [[1, 2, 3, 4]]}\n").find("robots.starts"), std::string::npos);
  EXPECT_NE(errorOf("strategy: wander\n").find("unknown strategy"), std::string::npos);
  EXPECT_NE(errorOf("strategy: {name: discoverage, theta: 9}\n").find("strategy.theta"), std::string::npos);
  EXPECT_NE(errorOf("geodesic: euclid\n").find("geodesic"), std::string::npos);
  EXPECT_NE(errorOf("limits: {max_iterations: -3}\n").find("limits.max_iterations"), std::string::npos);
  EXPECT_NE(errorOf("min_frontier_size: -0.5\n").find("min_frontier_size"), std::string::npos);
}

TEST(Scenario, YamlSyntaxErrorsCarryTheLine) {
  const std::string e = errorOf("map: a.txt\nrobots: [1, 2\n");
  EXPECT_NE(e.find("test.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
}

std::string setErrorOf(Scenario& s, std::string_view key, std::string_view value) {
  try {
    setScenarioKey(s, key, value, "--flag");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, StartListsAndSigma) {
  Scenario s;
  setScenarioKey(s, "robots.starts", startListYaml("1,2; 3.5,4,0.25"), "--start");
  ASSERT_EQ(s.config.starts.size(), 2u);
  EXPECT_EQ(s.config.starts[1], (Vec2{3.5, 4.0}));
  EXPECT_DOUBLE_EQ(s.config.start_headings[1], 0.25);
  EXPECT_EQ(s.config.robot_count, 2);
  EXPECT_EQ(setErrorOf(s, "robots.starts", startListYaml("1;2")),
            "--flag: robots.starts: expected [x, y] or [x, y, heading] numbers");
  EXPECT_EQ(setErrorOf(s, "robots.starts", startListYaml("1,x")),
            "--flag: robots.starts: expected [x, y] or [x, y, heading] numbers");
  EXPECT_EQ(s.config.starts.size(), 2u);
  EXPECT_EQ(parseSigma("auto"), 0.0);
  EXPECT_EQ(parseSigma("1.5"), 1.5);
  EXPECT_FALSE(parseSigma("-1"));
  EXPECT_FALSE(parseSigma("abc"));
}

// The named options of `discoverage run` and of Python are keys the scenario reader knows: a bad
// value is refused for what it is, never as an unknown key.
TEST(RunOptions, EveryOptionIsAScenarioKeyWithItsOwnFlagAndKeyword) {
  std::vector<std::string> flags, keywords;
  for (const RunOption& o : runOptions()) {
    Scenario s;
    const std::string e = setErrorOf(s, o.key, "{not: [a, value]}");
    EXPECT_NE(e, "") << o.key;
    EXPECT_EQ(e.find("unknown key"), std::string::npos) << e;
    EXPECT_NE(e.find(o.key), std::string::npos) << e;
    EXPECT_EQ(o.flag.substr(0, 2), "--");
    flags.emplace_back(o.flag);
    keywords.push_back(keywordOf(o));
  }
  std::sort(flags.begin(), flags.end());
  std::sort(keywords.begin(), keywords.end());
  EXPECT_EQ(std::adjacent_find(flags.begin(), flags.end()), flags.end());
  EXPECT_EQ(std::adjacent_find(keywords.begin(), keywords.end()), keywords.end());
  EXPECT_EQ(keywordOf(RunOption{"--robot-radius", "", "", ""}), "robot_radius");
  EXPECT_EQ(keywordOf(RunOption{"--seed", "", "", ""}), "seed");
}

TEST(Scenario, KeysSetOneByOneReadAsInAFile) {
  Scenario s = parseScenario("map: a.txt\nrobots: {starts: [[1, 2]]}\nstrategy: {name: discoverage, theta: 0.3}\n",
                             "test.yaml", "/base");
  setScenarioKey(s, "robots.range", "3.5", "--range");
  setScenarioKey(s, "robots.unicycle.turn_rate", "0.8", "--set");
  setScenarioKey(s, "strategy.sigma", "auto", "--sigma");
  setScenarioKey(s, "limits.max_iterations", "77", "--set");
  setScenarioKey(s, "geodesic", "any-angle", "--geodesic");
  setScenarioKey(s, "seed", "18446744073709551615", "--seed");
  setScenarioKey(s, "min_frontier_size", "0.5", "--set");
  EXPECT_DOUBLE_EQ(s.config.min_frontier_size, 0.5);
  EXPECT_DOUBLE_EQ(s.config.sensor_range, 3.5);
  EXPECT_DOUBLE_EQ(s.config.unicycle.turn_rate, 0.8);
  EXPECT_EQ(s.config.strategy_parameters, (ParameterOverrides{{"theta", 0.3}, {"sigma", 0.0}}));
  EXPECT_EQ(s.config.max_iterations, 77);
  EXPECT_EQ(s.config.distance_mode, DistanceMode::AnyAngle);
  EXPECT_EQ(s.config.seed, 18446744073709551615ull);
  // A tunable given again replaces its value; a different strategy drops the old tunables.
  setScenarioKey(s, "strategy.theta", "0.6", "--theta");
  EXPECT_EQ(s.config.strategy_parameters, (ParameterOverrides{{"theta", 0.6}, {"sigma", 0.0}}));
  setScenarioKey(s, "strategy", "mindist", "--strategy");
  EXPECT_EQ(s.config.strategy, "mindist");
  EXPECT_TRUE(s.config.strategy_parameters.empty());
  // A count alone asks for random starts.
  setScenarioKey(s, "robots.count", "3", "--robots");
  EXPECT_TRUE(s.config.starts.empty());
  EXPECT_EQ(s.config.robot_count, 3);
  setScenarioKey(s, "map", "m.txt", "--set", "/here");
  EXPECT_EQ(s.map_path, std::filesystem::path("/here/m.txt"));
}

TEST(Scenario, KeySetErrorsNameTheSourceAndTheKeyWithoutALine) {
  Scenario s;
  EXPECT_EQ(setErrorOf(s, "robots.range", "0"), "--flag: robots.range: must be > 0");
  EXPECT_EQ(setErrorOf(s, "robots.range", "fast"), "--flag: robots.range: expected a number");
  EXPECT_EQ(setErrorOf(s, "robots.count", "0"), "--flag: robots.count: need at least one robot");
  EXPECT_EQ(setErrorOf(s, "seed", "-1"), "--flag: seed: expected a whole number from 0 to 18446744073709551615");
  EXPECT_EQ(setErrorOf(s, "seed", "18446744073709551616"),
            "--flag: seed: expected a whole number from 0 to 18446744073709551615");
  EXPECT_EQ(setErrorOf(s, "robots.dynamics", "car"), "--flag: robots.dynamics: expected integrator or unicycle, got 'car'");
  EXPECT_EQ(setErrorOf(s, "robots.dynamics", "unicyle"),
            "--flag: robots.dynamics: expected integrator or unicycle, got 'unicyle'; did you mean 'unicycle'?");
  EXPECT_EQ(setErrorOf(s, "geodesic", "anyangle"),
            "--flag: geodesic: expected octile or any-angle, got 'anyangle'; did you mean 'any-angle'?");
  EXPECT_EQ(setErrorOf(s, "robots.rnage", "1"),
            "--flag: robots.rnage: unknown key (expected one of: count, starts, dynamics, range, speed, radius, unicycle, period, random_phase); "
            "did you mean 'range'?");
  EXPECT_NE(setErrorOf(s, "strategy.thetta", "1").find("--flag: strategy.thetta: "), std::string::npos);
  EXPECT_NE(setErrorOf(s, "strategy", "wander").find("unknown strategy"), std::string::npos);
  EXPECT_EQ(setErrorOf(s, "robots..range", "1"), "--flag: 'robots..range' is not a key (e.g. robots.range)");
  EXPECT_EQ(setErrorOf(s, "seed", ""), "--flag: seed: missing value");
  EXPECT_NE(setErrorOf(s, "seed", "[1").find("--flag: seed: '[1' is not a value"), std::string::npos);
  // Nothing was changed by the failed calls.
  EXPECT_EQ(formatScenario(s), formatScenario(Scenario{}));
}

TEST(Scenario, TheZeroWordOfATunableStandsForZero) {
  Scenario s;
  setScenarioKey(s, "strategy", "coordinated", "--strategy");
  setScenarioKey(s, "strategy.utility_range", "auto", "--set");
  EXPECT_EQ(s.config.strategy_parameters, (ParameterOverrides{{"utility_range", 0.0}}));
  EXPECT_EQ(setErrorOf(s, "strategy.beta", "auto"), "--flag: strategy.beta: expected a number");
  EXPECT_EQ(setErrorOf(s, "strategy.utility_range", "far"), "--flag: strategy.utility_range: expected a number [m] or auto");
}

TEST(Scenario, NonScalarKeysAreErrors) {
  EXPECT_EQ(errorOf("? [a]\n: 1\n"), "test.yaml:1: key: keys must be plain names");
  EXPECT_EQ(errorOf("robots:\n  ? [a]\n  : 1\n"), "test.yaml:2: robots: keys must be plain names");
  EXPECT_EQ(errorOf("strategy:\n  name: discoverage\n  ? {a: 1}\n  : 2\n"),
            "test.yaml:3: strategy: keys must be plain names");
  EXPECT_EQ(errorOf("- 1\n- 2\n"), "test.yaml:1: scenario: expected a mapping of keys");
}

TEST(Scenario, FormattedScenarioReadsBackBitForBit) {
  Scenario s;
  s.map_path = "/maps/lab/lab.yaml";
  s.config.starts = {{0.1, 1.0 / 3.0}, {2.5, 1e-7}};
  s.config.start_headings = {0.3, -2.0};
  s.config.robot_count = 2;
  s.config.dynamics = DynamicsKind::Unicycle;
  s.config.unicycle.turn_rate = 0.7;
  s.config.unicycle.position_noise = 0.001;
  s.config.sensor_range = 2.0 / 3.0;
  s.config.speed = 0.05;
  s.config.robot_radius = 0.035;
  s.config.strategy = "discoverage";
  s.config.strategy_parameters = {{"theta", 0.1 + 0.2}, {"sigma", 0.0}};
  s.config.distance_mode = DistanceMode::AnyAngle;
  s.config.seed = 12345678901234567ull;
  s.config.max_iterations = 500;
  s.config.stall_iterations = 40;
  s.config.coverage_iterations = 3;
  s.config.min_frontier_size = 0.1 + 0.2;
  s.output_dir = "runs/lab";
  const std::string text = formatScenario(s, "/maps");
  EXPECT_NE(text.find("map: lab/lab.yaml"), std::string::npos) << text;
  const Scenario back = parseScenario(text, "saved.yaml", "/maps");
  EXPECT_EQ(back.map_path, s.map_path);
  EXPECT_EQ(back.config.starts, s.config.starts);
  EXPECT_EQ(back.config.start_headings, s.config.start_headings);
  EXPECT_EQ(back.config.dynamics, s.config.dynamics);
  EXPECT_EQ(back.config.unicycle.turn_rate, s.config.unicycle.turn_rate);
  EXPECT_EQ(back.config.unicycle.position_noise, s.config.unicycle.position_noise);
  EXPECT_EQ(back.config.sensor_range, s.config.sensor_range);
  EXPECT_EQ(back.config.speed, s.config.speed);
  EXPECT_EQ(back.config.robot_radius, s.config.robot_radius);
  EXPECT_EQ(back.config.strategy_parameters, s.config.strategy_parameters);
  EXPECT_EQ(back.config.distance_mode, s.config.distance_mode);
  EXPECT_EQ(back.config.seed, s.config.seed);
  EXPECT_EQ(back.config.max_iterations, s.config.max_iterations);
  EXPECT_EQ(back.config.stall_iterations, s.config.stall_iterations);
  EXPECT_EQ(back.config.coverage_iterations, s.config.coverage_iterations);
  EXPECT_EQ(back.config.min_frontier_size, s.config.min_frontier_size);
  EXPECT_EQ(back.output_dir, s.output_dir);
  EXPECT_EQ(formatScenario(back, "/maps"), text);
  // Random starts are written as a count.
  Scenario random;
  random.config.robot_count = 4;
  EXPECT_EQ(parseScenario(formatScenario(random), "r.yaml", "/").config.robot_count, 4);
  // At its default 0 min_frontier_size is left out: older scenarios and summaries stay the same.
  EXPECT_EQ(formatScenario(random).find("min_frontier_size"), std::string::npos);
}

// Found by fuzz_scenario: a carriage return in a plain scalar was written as it stood and read
// back as a line break, so the written file named another map.
TEST(Scenario, StringsWithControlCharactersOrOuterBlanksReadBack) {
  for (const std::string name :
       {"/maps/a.yaml\r", "/maps/tab\there.yaml", "/maps/b.yaml ", "/maps/new\nline.yaml"}) {
    Scenario s;
    s.map_path = name;
    s.output_dir = " runs" + name;  // a relative directory with a leading blank
    const std::string text = formatScenario(s);
    const Scenario back = parseScenario(text, "saved.yaml", "/base");
    EXPECT_EQ(back.map_path, s.map_path) << text;
    EXPECT_EQ(back.output_dir, s.output_dir) << text;
    EXPECT_EQ(formatScenario(back), text);
  }
}

}  // namespace
}  // namespace dc::io

namespace dc::io {
namespace {

TEST(Scenario, CommunicationAndDecisionPeriods) {
  const Scenario s = parseScenario(
      "robots: {count: 2, period: [1, 3], random_phase: true}\n"
      "comm: {model: limited, range: 4.5, line_of_sight: true, relay: true, latency: 2, loss: 0.25, bandwidth: 40}\n",
      "c.yaml", "/base");
  const CommConfig& m = s.config.comm;
  EXPECT_EQ(m.model, CommModel::Limited);
  EXPECT_EQ(m.range, 4.5);
  EXPECT_TRUE(m.line_of_sight && m.relay);
  EXPECT_EQ(m.latency, 2);
  EXPECT_EQ(m.loss, 0.25);
  EXPECT_EQ(m.bandwidth, 40);
  EXPECT_EQ(s.config.decision_periods, (std::vector<int>{1, 3}));
  EXPECT_TRUE(s.config.random_phase);
  // Read back as written, infinite range included.
  for (const double range : {4.5, std::numeric_limits<double>::infinity()}) {
    Scenario t = s;
    t.config.comm.range = range;
    const Scenario back = parseScenario(formatScenario(t, "/base"), "saved.yaml", "/base");
    EXPECT_EQ(back.config.comm, t.config.comm);
    EXPECT_EQ(back.config.decision_periods, t.config.decision_periods);
    EXPECT_EQ(back.config.random_phase, t.config.random_phase);
  }
  // Defaults write nothing new.
  EXPECT_EQ(formatScenario(Scenario{}, "/base").find("comm"), std::string::npos);
  EXPECT_EQ(formatScenario(Scenario{}, "/base").find("period"), std::string::npos);
}

TEST(Scenario, BadCommunicationSettingsNameTheKey) {
  EXPECT_EQ(errorOf("comm: {range: -1}"), "test.yaml:1: comm.range: must be >= 0 m or inf");
  EXPECT_EQ(errorOf("comm: {loss: 1.5}"), "test.yaml:1: comm.loss: must be a probability from 0 to 1");
  EXPECT_EQ(errorOf("comm: {latency: -1}"), "test.yaml:1: comm.latency: must be between 0 and 1000000000");
  EXPECT_EQ(errorOf("comm: {bandwidth: -1}"), "test.yaml:1: comm.bandwidth: must be between 0 and 1000000000");
  EXPECT_EQ(errorOf("comm: {model: radio}"), "test.yaml:1: comm.model: expected ideal or limited, got 'radio'");
  EXPECT_NE(errorOf("comm: {rnage: 1}").find("comm.rnage: unknown key"), std::string::npos);
  EXPECT_EQ(errorOf("robots: {period: 0}"), "test.yaml:1: robots.period: must be between 1 and 1000000000");
  // Owners are 16-bit robot indices (GeodesicField::owner): a larger team is refused, by name.
  EXPECT_EQ(errorOf("robots: {count: 32768}"), "test.yaml:1: robots.count: must be between 0 and 32767");
  EXPECT_NE(errorOf("robots: {count: 3, period: [1, 2]}").find("robots.period: 2 periods given for 3 robots"),
            std::string::npos);
}

}  // namespace
}  // namespace dc::io
