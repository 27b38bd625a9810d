// A strategy registered by a program works in scenario files, sweeps, batch runs and summaries
// exactly like a built-in one.

#include <gtest/gtest.h>

#include <memory>
#include <nlohmann/json.hpp>

#include "discoverage/explore/mindist_strategy.hpp"
#include "discoverage/explore/registry.hpp"
#include "discoverage/io/run_output.hpp"
#include "discoverage/io/scenario.hpp"
#include "discoverage/io/sweep.hpp"
#include "discoverage/study/batch.hpp"
#include "discoverage/sim/experiment.hpp"

namespace dc {
namespace {

// MinDist under another name, with a tunable that scales nothing but must be echoed.
class Renamed final : public Strategy {
 public:
  explicit Renamed(const ParameterValues& v) : inner_(ParameterValues{}), values_(v) {}
  std::string_view name() const override { return "renamed_mindist"; }
  std::span<const ParameterSpec> parameters() const override { return kParameters; }
  ParameterValues parameterValues() const override { return values_; }
  void decide(const TeamView& view, std::span<Decision> decisions) override { inner_.decide(view, decisions); }

  static constexpr std::array<ParameterSpec, 1> kParameters{
      {{"label", 1.0, 0.0, 10.0, "-", "echoed in summaries"}}};

 private:
  MinDistStrategy inner_;
  ParameterValues values_;
};

void registerOnce() {
  static const bool done = [] {
    const Status s = registerStrategy(
        {"renamed_mindist", "test", {Renamed::kParameters.begin(), Renamed::kParameters.end()},
         [](const ParameterValues& v) { return std::make_unique<Renamed>(v); }});
    EXPECT_TRUE(s.ok());
    return true;
  }();
  (void)done;
}

TruthMap corridor() {
  TruthMap t{GridGeometry{30, 5, 0.1, {0.0, 0.0}}, Grid<Truth>(30, 5, Truth::Free)};
  for (int x = 0; x < 30; ++x) t.cells.at(x, 0) = t.cells.at(x, 4) = Truth::Obstacle;
  return t;
}

TEST(RegisteredStrategy, ScenarioSummaryAndReplay) {
  registerOnce();
  const io::Scenario s = io::parseScenario(
      "map: m.txt\nrobots: {starts: [[0.25, 0.25]], range: 0.5}\n"
      "strategy: {name: renamed_mindist, label: 3}\n",
      "s.yaml", "/base");
  EXPECT_EQ(s.config.strategy, "renamed_mindist");
  Result<std::unique_ptr<Simulation>> made = makeSimulation(corridor(), s.config);
  ASSERT_TRUE(made.ok()) << made.error().message;
  made.value()->run();
  EXPECT_EQ(made.value()->status(), RunStatus::Complete);
  const nlohmann::json j = nlohmann::json::parse(io::summaryJson(*made.value(), {"m.txt", 0.0}));
  EXPECT_EQ(j["config"]["strategy"]["name"], "renamed_mindist");
  EXPECT_EQ(j["config"]["strategy"]["label"], 3.0);
  // The summary is itself a scenario: the run repeats from it.
  const io::Scenario again = io::parseScenario(j["config"].dump(), "summary.json", "/base");
  EXPECT_EQ(again.config.strategy, "renamed_mindist");
  EXPECT_EQ(again.config.strategy_parameters, s.config.strategy_parameters);
}

TEST(RegisteredStrategy, SweepAndBatchRun) {
  registerOnce();
  const io::Sweep sw = io::parseSweep(
      "maps: [a.txt]\nstrategies: [mindist, {name: renamed_mindist, label: [1, 2]}]\n"
      "team_sizes: 1\nranges: 0.5\n",
      "sweep.yaml", "/base");
  ASSERT_EQ(sw.spec.strategies.size(), 3u);
  EXPECT_EQ(sw.spec.strategies[1].label, "renamed_mindist(label=1)");
  const std::vector<RunSpec> runs = expandSweep(sw.spec);
  ASSERT_EQ(runs.size(), 3u);
  const TruthMap truth = corridor();
  const RunResult base = executeRun(sw.spec, runs[0], truth);
  const RunResult mine = executeRun(sw.spec, runs[1], truth);
  EXPECT_EQ(mine.record.strategy_name, "renamed_mindist");
  EXPECT_EQ(mine.record.outcome, RunOutcome::Complete);
  // The same decisions as MinDist from the same starts.
  EXPECT_EQ(mine.record.starts[0], base.record.starts[0]);
  EXPECT_EQ(mine.curve, base.curve);
}

}  // namespace
}  // namespace dc
