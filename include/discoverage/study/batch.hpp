#pragma once
// Batch sweeps: the cartesian product of maps, strategy variants, team sizes, sensing ranges,
// speeds and (under limited communication) communication ranges, losses and latencies over seeded
// random start configurations, enumerated in a fixed order, sharded, and run
// on worker threads. No file access here (maps come in loaded, results go out through a sink);
// sweep files are parsed in include/discoverage/io/sweep.hpp, outputs in io/batch_output.hpp.
//
// Enumeration order (outermost first): map, team size, start index, strategy variant, range,
// speed, communication range, loss, latency, each in the order of the sweep file. Run index =
// position in that order (0-based). Run id = "<map>_n<team>_s<start>_<variant slug>_r<range>_v<speed>",
// e.g. "office_n4_s3_discoverage-theta=0.3_r2_v0.1" (numbers in shortest round-trip form), and
// under CommModel::Limited followed by "_c<comm range>_l<loss>_d<latency>" ("_cinf_l0.3_d0"): it
// depends on the parameter values only, not on the position, so it stays valid when lists grow.
//
// Paired design: the start configuration of (map, team size, start index) is drawn from a seed
// derived from (base seed, map name, team size, start index) only, so every strategy variant,
// range and speed sees the same starts (and, with noisy dynamics, the same noise seed).

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "discoverage/core/enum_names.hpp"
#include "discoverage/core/cell_state.hpp"
#include "discoverage/explore/registry.hpp"
#include "discoverage/sim/config.hpp"

namespace dc {

/// One strategy with fixed tunables.
struct StrategyVariant {
  std::string label;  ///< unique in a sweep, e.g. "discoverage(theta=0.3)" (io/sweep.hpp)
  std::string name;   ///< registry name (include/discoverage/explore/registry.hpp)
  ParameterOverrides parameters;
};

/// A sweep after parsing: the value lists of every dimension and the settings shared by all runs.
struct SweepSpec {
  std::vector<std::string> maps;            ///< map names, unique, characters [A-Za-z0-9._-] only
  std::vector<StrategyVariant> strategies;  ///< unique labels
  std::vector<int> team_sizes;              ///< robots per team, > 0
  std::vector<double> ranges;               ///< sensing radii r [m], > 0
  std::vector<double> speeds;               ///< v [m/iteration], > 0
  /// Communication axes, read under base.comm.model == Limited only (else each holds the single
  /// value of base.comm): link range [m] (>= 0, infinity allowed), message loss probability
  /// [0, 1], latency [iterations] (>= 0).
  std::vector<double> comm_ranges{std::numeric_limits<double>::infinity()};
  std::vector<double> comm_losses{0.0};
  std::vector<int> comm_latencies{0};
  int starts = 1;          ///< seeded random start configurations per (map, team size), > 0
  std::uint64_t seed = 1;  ///< base seed
  /// Robot radius, dynamics, unicycle parameters, geodesic mode and limits shared by all runs;
  /// its robot count, starts, strategy, range, speed, communication range, loss, latency and
  /// seed are replaced per run.
  SimConfig base;
};

/// One run of a sweep: indices into the SweepSpec lists.
struct RunSpec {
  std::size_t index = 0;  ///< position in the enumeration order
  std::string id;         ///< stable run id (see the file comment)
  int map = 0, team = 0, start = 0, strategy = 0, range = 0, speed = 0;
  int comm_range = 0, comm_loss = 0, comm_latency = 0;
  std::uint64_t seed = 0;  ///< start configuration seed, startSeed(...)
};

/// Number of runs of the sweep (product of the list sizes and `starts`).
std::size_t sweepSize(const SweepSpec& spec);

/// Seed of start configuration `start_index` of (`map_name`, `team_size`): FNV-1a of the map
/// name mixed with the other values through splitmix64. Independent of everything else.
std::uint64_t startSeed(std::uint64_t base_seed, std::string_view map_name, int team_size,
                        int start_index);

/// Every run in enumeration order. Ids are unique when map names hold no '_' and variant labels
/// stay distinct after replacing characters other than [A-Za-z0-9.=-]; io's sweep parser checks.
std::vector<RunSpec> expandSweep(const SweepSpec& spec);

/// Shard K of N (1-based K, 1 <= K <= N): the runs whose index i satisfies i mod N == K - 1.
/// Round robin spreads every map and team size over all shards, so shards take similar time.
struct Shard {
  int k = 1, n = 1;
};
/// Parses "K/N" (whole numbers, 1 <= K <= N <= 1e6); nullopt when malformed.
std::optional<Shard> parseShard(std::string_view text);
std::vector<RunSpec> shardRuns(std::span<const RunSpec> runs, Shard shard);

/// The full configuration of one run (starts left empty: drawn by executeRun()).
SimConfig runConfig(const SweepSpec& spec, const RunSpec& run);

enum class RunOutcome : std::uint8_t {
  Complete,       ///< no reachable frontier left (RunStatus::Complete)
  MaxIterations,  ///< hit the iteration cap
  Stalled,        ///< explored area stopped growing
  InvalidStart,   ///< the map has too few free cells for the team (nothing was simulated)
};
inline constexpr EnumNames<RunOutcome, 4> kRunOutcomeNames{{{{RunOutcome::Complete, "complete"},
                                                            {RunOutcome::MaxIterations, "max_iterations"},
                                                            {RunOutcome::Stalled, "stalled"},
                                                            {RunOutcome::InvalidStart, "invalid_start"}}}};
inline std::string_view toString(RunOutcome outcome) { return kRunOutcomeNames.name(outcome); }
inline std::optional<RunOutcome> parseRunOutcome(std::string_view text) {
  return kRunOutcomeNames.parse(text);
}

/// Milestones recorded per run, as fractions of the reachable free area.
inline constexpr std::array<double, 5> kMilestones = {0.5, 0.9, 0.95, 0.99, 1.0};

/// One row of runs.csv: parameters, start configuration and results of a finished run.
struct RunRecord {
  std::string id;
  std::size_t index = 0;
  std::string map, strategy, strategy_name, dynamics;  ///< strategy = variant label
  int team_size = 0, start = 0;
  double range = 0.0, speed = 0.0, robot_radius = 0.0;  ///< [m], [m/iteration], [m]
  std::uint64_t seed = 0;
  std::vector<Vec2> starts;  ///< [m]
  RunOutcome outcome = RunOutcome::Complete;
  int iterations = 0;
  std::array<int, kMilestones.size()>
      iterations_to{};                        ///< first iteration reaching each; -1 = never
  double explored_fraction = 0.0;             ///< at the end
  double path_length_m = 0.0;                 ///< summed over robots, at the end [m]
  long long unemployed_robot_iterations = 0;  ///< sum over iterations 0..end of unemployed robots
  double wall_time_s = 0.0;                   ///< simulation time (not comparable across machines)
  /// Communication of the run (sim/communication.hpp); under Ideal range is infinite, loss and
  /// latency 0.
  CommModel comm_model = CommModel::Ideal;
  double comm_range = std::numeric_limits<double>::infinity();  ///< [m]
  double comm_loss = 0.0;                                       ///< probability
  int comm_latency = 0;                                         ///< [iterations]
  /// First iteration at which every robot's own map held >= 99 % of the reachable free area
  /// (under Ideal: it99); -1 = never.
  int team_known_iteration = -1;
  long long messages_sent = 0;  ///< under Limited, lost ones included; else 0
};

/// The communication part of a run's condition, for grouping results (report, plots).
struct CommAxes {
  CommModel model = CommModel::Ideal;
  double range = std::numeric_limits<double>::infinity();  ///< [m]
  double loss = 0.0;                                       ///< probability
  int latency = 0;                                         ///< [iterations]
  auto operator<=>(const CommAxes&) const = default;
  bool operator==(const CommAxes&) const = default;
};
inline CommAxes commAxes(const RunRecord& r) {
  return {r.comm_model, r.comm_range, r.comm_loss, r.comm_latency};
}

struct RunResult {
  RunRecord record;
  std::vector<double> curve;  ///< explored fraction per iteration (index = iteration)
};

/// Draws the starts, simulates the run to the end and returns its record and curve.
/// `truth` is the map of `run.map`; `spec` must be valid (as produced by io's sweep parser).
RunResult executeRun(const SweepSpec& spec, const RunSpec& run, const TruthMap& truth);

/// Runs `runs` on `jobs` threads (>= 1); `maps[i]` is the truth of spec.maps[i]. `sink` is called
/// once per finished run, one call at a time (never concurrently), in completion order. When
/// `sink` throws, no further run starts, runs in progress are discarded, and the first exception
/// is rethrown after all threads have joined.
void runBatch(const SweepSpec& spec, std::span<const RunSpec> runs, std::span<const TruthMap> maps,
              int jobs, const std::function<void(RunResult&&)>& sink);

/// Which runs of a sweep a set of results lacks or holds more than once.
struct CoverageCheck {
  std::vector<std::string> missing;     ///< expected ids not found, in enumeration order
  std::vector<std::string> duplicated;  ///< ids found more than once (each listed once)
  std::vector<std::string> unexpected;  ///< ids found that the sweep does not have
  bool ok() const { return missing.empty() && duplicated.empty() && unexpected.empty(); }
};
CoverageCheck checkCoverage(std::span<const RunSpec> expected, std::span<const std::string> found);

}  // namespace dc
