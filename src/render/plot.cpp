#include "discoverage/render/plot.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <limits>

#include "canvas.hpp"

namespace dc::render {
namespace {

using detail::setColour;

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool valid() const { return lo <= hi; }
};

// Axis ends: fixed ends as given, otherwise the data range widened to whole tick steps.
Range axisRange(Range data, std::optional<double> fixed_lo, std::optional<double> fixed_hi,
                bool from_zero, bool has_custom_ticks) {
  if (!data.valid()) data = {0.0, 1.0};
  if (from_zero && data.lo >= 0.0) data.lo = 0.0;
  if (fixed_lo) data.lo = *fixed_lo;
  if (fixed_hi) data.hi = *fixed_hi;
  if (!(data.hi > data.lo)) {
    const double w = std::max(1.0, std::abs(data.lo) * 0.1);
    data.lo -= w;
    data.hi += w;
    if (from_zero && data.lo < 0.0 && !fixed_lo) data.lo = 0.0;
  }
  if (!has_custom_ticks) {
    const double step = niceStep(data.lo, data.hi);
    if (!fixed_lo) data.lo = std::floor(data.lo / step + 1e-9) * step;
    if (!fixed_hi) data.hi = std::ceil(data.hi / step - 1e-9) * step;
  }
  return data;
}

std::vector<Tick> makeTicks(const std::vector<Tick>& custom, Range r) {
  if (!custom.empty()) return custom;
  const double step = niceStep(r.lo, r.hi);
  std::vector<Tick> out;
  for (double v : niceTicks(r.lo, r.hi)) out.push_back({v, tickLabel(v, step)});
  return out;
}

Rgb seriesColour(const Series& s, int& next_auto) {
  if (s.rgb) return *s.rgb;
  if (s.colour >= 0) return robotColour(s.colour);
  return robotColour(next_auto++);
}

void setDash(cairo_t* cr, LineDash dash, double width) {
  switch (dash) {
    case LineDash::Solid: cairo_set_dash(cr, nullptr, 0, 0.0); break;
    case LineDash::Dashed: {
      const double d[] = {6.0 * std::max(1.0, width / 2), 4.0 * std::max(1.0, width / 2)};
      cairo_set_dash(cr, d, 2, 0.0);
      break;
    }
    case LineDash::Dotted: {
      const double d[] = {1.0, 3.0 + width};
      cairo_set_dash(cr, d, 2, 0.0);
      break;
    }
  }
}

std::vector<std::string_view> lines(std::string_view text) {
  std::vector<std::string_view> out;
  std::size_t pos = 0;
  while (true) {
    const std::size_t nl = text.find('\n', pos);
    out.push_back(text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos));
    if (nl == std::string_view::npos) return out;
    pos = nl + 1;
  }
}

// Adds a closed marker outline centred at (X, Y) [px] to the current path.
void markerPath(cairo_t* cr, PointMarker m, double X, double Y, double size) {
  switch (m) {
    case PointMarker::None: return;
    case PointMarker::Circle:
      cairo_new_sub_path(cr);
      cairo_arc(cr, X, Y, size, 0.0, 6.283185307179586);
      return;
    case PointMarker::Square:
      cairo_rectangle(cr, X - size, Y - size, 2 * size, 2 * size);
      return;
    case PointMarker::Triangle: {
      // A triangle with the circle's radius looks smaller than the circle; 1.3 evens them out.
      const double r = 1.3 * size;
      cairo_move_to(cr, X, Y - r);
      cairo_line_to(cr, X + 0.866 * r, Y + 0.5 * r);
      cairo_line_to(cr, X - 0.866 * r, Y + 0.5 * r);
      cairo_close_path(cr);
      return;
    }
  }
}

void drawBox(cairo_t* cr, const Box& b, const auto& px, const auto& py) {
  if (!std::isfinite(b.median)) return;
  const Rgb c = robotColour(b.colour);
  const double x0 = px(b.x - b.width / 2), x1 = px(b.x + b.width / 2), xm = px(b.x);
  const double cap = (x1 - x0) / 4;
  // Whiskers first, so that the box covers their ends.
  setColour(cr, c);
  cairo_set_line_width(cr, 1.5);
  cairo_move_to(cr, xm, py(b.q3));
  cairo_line_to(cr, xm, py(b.whisker_high));
  cairo_move_to(cr, xm - cap, py(b.whisker_high));
  cairo_line_to(cr, xm + cap, py(b.whisker_high));
  cairo_move_to(cr, xm, py(b.q1));
  cairo_line_to(cr, xm, py(b.whisker_low));
  cairo_move_to(cr, xm - cap, py(b.whisker_low));
  cairo_line_to(cr, xm + cap, py(b.whisker_low));
  cairo_stroke(cr);
  const double top = py(b.q3), bottom = py(b.q1);
  cairo_rectangle(cr, x0, top, x1 - x0, std::max(bottom - top, 1.0));
  setColour(cr, boxFill(b.colour));
  cairo_fill_preserve(cr);
  setColour(cr, c);
  cairo_stroke(cr);
  cairo_set_line_width(cr, 3.0);
  cairo_move_to(cr, x0, py(b.median));
  cairo_line_to(cr, x1, py(b.median));
  cairo_stroke(cr);
  cairo_set_line_width(cr, 1.5);
  for (const double o : b.outliers) {
    cairo_new_sub_path(cr);
    cairo_arc(cr, xm, py(o), 3.0, 0.0, 6.283185307179586);
  }
  cairo_stroke(cr);
}

// The axes box [px] and the data ranges it shows.
struct Frame {
  double left = 0.0, right = 0.0, top = 0.0, bottom = 0.0;
  Range x, y;
  double tick_line = 0.0;  // line spacing of multi-line tick labels [px]
  double px(double v) const { return left + (v - x.lo) / (x.hi - x.lo) * (right - left); }
  double py(double v) const { return bottom - (v - y.lo) / (y.hi - y.lo) * (bottom - top); }
};

// The data extent of everything the plot draws: series, bands, markers and boxes.
void dataRanges(const LinePlot& plot, Range& xr, Range& yr) {
  for (const Series& s : plot.series)
    for (Vec2 p : s.points) {
      xr.add(p.x);
      yr.add(p.y);
    }
  for (const Band& b : plot.bands) {
    for (double v : b.x) xr.add(v);
    for (double v : b.lower) yr.add(v);
    for (double v : b.upper) yr.add(v);
  }
  for (const Marker& m : plot.markers) xr.add(m.x);
  Range box_y;
  for (const Box& b : plot.boxes) {
    if (!std::isfinite(b.median)) continue;
    xr.add(b.x - b.width / 2);
    xr.add(b.x + b.width / 2);
    for (double v : {b.whisker_low, b.whisker_high, b.q1, b.q3}) box_y.add(v);
    for (double v : b.outliers) box_y.add(v);
  }
  if (box_y.valid()) {
    // A little headroom, so that a whisker cap or outlier circle at the extreme is not cut in
    // half by the axes box when the extreme is a round number.
    const double margin = 0.03 * std::max(box_y.hi - box_y.lo, std::abs(box_y.hi) * 0.1);
    yr.add(box_y.hi + margin);
    yr.add(box_y.lo >= 0.0 && plot.y_from_zero ? std::max(0.0, box_y.lo - margin) : box_y.lo - margin);
  }
}

// The axes box from the text sizes, so that no label is clipped whatever its length.
Frame layoutFrame(cairo_t* cr, const LinePlot& plot, const PlotStyle& style, Range x, Range y,
                  const std::vector<Tick>& xt, const std::vector<Tick>& yt) {
  const double font = style.font_px;
  const double pad = 0.8 * font;
  detail::setFont(cr, font * 0.9);
  double ytick_w = 0.0;
  for (const Tick& t : yt) ytick_w = std::max(ytick_w, detail::measure(cr, t.label).width);
  const double tick_h = detail::measure(cr, "0").ascent;
  const double tick_line = tick_h * 1.5;
  double last_xtick_half = 0.0;
  std::size_t xtick_lines = 1;
  for (const Tick& t : xt) xtick_lines = std::max(xtick_lines, lines(t.label).size());
  if (!xt.empty()) {
    for (std::string_view l : lines(xt.back().label))
      last_xtick_half = std::max(last_xtick_half, detail::measure(cr, l).width / 2.0);
    // A last tick inside the axis (categories) only needs the part of its label that overhangs.
    const double inside = (x.hi - xt.back().value) / (x.hi - x.lo);
    if (inside > 0.0)
      last_xtick_half -= 0.9 * inside * (style.width - 2.0 * pad - ytick_w - font * 2.0);
  }
  const double title_h = plot.title.empty() ? 0.0 : font * 1.2 + pad;
  const double left = pad + (plot.y_label.empty() ? 0.0 : font * 1.3) + ytick_w + 8.0;
  const double right = style.width - pad - std::max(8.0, last_xtick_half);
  const double top = pad + title_h + 0.4 * font;
  const double bottom =
      style.height - pad - (plot.x_label.empty() ? 0.0 : font * 1.4) - tick_h - 10.0 -
      tick_line * static_cast<double>(xtick_lines - 1);
  assert(right > left && bottom > top);
  return Frame{left, right, top, bottom, x, y, tick_line};
}

void drawGridAndTicks(cairo_t* cr, const Frame& f, const std::vector<Tick>& xt,
                      const std::vector<Tick>& yt) {
  const double tick_line = f.tick_line;
  const double left = f.left, right = f.right, top = f.top, bottom = f.bottom;
  auto px = [&f](double v) { return f.px(v); };
  auto py = [&f](double v) { return f.py(v); };
  cairo_set_line_width(cr, 1.0);
  setColour(cr, colours::kGridLine);
  for (const Tick& t : xt) {
    const double X = std::round(px(t.value)) + 0.5;
    cairo_move_to(cr, X, top);
    cairo_line_to(cr, X, bottom);
  }
  for (const Tick& t : yt) {
    const double Y = std::round(py(t.value)) + 0.5;
    cairo_move_to(cr, left, Y);
    cairo_line_to(cr, right, Y);
  }
  cairo_stroke(cr);
  setColour(cr, colours::kInk);
  for (const Tick& t : xt) {
    const double X = std::round(px(t.value)) + 0.5;
    cairo_move_to(cr, X, bottom);
    cairo_line_to(cr, X, bottom + 5.0);
    cairo_stroke(cr);
    double line_y = bottom + 7.0;
    for (std::string_view l : lines(t.label)) {
      detail::drawText(cr, l, X, line_y, 0.5, 0.0);
      line_y += tick_line;
    }
  }
  for (const Tick& t : yt) {
    const double Y = std::round(py(t.value)) + 0.5;
    cairo_move_to(cr, left - 5.0, Y);
    cairo_line_to(cr, left, Y);
    cairo_stroke(cr);
    detail::drawText(cr, t.label, left - 7.0, Y, 1.0, 0.5);
  }

}

// Bands, boxes, series and vertical markers, clipped to the axes box; returns the series colours.
std::vector<Rgb> drawData(cairo_t* cr, const LinePlot& plot, const Frame& f, double font) {
  const double left = f.left, right = f.right, top = f.top, bottom = f.bottom;
  auto px = [&f](double v) { return f.px(v); };
  auto py = [&f](double v) { return f.py(v); };
  cairo_save(cr);
  cairo_rectangle(cr, left, top, right - left, bottom - top);
  cairo_clip(cr);
  for (const Band& b : plot.bands) {
    assert(b.x.size() == b.lower.size() && b.x.size() == b.upper.size());
    if (b.x.empty()) continue;
    for (std::size_t i = 0; i < b.x.size(); ++i) cairo_line_to(cr, px(b.x[i]), py(b.upper[i]));
    for (std::size_t i = b.x.size(); i-- > 0;) cairo_line_to(cr, px(b.x[i]), py(b.lower[i]));
    cairo_close_path(cr);
    setColour(cr, robotColour(b.colour), b.opacity);
    cairo_fill(cr);
  }
  for (const Box& b : plot.boxes) drawBox(cr, b, px, py);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  int next_auto = 0;
  std::vector<Rgb> series_rgb;
  for (const Series& s : plot.series) {
    const Rgb c = seriesColour(s, next_auto);
    series_rgb.push_back(c);
    bool pen = false;
    for (Vec2 p : s.points) {
      if (!std::isfinite(p.y) || !std::isfinite(p.x)) {
        pen = false;
        continue;
      }
      if (pen) {
        cairo_line_to(cr, px(p.x), py(p.y));
      } else {
        cairo_move_to(cr, px(p.x), py(p.y));
      }
      pen = true;
    }
    setColour(cr, c);
    cairo_set_line_width(cr, s.width_px);
    setDash(cr, s.dash, s.width_px);
    if (s.line)
      cairo_stroke(cr);
    else
      cairo_new_path(cr);
    if (s.marker != PointMarker::None) {
      for (Vec2 p : s.points)
        if (std::isfinite(p.x) && std::isfinite(p.y)) markerPath(cr, s.marker, px(p.x), py(p.y), s.marker_px);
      cairo_fill(cr);
    }
  }
  cairo_set_dash(cr, nullptr, 0, 0.0);
  detail::setFont(cr, font * 0.85);
  for (const Marker& m : plot.markers) {
    const double X = px(m.x);
    setColour(cr, m.rgb);
    cairo_set_line_width(cr, 1.5);
    const double d[] = {4.0, 3.0};
    cairo_set_dash(cr, d, 2, 0.0);
    cairo_move_to(cr, X, top);
    cairo_line_to(cr, X, bottom);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
    if (!m.label.empty()) {
      const double w = detail::measure(cr, m.label).width;
      const bool fits_right = X + 5.0 + w < right - 4.0;
      detail::drawText(cr, m.label, fits_right ? X + 5.0 : X - 5.0, top + 6.0, fits_right ? 0.0 : 1.0, 0.0);
    }
  }
  cairo_restore(cr);

  return series_rgb;
}

void drawLegend(cairo_t* cr, const LinePlot& plot, const Frame& f, double font,
                const std::vector<Rgb>& series_rgb) {
  const double left = f.left, right = f.right, top = f.top, bottom = f.bottom;
  struct Entry {
    std::string name;
    Rgb rgb;
    LineDash dash;
    double width;
    bool band;
    double opacity;
    PointMarker marker = PointMarker::None;
    double marker_px = 0.0;
    bool line = true;
  };
  std::vector<Entry> entries;
  for (const Band& b : plot.bands)
    if (!b.name.empty()) entries.push_back({b.name, robotColour(b.colour), LineDash::Solid, 0.0, true, b.opacity});
  for (std::size_t i = 0; i < plot.series.size(); ++i)
    if (!plot.series[i].name.empty())
      entries.push_back({plot.series[i].name, series_rgb[i], plot.series[i].dash, plot.series[i].width_px, false, 1.0,
                         plot.series[i].marker, plot.series[i].marker_px, plot.series[i].line});
  if (entries.empty()) return;
  detail::setFont(cr, font * 0.9);
  const double row = font * 1.4, sample = font * 2.2, inner = font * 0.6;
  double name_w = 0.0;
  for (const Entry& e : entries) name_w = std::max(name_w, detail::measure(cr, e.name).width);
  const double bw = inner * 2 + sample + 8.0 + name_w;
  const double bh = inner * 2 + row * static_cast<double>(entries.size()) - (row - font);
  const bool at_left = plot.legend == LegendPlace::TopLeft || plot.legend == LegendPlace::BottomLeft;
  const bool at_top = plot.legend == LegendPlace::TopLeft || plot.legend == LegendPlace::TopRight;
  const double bx = at_left ? left + 10.0 : right - 10.0 - bw;
  const double by = at_top ? top + 10.0 : bottom - 10.0 - bh;
  cairo_rectangle(cr, std::round(bx) + 0.5, std::round(by) + 0.5, std::round(bw), std::round(bh));
  setColour(cr, colours::kBackground, 0.92);
  cairo_fill_preserve(cr);
  setColour(cr, colours::kInk, 0.6);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Entry& e = entries[i];
    const double cy = by + inner + font / 2.0 + row * static_cast<double>(i);
    const double sx = bx + inner;
    if (e.band) {
      cairo_rectangle(cr, sx, cy - font * 0.35, sample, font * 0.7);
      setColour(cr, e.rgb, e.opacity);
      cairo_fill(cr);
    } else {
      setColour(cr, e.rgb);
      if (e.line) {
        cairo_move_to(cr, sx, cy);
        cairo_line_to(cr, sx + sample, cy);
        cairo_set_line_width(cr, e.width);
        setDash(cr, e.dash, e.width);
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0.0);
      }
      if (e.marker != PointMarker::None) {
        markerPath(cr, e.marker, sx + sample / 2, cy, e.marker_px);
        cairo_fill(cr);
      }
    }
    setColour(cr, colours::kInk);
    detail::drawText(cr, e.name, sx + sample + 8.0, cy, 0.0, 0.5);
  }
}

void draw(cairo_t* cr, const LinePlot& plot, const PlotStyle& style) {
  const double font = style.font_px;
  const double pad = 0.8 * font;
  Range xr, yr;
  dataRanges(plot, xr, yr);
  const Range x = axisRange(xr, plot.x_min, plot.x_max, false, !plot.x_ticks.empty());
  const Range y = axisRange(yr, plot.y_min, plot.y_max, plot.y_from_zero, !plot.y_ticks.empty());
  const std::vector<Tick> xt = makeTicks(plot.x_ticks, x);
  const std::vector<Tick> yt = makeTicks(plot.y_ticks, y);

  const Frame f = layoutFrame(cr, plot, style, x, y, xt, yt);
  drawGridAndTicks(cr, f, xt, yt);
  const std::vector<Rgb> series_rgb = drawData(cr, plot, f, font);
  const double left = f.left, right = f.right, top = f.top, bottom = f.bottom;

  setColour(cr, colours::kInk);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, std::round(left) + 0.5, std::round(top) + 0.5, std::round(right - left),
                  std::round(bottom - top));
  cairo_stroke(cr);

  // Labels and title.
  detail::setFont(cr, font);
  if (!plot.x_label.empty())
    detail::drawText(cr, plot.x_label, (left + right) / 2.0, style.height - pad, 0.5, 1.0);
  if (!plot.y_label.empty()) detail::drawTextVertical(cr, plot.y_label, pad + font * 0.5, (top + bottom) / 2.0);
  if (!plot.title.empty()) {
    detail::setFont(cr, font * 1.15, true);
    detail::drawText(cr, plot.title, (left + right) / 2.0, pad, 0.5, 0.0);
  }

  drawLegend(cr, plot, f, font, series_rgb);
}

}  // namespace

double niceStep(double lo, double hi, int target) {
  assert(std::isfinite(lo) && std::isfinite(hi) && lo < hi && target >= 2);
  const double raw = (hi - lo) / (target - 1);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * p >= raw * (1.0 - 1e-9)) return m * p;
  return 10.0 * p;
}

std::vector<double> niceTicks(double lo, double hi, int target) {
  const double step = niceStep(lo, hi, target);
  std::vector<double> out;
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + step * 1e-9; k += 1.0) {
    const double v = k * step;
    out.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  }
  return out;
}

std::string tickLabel(double value, double step) {
  if (std::abs(value) < step * 1e-9) return "0";
  if (step < 1e-6 || std::abs(value) >= 1e12) {
    // Fixed notation would need more than 9 decimals or a dozen digits: mantissa and exponent,
    // with as many mantissa digits as the step needs ("1.5e45", "2e-9").
    const int exponent = static_cast<int>(std::floor(std::log10(std::abs(value))));
    const int digits = std::clamp(exponent - static_cast<int>(std::floor(std::log10(step) + 1e-9)), 0, 15);
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.*e", digits, value);
    std::string text = buf;
    const std::size_t e = text.find('e');
    std::string mantissa = text.substr(0, e);
    if (mantissa.find('.') != std::string::npos) {
      while (mantissa.back() == '0') mantissa.pop_back();
      if (mantissa.back() == '.') mantissa.pop_back();
    }
    return mantissa + "e" + std::to_string(std::stoi(text.substr(e + 1)));
  }
  int decimals = 0;
  while (decimals < 9 && std::abs(step * std::pow(10.0, decimals) - std::round(step * std::pow(10.0, decimals))) >
                             1e-6 * std::pow(10.0, decimals))
    ++decimals;
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  const std::string_view s = buf;
  if (s.find_first_not_of("-0.") == std::string_view::npos) return "0";  // no "-0"
  return std::string(s);
}

Rgb boxFill(int colour) {
  return mix(robotColour(colour), hexColour(colours::kBackground), 0.65);
}

EncodedImage renderLinePlot(const LinePlot& plot, ImageFormat format, const PlotStyle& style) {
  detail::Canvas canvas(format, style.width, style.height);
  draw(canvas.cr(), plot, style);
  return canvas.finish();
}

}  // namespace dc::render
