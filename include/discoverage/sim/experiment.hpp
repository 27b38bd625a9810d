#pragma once
// Building a simulation from a configuration in one call, and running one to its end.
//
//   dc::SimConfig config;            // defaults: one robot, DisCoverage, r = 2 m, v = 0.1 m/it
//   config.robot_count = 3;          // random seeded starts (or fill config.starts)
//   auto made = dc::makeSimulation(truth, config);
//   if (!made) return fail(made.error().message);
//   dc::Simulation& sim = *made.value();
//   while (sim.step()) { ... sim.decisions() ... }

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "discoverage/core/cell_state.hpp"
#include "discoverage/core/result.hpp"
#include "discoverage/sim/config.hpp"
#include "discoverage/sim/simulation.hpp"

namespace dc {

/// The seed of the start generator for a run seeded `seed`: every tool that draws random starts
/// (run, batch, bench, makeSimulation) uses it, so a run can be repeated by any of them.
std::uint64_t startGeneratorSeed(std::uint64_t seed);

/// The starts of a run: `config.starts` when given, else `config.robot_count` random starts
/// drawn with randomStarts() from a generator seeded with startGeneratorSeed(config.seed). Every start is
/// checked with checkStarts(). Error::where is "starts".
Result<std::vector<Vec2>> resolveStarts(const TruthMap& truth, const SimConfig& config);

/// Validates `config` (Error::where "configuration"), builds its strategy from the registry by
/// config.strategy and config.strategy_parameters ("strategy"), resolves the starts ("starts") and
/// constructs the simulation at iteration 0 (every robot has sensed once).
Result<std::unique_ptr<Simulation>> makeSimulation(TruthMap truth, const SimConfig& config);
/// The same with a strategy object of your own (non-null); config.strategy and
/// config.strategy_parameters are not read, the simulation reports the object's name() and
/// parameterValues().
Result<std::unique_ptr<Simulation>> makeSimulation(TruthMap truth, const SimConfig& config,
                                                   std::unique_ptr<Strategy> strategy);

struct FinishedRun {
  std::unique_ptr<Simulation> sim;  ///< never null
  double wall_time_s = 0.0;         ///< time spent stepping [s] (not comparable across machines)
};

/// makeSimulation(), then steps until the run ends. Its errors come back as they are (nothing is
/// simulated then).
Result<FinishedRun> runToEnd(const TruthMap& truth, const SimConfig& config);

}  // namespace dc
