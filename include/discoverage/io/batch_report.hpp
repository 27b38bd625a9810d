#pragma once
// report.md and report.csv of a batch directory (statistics:
// include/discoverage/study/statistics.hpp).
//
// report.csv is long format, one row per group and metric:
//   section,map,strategy,baseline,team_size,range_m,speed_m_per_it,metric,runs,complete,n,excluded,
//   mean,std,median,ci_low,ci_high,wins,ties,losses,comm_model,comm_range_m,comm_loss,
//   comm_latency_it   (comm_range_m "inf" = unlimited; under ideal: inf, 0, 0)
// section "summary": statistics of the metric over the group's runs that have it (n), `excluded`
// runs lacking it; section "paired": statistics of the per-start difference strategy - baseline
// (n pairs, `excluded` unpaired), wins = strategy lower. Empty cells: not applicable / NaN.
//
// Plots (drawn by the render layer, see apps/discoverage/report_plots.cpp): per plot group
// (map x team size x range x speed x communication, study/plot_statistics.hpp) DIR/plots/coverage_<slug>.png and
// DIR/plots/box99_<slug>.png, linked from report.md under "## Plots", one "###" heading per group.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "discoverage/study/plot_statistics.hpp"
#include "discoverage/study/statistics.hpp"

namespace dc::io {

struct ReportContext {
  std::string title;              ///< e.g. the batch directory
  std::size_t expected_runs = 0;  ///< runs of the sweep; 0 = unknown
  std::size_t recorded_runs = 0;  ///< rows in runs.csv
};

/// The pictures of one plot group as report.md links them.
struct ReportPlotLinks {
  std::string heading;   ///< e.g. "two-rooms, 2 robots, r = 0.4 m, v = 0.1 m/iteration"
  std::string coverage;  ///< relative to the batch directory, e.g. "plots/coverage_two-rooms_n2_r0.4_v0.1.png"
  std::string box99;     ///< e.g. "plots/box99_two-rooms_n2_r0.4_v0.1.png"
};

/// Heading and file names of the plots of each group, parallel to `groups`. Slug
/// "<map>_n<team>_r<range>_v<speed>" (numbers in shortest round-trip form), where every character
/// of the map name other than [A-Za-z0-9.=-] becomes '-' and a leading '.' too, so a map name can
/// never leave plots/; a slug that repeats after that gets "-2", "-3", ... appended.
std::vector<ReportPlotLinks> reportPlotLinks(std::span<const PlotGroup> groups);

/// report.md; with `plots` non-empty it ends with a "## Plots" section linking them (relative
/// paths, so the directory can be moved or copied as a whole).
std::string reportMarkdown(const BatchSummary& summary, const ReportContext& context,
                           std::span<const ReportPlotLinks> plots = {});
std::string reportCsv(const BatchSummary& summary);

/// Writes `dir`/report.md and `dir`/report.csv atomically. Throws OutputError.
void writeReport(const std::filesystem::path& dir, const BatchSummary& summary,
                 const ReportContext& context, std::span<const ReportPlotLinks> plots = {});

/// Writes `bytes` atomically to `dir`/`relative` (e.g. a ReportPlotLinks path), creating its
/// parent directories. Throws OutputError.
void writeReportFile(const std::filesystem::path& dir, const std::string& relative,
                     std::span<const std::uint8_t> bytes);

}  // namespace dc::io
