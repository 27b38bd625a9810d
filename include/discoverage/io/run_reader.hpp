#pragma once
// Reading back the files of a finished run's output directory (see run_output.hpp), e.g. to
// redraw its pictures without running it again.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "discoverage/sim/config.hpp"
#include "discoverage/sim/motion.hpp"
#include "discoverage/sim/simulation.hpp"

namespace dc::io {

struct RunOutputs {
  std::filesystem::path map_path;   ///< as recorded in summary.json ("config.map")
  SimConfig config;                 ///< the resolved configuration of summary.json
  std::string status;               ///< "complete", "max_iterations" or "stalled"
  std::vector<IterationMetrics> metrics;  ///< metrics.csv, one row per iteration
  int robot_count = 0;
  /// trajectories.csv in Simulation::trajectory() layout: robot r at iteration k is
  /// [k * robot_count + r]. Positions and headings read back bit-exactly (written with 17 digits).
  std::vector<RobotState> trajectory;
};

/// Reads summary.json, metrics.csv and trajectories.csv of `dir`. A relative map path is taken as
/// recorded (relative to the directory the run was started from, like the run itself). Throws
/// InputError naming the file and line when a file is missing or malformed (e.g. rows out of order,
/// missing robots, a header that does not match).
RunOutputs loadRunOutputs(const std::filesystem::path& dir);

/// The same from the three files' texts; `dir` names them in messages. Throws InputError.
RunOutputs parseRunOutputs(std::string_view summary_json, std::string_view metrics_csv,
                           std::string_view trajectories_csv, const std::filesystem::path& dir);

}  // namespace dc::io
