#include "discoverage/render/report_figures.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace dc::render {

LinePlot coveragePlot(std::span<const StrategyCoverage> strategies, const std::string& title,
                      const std::string& band_name, std::size_t max_points) {
  assert(max_points > 1);
  LinePlot plot;
  plot.title = title;
  plot.x_label = "iteration (band: " + band_name + "; a finished run keeps its final value)";
  plot.y_label = "explored fraction (mean)";
  plot.y_min = 0.0;
  plot.y_max = 1.0;
  plot.x_min = 0.0;
  plot.legend = LegendPlace::BottomRight;
  std::size_t longest = 1;
  for (std::size_t s = 0; s < strategies.size(); ++s) {
    assert(strategies[s].spread);
    const CurveSpread& c = *strategies[s].spread;
    const std::size_t n = c.mean.size();
    longest = std::max(longest, n);
    std::string name = strategies[s].strategy + " (";
    if (c.curves < strategies[s].runs)
      name += std::to_string(c.curves) + " of " + std::to_string(strategies[s].runs) + " runs)";
    else
      name += std::to_string(c.curves) + " runs)";
    Series line;
    line.name = name;
    line.colour = static_cast<int>(s);
    Band band;
    band.colour = static_cast<int>(s);
    band.opacity = 0.2;
    if (n > 0) {
      // Buckets of `step` iterations; the band keeps each bucket's extremes so that it never
      // looks narrower than the data, whatever the downsampling.
      const std::size_t step = (n + max_points - 1) / max_points;
      for (std::size_t i0 = 0; i0 < n; i0 += step) {
        const std::size_t i1 = std::min(n, i0 + step);
        const double lo = *std::min_element(c.lower.begin() + static_cast<std::ptrdiff_t>(i0),
                                            c.lower.begin() + static_cast<std::ptrdiff_t>(i1));
        const double hi = *std::max_element(c.upper.begin() + static_cast<std::ptrdiff_t>(i0),
                                            c.upper.begin() + static_cast<std::ptrdiff_t>(i1));
        const auto x = static_cast<double>(i0);
        line.points.push_back({x, c.mean[i0]});
        band.x.push_back(x);
        band.lower.push_back(lo);
        band.upper.push_back(hi);
      }
      if (band.x.back() != static_cast<double>(n - 1)) {
        const auto x = static_cast<double>(n - 1);
        line.points.push_back({x, c.mean[n - 1]});
        band.x.push_back(x);
        band.lower.push_back(c.lower[n - 1]);
        band.upper.push_back(c.upper[n - 1]);
      }
    }
    plot.series.push_back(std::move(line));
    plot.bands.push_back(std::move(band));
  }
  plot.x_max = static_cast<double>(std::max<std::size_t>(longest - 1, 1));
  return plot;
}

LinePlot boxPlot(std::span<const StrategyBox> boxes, const std::string& title,
                 const std::string& y_label, const std::string& counted) {
  LinePlot plot;
  plot.title = title;
  plot.y_label = y_label;
  plot.x_label = "n = " + counted + " of all runs; whiskers: 1.5 IQR; circles: outliers";
  plot.x_min = 0.5;
  plot.x_max = static_cast<double>(boxes.size()) + 0.5;
  // Iterations to 99 % on a large map vary by a few percent around tens of thousands: an axis
  // from 0 would squeeze every box into a sliver at the top.
  plot.y_from_zero = false;
  for (std::size_t s = 0; s < boxes.size(); ++s) {
    const BoxStats& b = boxes[s].stats;
    const auto x = static_cast<double>(s + 1);
    plot.x_ticks.push_back({x, boxes[s].strategy + "\nn = " + std::to_string(b.n) + " of " +
                                   std::to_string(b.n + b.missing)});
    if (b.n == 0) continue;
    Box box;
    box.x = x;
    box.q1 = b.q1;
    box.median = b.median;
    box.q3 = b.q3;
    box.whisker_low = b.whisker_low;
    box.whisker_high = b.whisker_high;
    box.outliers = b.outliers;
    box.colour = static_cast<int>(s);
    box.width = 0.5;
    plot.boxes.push_back(std::move(box));
  }
  return plot;
}

}  // namespace dc::render
