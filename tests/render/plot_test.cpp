#include "discoverage/render/plot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "discoverage/render/figures.hpp"
#include "image_checks.hpp"

namespace dc::render {
namespace {

TEST(NiceTicks, StepsAreOneTwoTwoAndAHalfOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(niceStep(0, 1000), 200);
  EXPECT_DOUBLE_EQ(niceStep(0, 1), 0.2);
  EXPECT_DOUBLE_EQ(niceStep(0, 12), 2.5);
  EXPECT_DOUBLE_EQ(niceStep(0, 180), 50);
  const std::vector<double> t = niceTicks(0, 1000);
  ASSERT_EQ(t.size(), 6u);
  EXPECT_DOUBLE_EQ(t.front(), 0);
  EXPECT_DOUBLE_EQ(t.back(), 1000);
  const std::vector<double> u = niceTicks(-0.3, 0.7);
  EXPECT_DOUBLE_EQ(u.front(), -0.2);
  for (double v : u) EXPECT_TRUE(v >= -0.3 && v <= 0.7);
  EXPECT_EQ(tickLabel(0.25, 0.05), "0.25");
  EXPECT_EQ(tickLabel(2000, 500), "2000");
  EXPECT_EQ(tickLabel(7.5, 2.5), "7.5");
  EXPECT_EQ(tickLabel(-1e-17, 0.1), "0");
}

LinePlot samplePlot() {
  LinePlot p;
  p.title = "sample";
  p.x_label = "iteration";
  p.y_label = "explored area [m²]";
  Series a;
  a.name = "a";
  a.points = {{0, 0}, {10, 5}, {20, 7}};
  Series b;
  b.name = "b";
  b.points = {{0, 1}, {10, 2}, {20, NAN}, {30, 9}};
  b.dash = LineDash::Dashed;
  p.series = {a, b};
  p.bands.push_back({"spread", {0, 10, 20}, {0, 1, 2}, {1, 6, 8}, 2, 0.25});
  p.markers.push_back({15, "here"});
  return p;
}

TEST(LinePlot, FilesHaveTheRequestedSize) {
  const PlotStyle style{640, 400, 14};
  const EncodedImage png = renderLinePlot(samplePlot(), ImageFormat::Png, style);
  ASSERT_TRUE(test::isPng(png.bytes));
  EXPECT_EQ(test::pngSize(png.bytes), std::make_pair(640, 400));
  const std::string svg = test::text(renderLinePlot(samplePlot(), ImageFormat::Svg, style).bytes);
  EXPECT_NE(svg.find("width=\"640px\""), std::string::npos);
  EXPECT_NE(svg.find("height=\"400px\""), std::string::npos);
  EXPECT_EQ(test::text(renderLinePlot(samplePlot(), ImageFormat::Pdf, style).bytes).rfind("%PDF", 0), 0u);
}

TEST(LinePlot, SameInputSameBytes) {
  for (ImageFormat f : {ImageFormat::Png, ImageFormat::Svg, ImageFormat::Pdf}) {
    const EncodedImage a = renderLinePlot(samplePlot(), f);
    const EncodedImage b = renderLinePlot(samplePlot(), f);
    EXPECT_EQ(a.bytes, b.bytes) << extension(f);
  }
}

TEST(LinePlot, SeriesColourReachesThePixels) {
  LinePlot p;
  Series s;
  s.name = "thick";
  s.points = {{0, 0.5}, {1, 0.5}};
  s.colour = 1;
  s.width_px = 6;
  p.series = {s};
  p.y_min = 0;
  p.y_max = 1;
  const Raster r = test::decodePng(renderLinePlot(p, ImageFormat::Png, {400, 300, 12}).bytes);
  // A horizontal line at half height: the column in the middle has the series colour somewhere.
  int hits = 0;
  for (int y = 0; y < r.height; ++y) hits += r.at(r.width / 2, y) == toHex(robotColour(1));
  EXPECT_GE(hits, 3);
}

TEST(Figures, ProgressPlotHasRunsAndOneOptimum) {
  std::vector<IterationMetrics> m(5);
  for (int k = 0; k < 5; ++k) m[k] = {k, 1.0 + k, 0.1 * k, 1.0 + 2 * k, 0, 0, 0.1 * k};
  const std::vector<ProgressRun> runs = {{"discoverage", m}, {"mindist", m}};
  const LinePlot p = progressPlot(runs);
  ASSERT_EQ(p.series.size(), 3u);
  EXPECT_EQ(p.series[0].name, "theoretical optimum");
  EXPECT_EQ(p.series[0].points[4].y, 9.0);
  EXPECT_EQ(p.series[1].name, "discoverage");
  EXPECT_EQ(p.series[2].points[4].y, 5.0);
}

TEST(Figures, ObjectivePlotSpansMinusPiToPiWithTheChosenHeading) {
  const std::vector<HeadingTerm> terms = {{0.5, 1.0}, {-2.0, 0.5}};
  const LinePlot p = objectivePlot(terms, 0.5, 0.5);
  ASSERT_EQ(p.series.size(), 1u);
  EXPECT_DOUBLE_EQ(p.series[0].points.front().x, -std::numbers::pi);
  EXPECT_DOUBLE_EQ(p.series[0].points.back().x, std::numbers::pi);
  ASSERT_EQ(p.markers.size(), 1u);
  EXPECT_EQ(p.markers[0].x, 0.5);
  double best = -1, best_x = 0;
  for (Vec2 q : p.series[0].points)
    if (q.y > best) best = q.y, best_x = q.x;
  EXPECT_NEAR(best_x, 0.5, 0.01);
  EXPECT_TRUE(test::isPng(renderLinePlot(p, ImageFormat::Png).bytes));
}

}  // namespace
}  // namespace dc::render
