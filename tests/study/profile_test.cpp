#include "discoverage/study/profile.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "discoverage/sim/simulation.hpp"
#include "test_maps.hpp"

namespace dc {
namespace {

SimConfig roomsConfig() {
  SimConfig c;
  c.sensor_range = 0.4;
  c.speed = 0.1;
  c.max_iterations = 2000;
  return c;
}

// The hook sees every timed step of every run, in order, and the report counts the same steps.
TEST(BenchmarkRuns, CallsTheHookAfterEveryTimedStep) {
  const TruthMap truth = test::roomsMap();
  const std::vector<Vec2> starts{{0.55, 0.25}};
  std::vector<int> calls_per_run;
  std::vector<int> last_iteration;
  BenchOptions options{2, 0, {}};
  options.after_step = [&](int run, const Simulation& sim) {
    ASSERT_GE(run, 0);
    if (run == static_cast<int>(calls_per_run.size())) {
      calls_per_run.push_back(0);
      last_iteration.push_back(0);
    }
    ASSERT_EQ(run + 1, static_cast<int>(calls_per_run.size()));  // runs in order
    ++calls_per_run.back();
    EXPECT_EQ(sim.iteration(), last_iteration.back() + 1);  // once per step
    last_iteration.back() = sim.iteration();
  };
  const BenchReport report = benchmarkRuns(truth, roomsConfig(), starts, options);
  ASSERT_EQ(calls_per_run.size(), 2u);
  EXPECT_EQ(report.status, "complete");
  // The same seeded run twice; each step the loop timed was reported to the hook.
  EXPECT_EQ(calls_per_run[0], calls_per_run[1]);
  EXPECT_EQ(calls_per_run[0] + calls_per_run[1], report.iterations);
}

// Without a hook the loop measures the same runs.
TEST(BenchmarkRuns, RunsWithoutAHook) {
  const BenchReport report =
      benchmarkRuns(test::roomsMap(), roomsConfig(), {{0.55, 0.25}}, BenchOptions{1, 5, {}});
  EXPECT_EQ(report.iterations, 5);
  EXPECT_EQ(report.status, "max_iterations");
}

}  // namespace
}  // namespace dc
