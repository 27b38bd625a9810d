#include "discoverage/io/run_output.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "discoverage/io/scenario.hpp"
#include "test_maps.hpp"

namespace dc::io {
namespace {

Simulation tinyRun(int max_iterations) {
  const TruthMap truth = test::drawTruth({"##########", "#........#", "#...##...#", "#........#", "##########"}, 0.1);
  SimConfig c;
  c.sensor_range = 0.3;
  c.speed = 0.1;
  c.max_iterations = max_iterations;
  c.strategy_parameters = {{"theta", 0.4}};
  auto b = makeStrategy("discoverage", c.strategy_parameters);
  Simulation sim(truth, c, {{0.15, 0.15}}, std::move(b).value());
  sim.run();
  return sim;
}

TEST(RunOutput, MetricsCsvHasOneRowPerIteration) {
  const Simulation sim = tinyRun(1000);
  const std::string csv = metricsCsv(sim);
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "iteration,explored_m2,explored_fraction,optimum_m2,frontier_cells,unemployed_robots,path_length_m");
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, sim.iteration() + 1);
}

TEST(RunOutput, SummaryHoldsStatusMilestonesAndResolvedConfig) {
  const Simulation sim = tinyRun(1000);
  const auto j = nlohmann::json::parse(summaryJson(sim, {"map.txt", 0.25}));
  EXPECT_EQ(j["status"], "complete");
  EXPECT_EQ(j["iterations"], sim.iteration());
  EXPECT_EQ(j["iterations_to"]["100"], iterationsTo(sim, 1.0));
  EXPECT_LE(j["iterations_to"]["50"].get<int>(), j["iterations_to"]["90"].get<int>());
  EXPECT_DOUBLE_EQ(j["explored_fraction"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["config"]["strategy"]["theta"].get<double>(), 0.4);
  EXPECT_DOUBLE_EQ(j["config"]["strategy"]["sigma"].get<double>(), 0.0);
  EXPECT_EQ(j["config"]["robots"]["starts"][0][0].get<double>(), 0.15);
  EXPECT_DOUBLE_EQ(j["wall_time_s"].get<double>(), 0.25);
}

TEST(RunOutput, SummaryIsAScenarioThatRepeatsTheRun) {
  const Simulation sim = tinyRun(1000);
  const std::string summary = summaryJson(sim, {"/maps/tiny.txt", 0.0});
  const Scenario again = parseScenario(summary, "summary.json", "/elsewhere");
  EXPECT_EQ(again.map_path, std::filesystem::path("/maps/tiny.txt"));
  EXPECT_EQ(again.config.starts, sim.config().starts);
  EXPECT_EQ(again.config.strategy, "discoverage");
  EXPECT_DOUBLE_EQ(again.config.sensor_range, sim.config().sensor_range);
  EXPECT_DOUBLE_EQ(again.config.speed, sim.config().speed);
  EXPECT_EQ(again.config.max_iterations, 1000);
  // Re-running from it gives the same trajectory.
  auto b = makeStrategy(again.config.strategy, again.config.strategy_parameters);
  Simulation rerun(sim.truth(), again.config, again.config.starts, std::move(b).value());
  rerun.run();
  EXPECT_EQ(trajectoriesCsv(rerun), trajectoriesCsv(sim));
}

TEST(RunOutput, UnreachedMilestonesAreNull) {
  const Simulation sim = tinyRun(1);
  const auto j = nlohmann::json::parse(summaryJson(sim, {"map.txt", 0.0}));
  EXPECT_EQ(j["status"], "max_iterations");
  EXPECT_TRUE(j["iterations_to"]["100"].is_null());
}

TEST(RunOutput, WritesAllFilesIntoANewDirectory) {
  const Simulation sim = tinyRun(1000);
  const auto dir = std::filesystem::temp_directory_path() / "discoverage_run_output_test" / "nested";
  std::filesystem::remove_all(dir.parent_path());
  writeRunOutputs(dir, sim, {"map.txt", 0.0});
  for (const char* f : {"metrics.csv", "trajectories.csv", "summary.json"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 3);  // no temporary files left behind
  std::filesystem::remove_all(dir.parent_path());
}

}  // namespace
}  // namespace dc::io
