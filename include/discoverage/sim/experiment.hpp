#pragma once
// One complete simulated run from a configuration: resolve the starts, build the strategy,
// step to the end and time it. Shared by the command line's demo and anything else that wants a
// finished run in memory rather than in files.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "discoverage/core/cell_state.hpp"
#include "discoverage/sim/config.hpp"
#include "discoverage/sim/simulation.hpp"

namespace dc {

/// The starts of a run: `config.starts` when given, else `config.robot_count` random starts
/// drawn from a generator seeded with `config.seed ^ 0x5bd1e995` (as `discoverage run` does).
/// Returns an empty string and fills `starts` when they pass checkStarts(), else what is wrong.
std::string resolveStarts(const TruthMap& truth, const SimConfig& config,
                          std::vector<Vec2>& starts);

struct FinishedRun {
  std::unique_ptr<Simulation> sim;  ///< null when `error` is set
  double wall_time_s = 0.0;         ///< time spent stepping [s] (not comparable across machines)
  std::string error;                ///< invalid configuration, strategy or starts; empty on success
};

/// Validates `config`, builds its strategy, resolves the starts and steps until the run ends.
/// Expected failures come back in FinishedRun::error (nothing is simulated then).
FinishedRun runToEnd(const TruthMap& truth, const SimConfig& config);

}  // namespace dc
