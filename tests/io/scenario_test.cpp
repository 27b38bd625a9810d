#include "discoverage/io/scenario.hpp"

#include <gtest/gtest.h>

#include "discoverage/io/errors.hpp"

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
}

TEST(Scenario, YamlSyntaxErrorsCarryTheLine) {
  const std::string e = errorOf("map: a.txt\nrobots: [1, 2\n");
  EXPECT_NE(e.find("test.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
}

TEST(Scenario, StartListsAndSigma) {
  SimConfig c;
  parseStartList("1,2; 3.5,4,0.25", "--start", c);
  ASSERT_EQ(c.starts.size(), 2u);
  EXPECT_EQ(c.starts[1], (Vec2{3.5, 4.0}));
  EXPECT_DOUBLE_EQ(c.start_headings[1], 0.25);
  EXPECT_EQ(c.robot_count, 2);
  EXPECT_THROW(parseStartList("1;2", "--start", c), InputError);
  EXPECT_THROW(parseStartList("1,x", "--start", c), InputError);
  EXPECT_EQ(parseSigma("auto"), 0.0);
  EXPECT_EQ(parseSigma("1.5"), 1.5);
  EXPECT_FALSE(parseSigma("-1"));
  EXPECT_FALSE(parseSigma("abc"));
}

}  // namespace
}  // namespace dc::io
