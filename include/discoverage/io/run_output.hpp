#pragma once
// The files a run leaves in its output directory, each written atomically (temporary file +
// rename), summary.json last so that its presence means the run's files are complete:
//   metrics.csv       iteration,explored_m2,explored_fraction,optimum_m2,frontier_cells,
//                     unemployed_robots,path_length_m
//   trajectories.csv  iteration,robot,x,y,heading,mode
//   summary.json      status, iterations, iterations_to {50,90,95,99,100}, explored_fraction,
//                     explored_m2, explorable_m2 (what explored_fraction is of,
//                     include/discoverage/sim/explorable.hpp), reachable_free_m2 (free area
//                     reachable by a point robot), path_length_m, the resolved configuration,
//                     wall time

#include <filesystem>
#include <string>

#include "discoverage/sim/simulation.hpp"

namespace dc::io {

struct RunInfo {
  std::filesystem::path map_path;
  double wall_time_s = 0.0;
};

/// First iteration whose explored fraction reaches `fraction` (within 1e-9), or -1.
int iterationsTo(const Simulation& sim, double fraction);

std::string metricsCsv(const Simulation& sim);
/// The first line of metricsCsv (no newline) for a run of `robots` robots under `model`: the
/// communication columns only under CommModel::Limited.
std::string metricsCsvHeader(CommModel model, int robots);
std::string trajectoriesCsv(const Simulation& sim);
/// summary.json text (pretty-printed JSON).
std::string summaryJson(const Simulation& sim, const RunInfo& info);

/// Creates `dir` if needed and writes the three files. Throws OutputError (io boundary) when the
/// directory cannot be created or written.
void writeRunOutputs(const std::filesystem::path& dir, const Simulation& sim, const RunInfo& info);

}  // namespace dc::io
