#include "discoverage/sim/experiment.hpp"

#include <chrono>
#include <random>
#include <sstream>

#include "discoverage/explore/registry.hpp"

namespace dc {

std::uint64_t startGeneratorSeed(std::uint64_t seed) { return seed ^ 0x5bd1e995ULL; }

Result<std::vector<Vec2>> resolveStarts(const TruthMap& truth, const SimConfig& config) {
  std::vector<Vec2> starts = config.starts;
  if (starts.empty()) {
    std::mt19937_64 rng(startGeneratorSeed(config.seed));
    starts = randomStarts(truth, config.robot_count, config.robot_radius, rng);
    if (static_cast<int>(starts.size()) != config.robot_count) {
      std::ostringstream m;
      m << "not enough free cells for " << config.robot_count << " robots of radius "
        << config.robot_radius << " m";
      return Error{"starts", m.str()};
    }
  }
  if (Status s = checkStarts(truth, starts, config.robot_radius); !s) return s.error();
  return starts;
}

namespace {

// Resolves the starts and constructs; `config` has been validated, `strategy` is non-null.
Result<std::unique_ptr<Simulation>> construct(TruthMap truth, const SimConfig& config,
                                              std::unique_ptr<Strategy> strategy) {
  if (Status g = validateGeometry(truth.geometry); !g) return g.error();
  Result<std::vector<Vec2>> starts = resolveStarts(truth, config);
  if (!starts) return starts.error();
  return std::make_unique<Simulation>(std::move(truth), config, std::move(starts).value(),
                                      std::move(strategy));
}

}  // namespace

Result<std::unique_ptr<Simulation>> makeSimulation(TruthMap truth, const SimConfig& config,
                                                   std::unique_ptr<Strategy> strategy) {
  if (!strategy) return Error{"strategy", "no strategy object given"};
  if (Status s = validateConfig(config); !s) return s.error();
  return construct(std::move(truth), config, std::move(strategy));
}

Result<std::unique_ptr<Simulation>> makeSimulation(TruthMap truth, const SimConfig& config) {
  // The configuration is checked before the strategy, as the command line always reported it.
  if (Status s = validateConfig(config); !s) return s.error();
  Result<std::unique_ptr<Strategy>> strategy = makeStrategy(config.strategy, config.strategy_parameters);
  if (!strategy) return strategy.error();
  return construct(std::move(truth), config, std::move(strategy).value());
}

Result<FinishedRun> runToEnd(const TruthMap& truth, const SimConfig& config) {
  Result<std::unique_ptr<Simulation>> made = makeSimulation(truth, config);
  if (!made) return made.error();
  FinishedRun run;
  run.sim = std::move(made).value();
  const auto t0 = std::chrono::steady_clock::now();
  run.sim->run();
  run.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return run;
}

}  // namespace dc
