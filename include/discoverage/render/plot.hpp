#pragma once
// Line plots with axes, "nice" ticks, labels and a legend, from plain data: named series of
// (x, y) points. Meant to be shared by every picture that is a chart (progress curves, objective
// curves, batch reports); element kinds are vectors of LinePlot (bands, boxes, series, markers),
// new kinds are added as further vectors without changing the existing ones.

#include <optional>
#include <string>
#include <vector>

#include "discoverage/core/geometry.hpp"
#include "discoverage/render/colours.hpp"
#include "discoverage/render/image.hpp"

namespace dc::render {

enum class LineDash : std::uint8_t { Solid, Dashed, Dotted };

/// Shape drawn at each point of a Series (filled, in the series colour).
enum class PointMarker : std::uint8_t { None, Circle, Square, Triangle };

/// A polyline through `points` (in data units), drawn in order. NaN y values break the line.
/// Optionally a marker at every finite point (and in its legend sample), with or without the line.
struct Series {
  std::string name;  ///< legend entry; empty = not in the legend
  std::vector<Vec2> points;
  int colour = -1;   ///< robotColour(colour) index; -1 = next automatic colour
  std::optional<Rgb> rgb;  ///< explicit colour, wins over `colour`
  LineDash dash = LineDash::Solid;
  double width_px = 2.0;
  PointMarker marker = PointMarker::None;
  double marker_px = 3.5;  ///< marker size: circle radius, half the square's side [px]
  bool line = true;        ///< false: markers only (no polyline; the legend shows the marker)
};

/// A shaded band between lower[i] and upper[i] at x[i] (e.g. min/max or quantiles of several runs).
struct Band {
  std::string name;  ///< legend entry; empty = not in the legend
  std::vector<double> x, lower, upper;  ///< same length
  int colour = 0;    ///< robotColour index
  double opacity = 0.25;
};

/// One box of a box plot, centred at x (data units), values in y data units: a box from q1 to q3
/// filled with a light tint of the colour, the median as a thick line in the colour, whiskers
/// (lines with caps) from the box to whisker_low and whisker_high, and each outlier as a circle.
/// The statistics are the caller's (e.g. dc::boxStatistics); a box whose median is NaN is not
/// drawn (a category without data). Label the categories with LinePlot::x_ticks.
struct Box {
  double x = 0.0;
  double q1 = 0.0, median = 0.0, q3 = 0.0;
  double whisker_low = 0.0, whisker_high = 0.0;
  std::vector<double> outliers;
  int colour = 0;        ///< robotColour index
  double width = 0.5;    ///< box width [x data units]
};

/// A vertical line at x with an optional label (e.g. the chosen heading).
struct Marker {
  double x = 0.0;
  std::string label;
  Rgb rgb = hexColour(colours::kInk);
};

/// One tick: position in data units and its label.
struct Tick {
  double value = 0.0;
  std::string label;
};

enum class LegendPlace : std::uint8_t { TopLeft, TopRight, BottomLeft, BottomRight };

struct LinePlot {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<Band> bands;      ///< drawn first
  std::vector<Box> boxes;       ///< drawn over the bands, under the series
  std::vector<Series> series;   ///< drawn over the bands, in order
  std::vector<Marker> markers;  ///< drawn last
  std::optional<double> x_min, x_max, y_min, y_max;  ///< fixed axis ends; default: data range (y from 0 when all y >= 0 and y_from_zero)
  bool y_from_zero = true;      ///< without a fixed y_min, start the y axis at 0 when all y >= 0
  std::vector<Tick> x_ticks;    ///< custom ticks; empty = nice ticks. '\n' in a label starts a new line
  std::vector<Tick> y_ticks;
  LegendPlace legend = LegendPlace::BottomRight;
};

struct PlotStyle {
  int width = 800;         ///< [px]
  int height = 500;        ///< [px]
  double font_px = 15.0;   ///< base font size [px]
};

/// Nice tick positions covering [lo, hi]: steps of 1, 2, 2.5 or 5 times a power of ten, about
/// `target` ticks (>= 2). Returns the ticks inside [lo, hi] (within 1e-9 of the step).
/// lo < hi and both finite (asserted).
std::vector<double> niceTicks(double lo, double hi, int target = 6);
/// The step niceTicks uses.
double niceStep(double lo, double hi, int target = 6);
/// Shortest label of a tick value at the given step (e.g. 0.25 at step 0.05 -> "0.25", 2000 -> "2000").
/// Steps below 1e-6 and values of 1e12 or more are written as mantissa and exponent ("1.5e45",
/// "2e-9"), with as many mantissa digits as the step needs. step > 0.
std::string tickLabel(double value, double step);

/// Fill colour of a Box in robot colour `colour`: robotColour(colour) tinted toward the background.
Rgb boxFill(int colour);

/// Renders the plot to PNG, SVG or PDF bytes of style.width x style.height px.
/// Same input, same bytes (no time stamps).
EncodedImage renderLinePlot(const LinePlot& plot, ImageFormat format, const PlotStyle& style = {});

}  // namespace dc::render
