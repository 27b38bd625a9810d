#pragma once
// Per-phase timing of Simulation::step() and the `discoverage bench` measurement loop.
//
// Timing is opt-in: Simulation::setProfiler(&times) makes every following step() overwrite
// `times` with the wall-clock durations of its phases (std::chrono::steady_clock, seconds).
// Without a profiler a step reads no clock at all.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "discoverage/core/cell_state.hpp"
#include "discoverage/sim/config.hpp"

namespace dc {

/// The phases of one iteration, in execution order. The frontier update is part of Sensing (the
/// belief map updates its frontiers cell by cell as observations arrive) and cannot be separated.
enum class Phase : std::uint8_t {
  Masks,       ///< traversable and blocking masks for this iteration
  Geodesic,    ///< multi-source Dijkstra: distances and Voronoi owner
  Directions,  ///< first-segment direction field (for the star transform)
  Partition,   ///< frontier cells per Voronoi cell
  Objective,   ///< strategy: objective terms (DisCoverage: star transform + weights per frontier)
  Heading,     ///< strategy: heading search (DisCoverage) or the rest of decide() (others)
  Fallback,    ///< strategy: geodesic Voronoi coverage fallback
  Motion,      ///< dynamics of every robot
  Sensing,     ///< every robot senses; belief, frontiers and inflation update
  Record,      ///< metrics and trajectory row
};
inline constexpr std::size_t kPhaseCount = 10;
std::string_view toString(Phase phase);

/// Durations of one step's phases [s], indexed by Phase.
struct PhaseTimes {
  std::array<double, kPhaseCount> seconds{};
  double& operator[](Phase p) { return seconds[static_cast<std::size_t>(p)]; }
  double operator[](Phase p) const { return seconds[static_cast<std::size_t>(p)]; }
  double total() const;
};

/// Mean and median of a sample [s].
struct TimeStats {
  double mean_s = 0.0;
  double median_s = 0.0;
};
/// Mean and median of `samples` (all zero when empty). Reorders `samples`.
TimeStats timeStats(std::vector<double>& samples);

/// What `discoverage bench` measures.
struct BenchOptions {
  int repeat = 1;      ///< complete runs, > 0
  int iterations = 0;  ///< iteration cap per run; 0 = the configuration's max_iterations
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
