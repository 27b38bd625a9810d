#include "discoverage/render/figures.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <vector>

namespace dc::render {

LinePlot progressPlot(std::span<const ProgressRun> runs, const std::string& title) {
  LinePlot plot;
  plot.title = title;
  plot.x_label = "iteration";
  plot.y_label = "explored area [m²]";
  plot.legend = LegendPlace::BottomRight;
  // Runs of the same setting (same start, team and map) share one optimum line even when they
  // end at different iterations: the line follows the longest of them.
  std::vector<std::size_t> line_of(runs.size());
  std::vector<std::size_t> lines;  // index of the run whose optimum starts each line
  for (std::size_t r = 0; r < runs.size(); ++r) {
    line_of[r] = lines.size();
    for (std::size_t l = 0; l < lines.size(); ++l) {
      const auto& a = runs[lines[l]].metrics;
      const auto& b = runs[r].metrics;
      const std::size_t common = std::min(a.size(), b.size());
      if (std::equal(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(common), b.begin(),
                     [](const IterationMetrics& x, const IterationMetrics& y) { return x.optimum_m2 == y.optimum_m2; })) {
        line_of[r] = l;
        break;
      }
    }
    if (line_of[r] == lines.size()) lines.push_back(r);
  }
  for (std::size_t l = 0; l < lines.size(); ++l) {
    Series opt;
    opt.name = l == 0 ? "theoretical optimum" : "optimum (" + runs[lines[l]].name + ")";
    opt.rgb = hexColour(colours::kOptimum);
    opt.dash = LineDash::Dashed;
    opt.width_px = 1.5;
    std::size_t longest = lines[l];
    for (std::size_t r = 0; r < runs.size(); ++r)
      if (line_of[r] == l && runs[r].metrics.size() > runs[longest].metrics.size()) longest = r;
    for (const IterationMetrics& m : runs[longest].metrics) opt.points.push_back({double(m.iteration), m.optimum_m2});
    plot.series.push_back(std::move(opt));
  }
  for (std::size_t r = 0; r < runs.size(); ++r) {
    Series s;
    s.name = runs[r].name;
    s.colour = static_cast<int>(r);
    s.width_px = 2.2;
    for (const IterationMetrics& m : runs[r].metrics) s.points.push_back({double(m.iteration), m.explored_m2});
    plot.series.push_back(std::move(s));
  }
  return plot;
}

LinePlot objectivePlot(std::span<const HeadingTerm> terms, double theta, double chosen_heading,
                       const std::string& title, int samples) {
  assert(samples >= 16 && theta > 0.0);
  constexpr double pi = std::numbers::pi;
  LinePlot plot;
  plot.title = title;
  plot.x_label = "heading δ [rad]";
  plot.y_label = "H*(δ)";
  plot.x_min = -pi;
  plot.x_max = pi;
  plot.x_ticks = {{-pi, "−π"}, {-pi / 2, "−π/2"}, {0.0, "0"}, {pi / 2, "π/2"}, {pi, "π"}};
  plot.legend = LegendPlace::TopRight;
  Series s;
  s.name = "H*(δ), θ = " + tickLabel(theta, 0.01) + " rad, " + std::to_string(terms.size()) + " frontier cells";
  s.colour = 0;
  s.width_px = 2.2;
  for (int i = 0; i < samples; ++i) {
    // The last sample sits at π, closing the periodic curve at the right edge.
    const double d = -pi + 2.0 * pi * i / (samples - 1);
    s.points.push_back({d, headingObjective(terms, theta, d)});
  }
  plot.series.push_back(std::move(s));
  plot.markers.push_back({chosen_heading, "chosen δ = " + tickLabel(chosen_heading, 0.01)});
  return plot;
}

}  // namespace dc::render
