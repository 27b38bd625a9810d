#include "discoverage/render/chart.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "image_checks.hpp"

namespace dc::render {
namespace {

std::vector<std::string> labels(const std::vector<Tick>& ticks) {
  std::vector<std::string> out;
  for (const Tick& t : ticks) out.push_back(t.label);
  return out;
}

TEST(DecadeLabel, PlainDecimalsThenSiSuffixesThenExponents) {
  EXPECT_EQ(decadeLabel(1), "1");
  EXPECT_EQ(decadeLabel(10), "10");
  EXPECT_EQ(decadeLabel(500), "500");
  EXPECT_EQ(decadeLabel(1000), "1k");
  EXPECT_EQ(decadeLabel(20000), "20k");
  EXPECT_EQ(decadeLabel(1e5), "100k");
  EXPECT_EQ(decadeLabel(1e6), "1M");
  EXPECT_EQ(decadeLabel(5e9), "5G");
  EXPECT_EQ(decadeLabel(1e14), "100T");
  EXPECT_EQ(decadeLabel(1e15), "1e15");
  EXPECT_EQ(decadeLabel(0.1), "0.1");
  EXPECT_EQ(decadeLabel(0.002), "0.002");
  EXPECT_EQ(decadeLabel(1e-4), "1e-4");
  EXPECT_EQ(decadeLabel(std::pow(10.0, 7)), "10M");  // pow's rounding does not matter
}

TEST(TickLabel, ExtremeMagnitudesUseAnExponent) {
  EXPECT_EQ(tickLabel(1.5e45, 5e44), "1.5e45");
  EXPECT_EQ(tickLabel(2e45, 5e44), "2e45");
  EXPECT_EQ(tickLabel(-3e12, 1e12), "-3e12");
  EXPECT_EQ(tickLabel(2.5e-9, 5e-10), "2.5e-9");
  EXPECT_EQ(tickLabel(0.0, 5e-10), "0");
  EXPECT_EQ(tickLabel(1e-46, 5e44), "0");
  EXPECT_EQ(tickLabel(999999999999.0, 1.0), "999999999999");  // below 1e12: fixed as before
  // Extreme data still lay out in a small picture (long fixed labels would not fit).
  for (const double scale : {1e45, 1e-45}) {
    Series s;
    s.points = {{1, scale}, {2, 3 * scale}};
    const EncodedImage png = renderLinePlot(chartPlot({s}, {}), ImageFormat::Png, {200, 200, 15.0});
    EXPECT_EQ(test::pngSize(png.bytes), std::make_pair(200, 200));
  }
}

TEST(DecadeAxis, WholeDecadesWithATickAtEachPower) {
  const DecadeAxis a = decadeAxis(std::log10(3.0), std::log10(4000.0));
  EXPECT_EQ(a.lo, 0.0);
  EXPECT_EQ(a.hi, 4.0);
  EXPECT_EQ(labels(a.ticks), (std::vector<std::string>{"1", "10", "100", "1k", "10k"}));
  for (std::size_t i = 0; i < a.ticks.size(); ++i)
    EXPECT_DOUBLE_EQ(a.ticks[i].value, static_cast<double>(i));
  // Exact powers of ten stay on their decade.
  const DecadeAxis b = decadeAxis(std::log10(10.0), std::log10(10000.0));
  EXPECT_EQ(b.lo, 1.0);
  EXPECT_EQ(b.hi, 4.0);
}

TEST(DecadeAxis, FewDecadesStepOneTwoFiveWithEndsAroundTheData) {
  const DecadeAxis a = decadeAxis(std::log10(2.0), std::log10(7.0));
  EXPECT_EQ(labels(a.ticks), (std::vector<std::string>{"2", "5", "10"}));
  EXPECT_DOUBLE_EQ(a.lo, std::log10(2.0));
  EXPECT_DOUBLE_EQ(a.hi, 1.0);
  const DecadeAxis b = decadeAxis(std::log10(0.4), std::log10(2.5));
  EXPECT_EQ(labels(b.ticks), (std::vector<std::string>{"0.2", "0.5", "1", "2", "5"}));
  const DecadeAxis c = decadeAxis(std::log10(1.0), std::log10(100.0));
  EXPECT_EQ(labels(c.ticks), (std::vector<std::string>{"1", "2", "5", "10", "20", "50", "100"}));
  // A single power of ten: one decade either side.
  const DecadeAxis d = decadeAxis(2.0, 2.0);
  EXPECT_EQ(d.lo, 1.0);
  EXPECT_EQ(d.hi, 3.0);
  EXPECT_EQ(labels(d.ticks).front(), "10");
  EXPECT_EQ(labels(d.ticks).back(), "1k");
  for (const DecadeAxis& x : {a, b, c, d})
    for (std::size_t i = 1; i < x.ticks.size(); ++i)
      EXPECT_LT(x.ticks[i - 1].value, x.ticks[i].value);
}

TEST(DecadeAxis, ManyDecadesTickEveryFewPowers) {
  const DecadeAxis a = decadeAxis(-3.0, 14.0);  // 17 decades: every 3rd power, ends aligned
  EXPECT_EQ(a.lo, -3.0);
  EXPECT_EQ(a.hi, 15.0);
  EXPECT_EQ(labels(a.ticks),
            (std::vector<std::string>{"0.001", "1", "1k", "1M", "1G", "1T", "1e15"}));
  const DecadeAxis b = decadeAxis(0.0, 100.0);
  EXPECT_LE(b.ticks.size(), 9u);
}

TEST(ChartPlot, StylesDifferForEighteenSeries) {
  std::vector<Series> series(18);
  for (std::size_t i = 0; i < series.size(); ++i)
    series[i].points = {{0, double(i)}, {1, double(i) + 1}};
  const LinePlot p = chartPlot(series, {});
  ASSERT_EQ(p.series.size(), 18u);
  for (std::size_t i = 0; i < 18; ++i)
    for (std::size_t j = i + 1; j < 18; ++j) {
      const Series &a = p.series[i], &b = p.series[j];
      EXPECT_FALSE(a.colour == b.colour && a.dash == b.dash) << i << " " << j;
      EXPECT_FALSE(a.colour == b.colour && a.marker == b.marker) << i << " " << j;
    }
  EXPECT_TRUE(p.x_ticks.empty());  // linear axes: nice ticks
  EXPECT_DOUBLE_EQ(*p.x_min, -0.03);
  EXPECT_DOUBLE_EQ(*p.x_max, 1.03);
  EXPECT_EQ(*p.y_min, 0.0);  // all y >= 0
  EXPECT_DOUBLE_EQ(*p.y_max, 18.0 + 0.03 * 18.0);
}

TEST(ChartPlot, MarksAndLogAxes) {
  Series s;
  s.points = {{0, 1}, {2, 3}};  // log10 of 1..100 and 10..1000
  ChartOptions o;
  o.marks = ChartMarks::Points;
  o.log_x = true;
  o.log_y = true;
  o.title = "t";
  o.x_label = "x";
  const LinePlot p = chartPlot({s}, o);
  EXPECT_FALSE(p.series[0].line);
  EXPECT_EQ(p.series[0].marker, PointMarker::Circle);
  EXPECT_DOUBLE_EQ(*p.x_min, -0.06);  // 3 % margin beyond the points at exact powers
  EXPECT_DOUBLE_EQ(*p.x_max, 2.06);
  EXPECT_EQ(labels(p.x_ticks), (std::vector<std::string>{"1", "2", "5", "10", "20", "50", "100"}));
  EXPECT_EQ(labels(p.y_ticks),
            (std::vector<std::string>{"10", "20", "50", "100", "200", "500", "1k"}));
  EXPECT_EQ(p.title, "t");
  EXPECT_EQ(p.x_label, "x");
  o.marks = ChartMarks::Lines;
  EXPECT_EQ(chartPlot({s}, o).series[0].marker, PointMarker::None);
  EXPECT_TRUE(chartPlot({s}, o).series[0].line);
}

TEST(ChartPlot, LegendGoesToTheEmptiestCorner) {
  Series rising;
  rising.name = "r";
  rising.points = {{0, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 4}};
  EXPECT_EQ(chartPlot({rising}, {}).legend, LegendPlace::TopLeft);
  Series falling = rising;
  falling.points = {{0, 4}, {1, 3}, {2, 2}, {3, 1}, {4, 0}};
  EXPECT_EQ(chartPlot({falling}, {}).legend, LegendPlace::TopRight);
}

// Pixels of the exact series colour in a picture of one unnamed series (no legend sample).
int colourPixels(const Series& s) {
  LinePlot p;
  p.series = {s};
  p.x_min = 0;
  p.x_max = 2;
  p.y_min = 0;
  p.y_max = 1;
  const Raster r = test::decodePng(renderLinePlot(p, ImageFormat::Png, {400, 300, 12}).bytes);
  int hits = 0;
  for (const std::uint32_t v : r.argb) hits += v == toHex(robotColour(2));
  return hits;
}

TEST(SeriesMarkers, MarkersWithAndWithoutTheLineReachThePixels) {
  Series s;
  s.points = {{0.5, 0.5}, {1.0, 0.5}, {1.5, 0.5}};
  s.colour = 2;
  const int line = colourPixels(s);
  s.line = false;
  EXPECT_EQ(colourPixels(s), 0);  // neither line nor marker
  for (const PointMarker m : {PointMarker::Circle, PointMarker::Square, PointMarker::Triangle}) {
    s.marker = m;
    s.line = false;
    const int markers = colourPixels(s);
    EXPECT_GT(markers, 3 * 10);
    EXPECT_LT(markers, line);
    s.line = true;
    EXPECT_GT(colourPixels(s), line);
  }
}

TEST(ChartPlot, RendersAtTheRequestedSizeEvenSmall) {
  Series s;
  s.name = "a fairly long series name=value, other=value";
  s.points = {{0, 0}, {1, 100000}};
  ChartOptions o;
  o.title = "a title";
  o.x_label = "x";
  o.y_label = "y";
  for (const auto& [w, h] : {std::pair{200, 200}, std::pair{1200, 300}}) {
    const EncodedImage png = renderLinePlot(chartPlot({s}, o), ImageFormat::Png, {w, h, 15.0});
    ASSERT_TRUE(test::isPng(png.bytes));
    EXPECT_EQ(test::pngSize(png.bytes), std::make_pair(w, h));
  }
}

}  // namespace
}  // namespace dc::render
