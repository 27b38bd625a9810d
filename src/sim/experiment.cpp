#include "discoverage/sim/experiment.hpp"

#include <chrono>
#include <random>

#include "discoverage/explore/registry.hpp"

namespace dc {

std::string resolveStarts(const TruthMap& truth, const SimConfig& config,
                          std::vector<Vec2>& starts) {
  starts = config.starts;
  if (starts.empty()) {
    std::mt19937_64 rng(config.seed ^ 0x5bd1e995ULL);
    starts = randomStarts(truth, config.robot_count, config.robot_radius, rng);
    if (static_cast<int>(starts.size()) != config.robot_count)
      return "not enough free cells for " + std::to_string(config.robot_count) + " robots";
  }
  return checkStarts(truth, starts, config.robot_radius);
}

FinishedRun runToEnd(const TruthMap& truth, const SimConfig& config) {
  FinishedRun run;
  run.error = validateConfig(config);
  if (!run.error.empty()) return run;
  StrategyBuild build = makeStrategy(config.strategy, config.strategy_parameters);
  if (!build.strategy) {
    run.error = build.error;
    return run;
  }
  std::vector<Vec2> starts;
  run.error = resolveStarts(truth, config, starts);
  if (!run.error.empty()) return run;
  const auto t0 = std::chrono::steady_clock::now();
  run.sim =
      std::make_unique<Simulation>(truth, config, std::move(starts), std::move(build.strategy));
  run.sim->run();
  run.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return run;
}

}  // namespace dc
