#include "discoverage/render/figures.hpp"

#include <cassert>
#include <cmath>
#include <numbers>

namespace dc::render {

LinePlot progressPlot(std::span<const ProgressRun> runs, const std::string& title) {
  LinePlot plot;
  plot.title = title;
  plot.x_label = "iteration";
  plot.y_label = "explored area [m²]";
  plot.legend = LegendPlace::BottomRight;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const bool own_optimum =
        r == 0 || runs[r].metrics.size() != runs[0].metrics.size() ||
        !std::equal(runs[r].metrics.begin(), runs[r].metrics.end(), runs[0].metrics.begin(),
                    [](const IterationMetrics& a, const IterationMetrics& b) { return a.optimum_m2 == b.optimum_m2; });
    if (!own_optimum) continue;
    Series opt;
    opt.name = r == 0 ? "theoretical optimum" : "optimum (" + runs[r].name + ")";
    opt.rgb = hexColour(colours::kOptimum);
    opt.dash = LineDash::Dashed;
    opt.width_px = 1.5;
    for (const IterationMetrics& m : runs[r].metrics) opt.points.push_back({double(m.iteration), m.optimum_m2});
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
