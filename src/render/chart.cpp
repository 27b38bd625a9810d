#include "discoverage/render/chart.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <limits>

namespace dc::render {
namespace {

// Stride between labelled decades: the first of 1, 2, 3, 5, 10, 20, 30, 50, ... giving at most
// 8 steps across `decades`.
int decadeStride(int decades) {
  for (int scale = 1;; scale *= 10)
    for (const int m : {1, 2, 3, 5})
      if (decades <= 8 * m * scale) return m * scale;
}

// The corner whose quarter-ish region (40 % x 40 % of the data range) holds the fewest points,
// so that the legend hides as little as possible; ties go to the earlier corner of the list.
LegendPlace emptiestCorner(const std::vector<Series>& series, double x_lo, double x_hi, double y_lo,
                           double y_hi) {
  static constexpr LegendPlace kCorners[] = {LegendPlace::TopLeft, LegendPlace::TopRight,
                                             LegendPlace::BottomRight, LegendPlace::BottomLeft};
  int count[4] = {0, 0, 0, 0};
  const double w = x_hi > x_lo ? x_hi - x_lo : 1.0, h = y_hi > y_lo ? y_hi - y_lo : 1.0;
  for (const Series& s : series)
    for (const Vec2 p : s.points) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
      const double u = (p.x - x_lo) / w, v = (p.y - y_lo) / h;
      const bool left = u <= 0.4, right = u >= 0.6, top = v >= 0.6, bottom = v <= 0.4;
      count[0] += left && top;
      count[1] += right && top;
      count[2] += right && bottom;
      count[3] += left && bottom;
    }
  int best = 0;
  for (int i = 1; i < 4; ++i)
    if (count[i] < count[best]) best = i;
  return kCorners[best];
}

// Axis ends [lo - pad, hi + pad] in data units; a log axis also spans its decade ticks, a linear
// one of data >= 0 starts at 0 when `zero_floor` (LinePlot's y rule).
void setAxis(double lo, double hi, double pad, bool log, bool zero_floor, std::optional<double>& min,
             std::optional<double>& max, std::vector<Tick>& ticks) {
  if (log) {
    DecadeAxis a = decadeAxis(lo, hi);
    min = std::min(a.lo, lo - pad);
    max = std::max(a.hi, hi + pad);
    ticks = std::move(a.ticks);
  } else {
    min = zero_floor && lo >= 0.0 ? 0.0 : lo - pad;
    max = hi + pad;
  }
}

}  // namespace

std::string decadeLabel(double value) {
  assert(value > 0.0 && std::isfinite(value));
  const int e = static_cast<int>(std::floor(std::log10(value) + 1e-9));
  const int m = static_cast<int>(std::lround(value / std::pow(10.0, e)));
  char buf[32];
  if (e >= -3 && e <= 2) {
    std::snprintf(buf, sizeof buf, "%.*f", e < 0 ? -e : 0, m * std::pow(10.0, e));
  } else if (e >= 3 && e < 15) {
    static constexpr const char* kSuffix[] = {"k", "M", "G", "T"};
    const int group = e / 3;
    std::snprintf(buf, sizeof buf, "%d%s",
                  m * static_cast<int>(std::lround(std::pow(10.0, e - 3 * group))),
                  kSuffix[group - 1]);
  } else {
    std::snprintf(buf, sizeof buf, "%de%d", m, e);
  }
  return buf;
}

DecadeAxis decadeAxis(double lo, double hi) {
  assert(std::isfinite(lo) && std::isfinite(hi) && lo <= hi);
  // 1e-9: a value that is a power of ten up to rounding of log10 stays on its decade.
  constexpr double kEps = 1e-9;
  int a = static_cast<int>(std::floor(lo + kEps));
  int b = static_cast<int>(std::ceil(hi - kEps));
  if (a == b) {
    --a;
    ++b;
    lo = a;
    hi = b;
  }
  DecadeAxis axis;
  if (b - a <= 2) {
    // Few decades: 1-2-5 steps, and the ends on the 1-2-5 values around the data, so that a
    // range like 0.4..2.5 does not waste most of the axis.
    std::vector<double> steps;
    for (int e = a; e <= b; ++e)
      for (const double m : {1.0, 2.0, 5.0})
        if (e < b || m == 1.0) steps.push_back(e + std::log10(m));
    std::size_t first = 0, last = steps.size() - 1;
    while (first + 1 < steps.size() && steps[first + 1] <= lo + kEps) ++first;
    while (last > first + 1 && steps[last - 1] >= hi - kEps) --last;
    axis.lo = steps[first];
    axis.hi = steps[last];
    for (std::size_t i = first; i <= last; ++i)
      axis.ticks.push_back({steps[i], decadeLabel(std::pow(10.0, steps[i]))});
    return axis;
  }
  const int stride = decadeStride(b - a);
  // Ends on multiples of the stride, so that both ends carry a tick.
  a = static_cast<int>(std::floor(static_cast<double>(a) / stride)) * stride;
  b = static_cast<int>(std::ceil(static_cast<double>(b) / stride)) * stride;
  axis.lo = a;
  axis.hi = b;
  for (int e = a; e <= b; e += stride)
    axis.ticks.push_back({static_cast<double>(e), decadeLabel(std::pow(10.0, e))});
  return axis;
}

LinePlot chartPlot(std::vector<Series> series, const ChartOptions& options) {
  static constexpr PointMarker kMarkers[] = {PointMarker::Circle, PointMarker::Square,
                                             PointMarker::Triangle};
  static constexpr LineDash kDashes[] = {LineDash::Solid, LineDash::Dashed, LineDash::Dotted};
  LinePlot plot;
  plot.title = options.title;
  plot.x_label = options.x_label;
  plot.y_label = options.y_label;
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
  for (std::size_t i = 0; i < series.size(); ++i) {
    Series& s = series[i];
    const std::size_t style = (i / kRobotColourCount) % 3;
    s.colour = static_cast<int>(i % kRobotColourCount);
    s.line = options.marks != ChartMarks::Points;
    s.dash = kDashes[style];
    s.marker = options.marks == ChartMarks::Lines ? PointMarker::None : kMarkers[style];
    if (options.marks == ChartMarks::LinesPoints) s.width_px = 1.5;
    for (const Vec2 p : s.points) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
      x_lo = std::min(x_lo, p.x);
      x_hi = std::max(x_hi, p.x);
      y_lo = std::min(y_lo, p.y);
      y_hi = std::max(y_hi, p.y);
    }
  }
  const bool has_data = x_lo <= x_hi;
  if (has_data) {
    // A margin of kPad of the data span beyond the extreme points, so that their markers are
    // not cut in half by the axes box; a linear y axis of data >= 0 still starts at 0.
    constexpr double kPad = 0.03;
    const double px = kPad * (x_hi > x_lo ? x_hi - x_lo : 1.0),
                 py = kPad * (y_hi > y_lo ? y_hi - y_lo : 1.0);
    setAxis(x_lo, x_hi, px, options.log_x, false, plot.x_min, plot.x_max, plot.x_ticks);
    setAxis(y_lo, y_hi, py, options.log_y, true, plot.y_min, plot.y_max, plot.y_ticks);
  }
  if (has_data) {
    // The legend's corner in the frame of the drawn axes: a linear y axis starts at 0 when all
    // y >= 0 (see LinePlot::y_min).
    const double y_from = !options.log_y && y_lo >= 0.0 ? 0.0 : y_lo;
    plot.legend = emptiestCorner(series, x_lo, x_hi, y_from, y_hi);
  }
  plot.series = std::move(series);
  return plot;
}

}  // namespace dc::render
