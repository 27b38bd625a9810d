#pragma once
// The `discoverage bench` measurement loop: whole runs with per-phase timing
// (include/discoverage/sim/phase_times.hpp), summarised as means and medians.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "discoverage/core/cell_state.hpp"
#include "discoverage/sim/phase_times.hpp"
#include "discoverage/sim/config.hpp"

namespace dc {

/// Mean and median of a sample [s].
struct TimeStats {
  double mean_s = 0.0;
  double median_s = 0.0;
};
/// Mean and median of `samples` (all zero when empty). Reorders `samples`.
TimeStats timeStats(std::vector<double>& samples);

class Simulation;

/// What `discoverage bench` measures.
struct BenchOptions {
  int repeat = 1;      ///< complete runs, > 0
  int iterations = 0;  ///< iteration cap per run; 0 = the configuration's (effectiveIterationCap)
  /// Called after every timed step with the 0-based run index and the simulation, outside the
  /// step's timing (not outside the run's), e.g. for a progress line. Empty: not called.
  std::function<void(int run, const Simulation& sim)> after_step;
};

struct BenchReport {
  std::array<TimeStats, kPhaseCount> phase{};  ///< per iteration, over all runs
  TimeStats iteration{};                       ///< whole step() per iteration
  TimeStats run{};                             ///< one complete run incl. construction [s]
  std::int64_t iterations = 0;                 ///< summed over runs
  int runs = 0;
  int cells = 0;            ///< grid cells of the map
  int reachable_cells = 0;  ///< free cells reachable from the starts
  int robots = 0;
  std::string status;              ///< status of the last run (complete, max_iterations, stalled)
  double explored_fraction = 0.0;  ///< at the end of the last run
  double runs_per_second = 0.0;
  double cells_per_second = 0.0;    ///< grid cells / mean iteration time
  std::int64_t peak_rss_bytes = 0;  ///< process peak resident set size after the runs
  /// Octile search kernel the runs used: "avx512", "avx2" or "portable" (resolveSearchKernel), so
  /// that timings from different machines can be told apart
  std::string search_kernel;
};

/// Runs `options.repeat` complete simulations of (truth, config, starts) with per-phase timing
/// and no output; `config.strategy` must name a registered strategy with valid parameters and
/// `starts` must pass checkStarts().
BenchReport benchmarkRuns(const TruthMap& truth, SimConfig config, const std::vector<Vec2>& starts,
                          const BenchOptions& options);

/// Peak resident set size of this process [bytes] (getrusage), 0 when unavailable.
std::int64_t peakResidentBytes();

/// Human-readable table / one JSON object (with a trailing newline) of a report.
std::string formatBenchTable(const BenchReport& report);
std::string formatBenchJson(const BenchReport& report);

}  // namespace dc
