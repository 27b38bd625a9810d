#pragma once
// Quick charts of table columns (`discoverage plot`): series of points in, a LinePlot with
// marks, distinguishable styles and (optionally) logarithmic axes out.

#include <string>
#include <vector>

#include "discoverage/render/plot.hpp"

namespace dc::render {

enum class ChartMarks : std::uint8_t { Lines, Points, LinesPoints };

struct ChartOptions {
  std::string title;    ///< empty = no title
  std::string x_label;  ///< empty = no axis label
  std::string y_label;
  bool log_x = false;  ///< the series' x values are log10 of the data (see decadeAxis)
  bool log_y = false;  ///< the series' y values are log10 of the data
  ChartMarks marks = ChartMarks::LinesPoints;
};

/// The ends and ticks of a logarithmic axis whose data (log10 values) span [lo, hi].
struct DecadeAxis {
  double lo = 0.0;          ///< axis end (log10 of a tick value)
  double hi = 1.0;          ///< axis end (log10 of a tick value), > lo
  std::vector<Tick> ticks;  ///< values are exponents (log10 of the labelled number)
};

/// Axis of log10 data in [lo, hi] (lo <= hi, finite; asserted). A single power of ten is widened
/// to one decade either side (lo = hi = 2 gives 10..1000). Data within at most 2 whole decades get
/// ticks at 1, 2 and 5 times each power, with the ends on the nearest of those values around the
/// data (0.4..2.5 gives 0.2, 0.5, 1, 2, 5). Wider data get ends at whole powers of ten and a tick
/// at every power while there are at most 8 decades, otherwise at every 2nd, 3rd, 5th, 10th, ...
/// power (whichever first gives at most 8 steps; ends aligned to multiples of it).
/// Labels: decadeLabel.
DecadeAxis decadeAxis(double lo, double hi);

/// Label of the number m·10^e (m = 1, 2 or 5, e an integer, value = m·10^e > 0): plain decimals
/// from 0.001 to 999 ("0.001", "0.5", "20"), SI suffixes from 1000 to 999·10^12 ("1k", "20k",
/// "5M", "1G", "100T"), and "1e15", "2e-4" beyond.
std::string decadeLabel(double value);

/// The chart of `series` (points already log10 on log axes). Series keep their order; series i
/// gets colour i mod kRobotColourCount and, from the 7th on, another dash (lines) and marker
/// shape (points): Circle/Solid, Square/Dashed, Triangle/Dotted, so up to 18 series differ.
/// Axis ends leave 3 % of the data span beyond the extreme points (so that markers are not cut);
/// a log axis takes decadeAxis ends (or the margin, if wider) and ticks; a linear one nice ticks,
/// and a linear y axis starts at 0 when all y >= 0. The legend lists the named series (empty
/// names stay out of it) in the corner with the fewest points (top left, top right, bottom
/// right, bottom left on ties).
LinePlot chartPlot(std::vector<Series> series, const ChartOptions& options);

}  // namespace dc::render
