#pragma once
// The plots of a batch report (docs/batch.md), per plot group (map x team size x range x speed):
// the mean coverage curve with its min-max band per strategy variant, and box plots of the
// iterations to 99 % explored. Statistics come from include/discoverage/study/plot_statistics.hpp;
// these functions only lay them out. Strategy k of a group is drawn in robotColour(k).

#include <cstddef>
#include <span>
#include <string>

#include "discoverage/render/plot.hpp"
#include "discoverage/study/plot_statistics.hpp"

namespace dc::render {

/// The coverage of one strategy variant: curveSpread() over its runs' explored-fraction curves.
struct StrategyCoverage {
  std::string strategy;     ///< variant label (legend)
  const CurveSpread* spread = nullptr;  ///< required; lower/upper = the band (min-max in the report)
  int runs = 0;             ///< runs of the variant in the group (the legend says "k of runs" when fewer curves entered)
};

/// Mean explored fraction over iterations (one line per strategy, robot colours 0, 1, ...) over
/// the band lower..upper of the spread (same colour, translucent). y fixed to [0, 1]. Curves
/// longer than `max_points` > 1 iterations are drawn downsampled to at most about `max_points`
/// x positions: consecutive iterations are pooled into equal buckets, each drawn at its first
/// iteration with the mean there and the band's minimum lower / maximum upper over the bucket (so
/// the drawn band is never narrower than the data); the last iteration is always drawn. The
/// statistics themselves are not changed. `band_name` describes the band in the x label.
LinePlot coveragePlot(std::span<const StrategyCoverage> strategies, const std::string& title,
                      const std::string& band_name = "min-max over runs",
                      std::size_t max_points = 1000);

/// The box of one strategy variant: boxStatistics() of one metric over its runs (NaN = missing).
struct StrategyBox {
  std::string strategy;  ///< variant label (x tick)
  BoxStats stats;
};

/// One box per strategy at x = 1, 2, ... (robot colours 0, 1, ...), labelled with the variant and
/// "n = <n> of <n + missing>" below it; a variant without values gets the label but no box.
/// The x label says what n counts (`counted`, e.g. "runs that reached 99 %") and how whiskers
/// (Tukey, 1.5 IQR as in BoxStats) and outliers (circles) are drawn.
LinePlot boxPlot(std::span<const StrategyBox> boxes, const std::string& title,
                 const std::string& y_label, const std::string& counted = "runs with a value");

}  // namespace dc::render
