#pragma once
// The table of the paper's Fig. 4 comparison: one row per finished run (strategy), as CSV and as
// a markdown table.
//
// CSV columns: strategy,status,iterations,iterations_to_90,iterations_to_99,iterations_to_100,
// path_length_m,wall_time_s. Milestones never reached are empty fields (markdown: "-"). Path
// lengths have 2 decimals, wall times 3. wall_time_s is the last column and the only one that
// differs between two runs of the same configuration.

#include <span>
#include <string>

#include "discoverage/sim/simulation.hpp"

namespace dc::io {

struct ComparisonRow {
  std::string strategy;  ///< name shown in the first column
  std::string status;    ///< toString(RunStatus)
  int iterations = 0;    ///< iterations run
  int to90 = -1, to99 = -1,
      to100 = -1;              ///< first iteration reaching 90/99/100 % (iterationsTo), -1 = never
  double path_length_m = 0.0;  ///< summed over robots at the end [m]
  double wall_time_s = 0.0;    ///< [s]
};

/// The row of a finished simulation.
ComparisonRow comparisonRow(const Simulation& sim, std::string strategy, double wall_time_s);

/// CSV text with the header line above, '\n' line ends.
std::string comparisonCsv(std::span<const ComparisonRow> rows);
/// A GitHub-flavoured markdown table (header, alignment row, one line per row), '\n' line ends.
std::string comparisonMarkdown(std::span<const ComparisonRow> rows);

}  // namespace dc::io
