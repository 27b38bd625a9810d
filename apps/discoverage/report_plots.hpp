#pragma once
// The plots of `discoverage report` (docs/batch.md): reads the curves of a batch directory (io),
// computes the statistics (study/plot_statistics.hpp), lays out and encodes the pictures (render)
// and writes them (io). Wiring only.

#include <filesystem>
#include <span>
#include <vector>

#include "discoverage/io/batch_report.hpp"
#include "discoverage/study/batch.hpp"

namespace dc::app {

/// Writes DIR/plots/coverage_<slug>.png and DIR/plots/box99_<slug>.png for every plot group of
/// `records` (the rows of DIR/runs.csv) and returns their links for report.md. Throws
/// InputError naming the curve file that is missing or malformed, OutputError on write errors.
std::vector<io::ReportPlotLinks> writeReportPlots(const std::filesystem::path& dir,
                                                  std::span<const RunRecord> records);

}  // namespace dc::app
