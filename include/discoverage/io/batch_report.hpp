#pragma once
// report.md and report.csv of a batch directory (statistics:
// include/discoverage/sim/statistics.hpp).
//
// report.csv is long format, one row per group and metric:
//   section,map,strategy,baseline,team_size,range_m,speed_m_per_it,metric,runs,complete,n,excluded,
//   mean,std,median,ci_low,ci_high,wins,ties,losses
// section "summary": statistics of the metric over the group's runs that have it (n), `excluded`
// runs lacking it; section "paired": statistics of the per-start difference strategy - baseline
// (n pairs, `excluded` unpaired), wins = strategy lower. Empty cells: not applicable / NaN.

#include <cstddef>
#include <filesystem>
#include <string>

#include "discoverage/sim/statistics.hpp"

namespace dc::io {

struct ReportContext {
  std::string title;              ///< e.g. the batch directory
  std::size_t expected_runs = 0;  ///< runs of the sweep; 0 = unknown
  std::size_t recorded_runs = 0;  ///< rows in runs.csv
};

std::string reportMarkdown(const BatchSummary& summary, const ReportContext& context);
std::string reportCsv(const BatchSummary& summary);

/// Writes `dir`/report.md and `dir`/report.csv atomically. Throws OutputError.
void writeReport(const std::filesystem::path& dir, const BatchSummary& summary,
                 const ReportContext& context);

}  // namespace dc::io
