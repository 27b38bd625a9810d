#pragma once
// Scenario files (YAML): the map, the robots, the strategy and its tunables, seed, limits and
// output directory of a run. Every key is checked: unknown keys and bad values are errors that
// name the file, the line and the key.
//
//   map: ../maps/office.txt        # relative to the scenario file
//   robots:
//     count: 1                     # random seeded starts, or:
//     starts: [[1.5, 5.0], [2.0, 5.0, 0.0]]   # x, y [m] and optional heading [rad]
//     dynamics: integrator         # integrator | unicycle
//     range: 2.0                   # sensing radius r [m]
//     speed: 0.1                   # v [m/iteration]
//     radius: 0.0                  # robot radius [m] (obstacle inflation)
//     unicycle: {turn_rate: 0.5, heading_tolerance: 0.2, gain: 0.5,
//                heading_noise: 0.0, position_noise: 0.0}
//   strategy:
//     name: discoverage            # discoverage | mindist | ...
//     theta: 0.5                   # any tunable of the strategy; sigma also takes "auto"
//   geodesic: octile               # octile | any-angle
//   min_frontier_size: 0.0         # [m] frontier clusters smaller than this are ignored
//   seed: 1
//   limits: {max_iterations: 0, stall_iterations: 0, coverage_iterations: 0}   # 0 = auto
//   output: {dir: runs/office}     # relative to the working directory
//
// A run's summary.json is accepted too: its "config" object has exactly this form, so
// `discoverage run runs/x/summary.json` repeats that run.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "discoverage/sim/config.hpp"

namespace dc::io {

struct Scenario {
  std::filesystem::path map_path;  ///< resolved against the scenario's directory
  SimConfig config;
  std::optional<std::filesystem::path> output_dir;
};

/// Parses scenario YAML text; `name` is the file name used in messages and `base_dir` the
/// directory relative paths are resolved against. Throws InputError.
Scenario parseScenario(std::string_view yaml_text, std::string_view name,
                       const std::filesystem::path& base_dir);
/// Reads and parses a scenario file. Throws InputError.
Scenario loadScenario(const std::filesystem::path& path);

/// Sets one key of `scenario` by its name in the file format above, dotted (`robots.range`,
/// `robots.unicycle.turn_rate`, `strategy`, `strategy.theta`, `seed`, `limits.max_iterations`,
/// `map`, `output.dir`, ...), from YAML value text (`3`, `auto`, `unicycle`, `[[1, 2], [3, 4]]`),
/// with the checks and ranges of the file reader; this is how the command line's flags apply.
/// As in a file, `robots.count` alone replaces the starts by random ones, and a different
/// `strategy` drops the previous strategy's tunables. Does not run validateConfig (the caller
/// does, once all keys are set). Throws InputError "where: key: what is wrong"; `where` names
/// the source (e.g. the flag), and leaves `scenario` unchanged. A relative `map` is resolved against `base_dir`.
void setScenarioKey(Scenario& scenario, std::string_view key, std::string_view value,
                    std::string_view where, const std::filesystem::path& base_dir = {});

/// The scenario as YAML in the format above, every key written (min_frontier_size only when
/// > 0, so that scenarios without it are written as before), numbers in shortest round-trip
/// form: parseScenario of the text gives the same configuration bit for bit. The map path is
/// written relative to `base_dir` when that is given, else as stored.
std::string formatScenario(const Scenario& scenario, const std::filesystem::path& base_dir = {});
/// Writes formatScenario atomically to `path` (map path relative to the file's directory).
/// Throws OutputError.
void saveScenario(const std::filesystem::path& path, const Scenario& scenario);

/// Parses "auto" or a number for DisCoverage's sigma: "auto" gives 0 (adaptive).
std::optional<double> parseSigma(std::string_view text);
/// The command line's start list "x,y;x,y" (optionally "x,y,heading") as the YAML value of
/// `robots.starts`: "[[x,y], [x,y]]". Checked when set.
std::string startListYaml(std::string_view text);

}  // namespace dc::io
