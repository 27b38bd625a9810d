#include "report_plots.hpp"

#include "discoverage/io/batch_output.hpp"
#include "discoverage/render/report_figures.hpp"
#include "discoverage/study/plot_statistics.hpp"
#include "discoverage/study/statistics.hpp"

namespace dc::app {

std::vector<io::ReportPlotLinks> writeReportPlots(const std::filesystem::path& dir,
                                                  std::span<const RunRecord> records) {
  const std::vector<PlotGroup> groups = plotGroups(records);
  const std::vector<io::ReportPlotLinks> links = io::reportPlotLinks(groups);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const PlotGroup& group = groups[g];
    std::vector<CurveSpread> spreads;
    std::vector<render::StrategyBox> boxes;
    for (const std::vector<std::size_t>& members : group.members) {
      // One strategy's curves at a time: a large group holds at most its runs' curves in memory.
      std::vector<std::vector<double>> curves;
      std::vector<double> it99;
      for (const std::size_t i : members) {
        // An invalid_start run's curve is empty and drops out of the spread (legend: "k of n").
        curves.push_back(io::readCurveCsv(io::curvePath(dir, records[i].id)));
        it99.push_back(metricValue(records[i], ReportMetric::Iterations99));
      }
      spreads.push_back(curveSpread(curves));  // min-max band (docs/batch.md)
      boxes.push_back({"", boxStatistics(it99)});
    }
    std::vector<render::StrategyCoverage> coverage;
    for (std::size_t s = 0; s < group.strategies.size(); ++s) {
      coverage.push_back({group.strategies[s], &spreads[s], static_cast<int>(group.members[s].size())});
      boxes[s].strategy = group.strategies[s];
    }
    const render::PlotStyle style{900, 560, 15.0};
    io::writeReportFile(
        dir, links[g].coverage,
        render::renderLinePlot(render::coveragePlot(coverage, "Coverage: " + links[g].heading),
                               render::ImageFormat::Png, style)
            .bytes);
    io::writeReportFile(
        dir, links[g].box99,
        render::renderLinePlot(render::boxPlot(boxes, "Iterations to 99 %: " + links[g].heading,
                                               "iterations to 99 % explored",
                                               "runs that reached 99 %"),
                               render::ImageFormat::Png, style)
            .bytes);
  }
  return links;
}

}  // namespace dc::app
