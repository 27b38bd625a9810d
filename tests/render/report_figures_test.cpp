#include "discoverage/render/report_figures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "image_checks.hpp"

namespace dc::render {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Where {
  int count = 0;
  double mean_x = 0.0, mean_y = 0.0;
};
// Cairo may round a colour's channels differently from toHex(): within 2 of 255 counts as equal.
bool near(std::uint32_t a, std::uint32_t b) {
  for (int shift : {0, 8, 16}) {
    const int d = static_cast<int>((a >> shift) & 0xFF) - static_cast<int>((b >> shift) & 0xFF);
    if (d < -2 || d > 2) return false;
  }
  return true;
}

Where find(const Raster& r, std::uint32_t colour) {
  Where w;
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x)
      if (near(r.at(x, y), colour)) {
        ++w.count;
        w.mean_x += x;
        w.mean_y += y;
      }
  if (w.count > 0) {
    w.mean_x /= w.count;
    w.mean_y /= w.count;
  }
  return w;
}

StrategyBox box(std::string name, std::vector<double> values) {
  return {std::move(name), boxStatistics(values)};
}

TEST(BoxPlot, BoxesLandWhereTheirDataIsInTheirColours) {
  // Strategy 0 low (lower half of the axes, left), strategy 1 high (upper half, right).
  const std::vector<StrategyBox> boxes = {box("low", {0.1, 0.15, 0.2, 0.25, 0.3, kNaN}),
                                          box("high", {0.7, 0.75, 0.8, 0.85, 0.9})};
  LinePlot p = boxPlot(boxes, "title", "iterations");
  p.y_min = 0.0;
  p.y_max = 1.0;
  const EncodedImage png = renderLinePlot(p, ImageFormat::Png, {600, 400, 12});
  ASSERT_TRUE(test::isPng(png.bytes));
  EXPECT_EQ(test::pngSize(png.bytes), std::make_pair(600, 400));
  const Raster r = test::decodePng(png.bytes);
  const Where low = find(r, toHex(boxFill(0))), high = find(r, toHex(boxFill(1)));
  ASSERT_GT(low.count, 200);
  ASSERT_GT(high.count, 200);
  EXPECT_LT(low.mean_x, r.width / 2.0);
  EXPECT_GT(low.mean_y, r.height / 2.0);  // rows count from the top
  EXPECT_GT(high.mean_x, r.width / 2.0);
  EXPECT_LT(high.mean_y, r.height / 2.0);
  // The median lines and outlines are in the strategy colours themselves.
  const Where low_line = find(r, toHex(robotColour(0)));
  EXPECT_GT(low_line.count, 50);
  EXPECT_LT(low_line.mean_x, r.width / 2.0);
  EXPECT_GT(find(r, toHex(robotColour(1))).count, 50);
}

TEST(BoxPlot, TheYAxisFollowsTheDataNotZero) {
  // Values a few percent apart around 20 000: the box must fill a good part of the height.
  const std::vector<StrategyBox> boxes = {box("one", {20000, 20200, 20400, 20600, 20800})};
  const LinePlot p = boxPlot(boxes, "title", "iterations");
  const Raster r = test::decodePng(renderLinePlot(p, ImageFormat::Png, {600, 400, 12}).bytes);
  const Where fill = find(r, toHex(boxFill(0)));
  int top = r.height, bottom = -1;
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x)
      if (near(r.at(x, y), toHex(boxFill(0)))) {
        top = std::min(top, y);
        bottom = std::max(bottom, y);
      }
  ASSERT_GT(fill.count, 0);
  EXPECT_GT(bottom - top, r.height / 5) << "box rows " << top << ".." << bottom;
}

TEST(BoxPlot, TicksCountTheRunsWithAValueAndEmptyCategoriesHaveNoBox) {
  const std::vector<StrategyBox> boxes = {box("a", {1, 2, kNaN, 4}), box("b", {kNaN, kNaN})};
  const LinePlot p = boxPlot(boxes, "t", "y");
  ASSERT_EQ(p.x_ticks.size(), 2u);
  EXPECT_EQ(p.x_ticks[0].label, "a\nn = 3 of 4");
  EXPECT_EQ(p.x_ticks[1].label, "b\nn = 0 of 2");
  ASSERT_EQ(p.boxes.size(), 1u);
  EXPECT_DOUBLE_EQ(p.boxes[0].median, 2.0);
  EXPECT_NE(p.x_label.find("1.5 IQR"), std::string::npos);
  EXPECT_TRUE(test::isPng(renderLinePlot(p, ImageFormat::Png).bytes));
  // Nothing at all to draw still gives a picture.
  const std::vector<StrategyBox> none = {box("c", {kNaN})};
  EXPECT_TRUE(test::isPng(renderLinePlot(boxPlot(none, "t", "y"), ImageFormat::Png).bytes));
}

TEST(BoxPlot, OutliersAreDrawnOutsideTheWhiskers) {
  // One far outlier at 100 over a box near 1..4: its circle is in the top part of the picture.
  const std::vector<StrategyBox> boxes = {box("a", {1, 2, 3, 4, 100})};
  ASSERT_EQ(boxes[0].stats.outliers.size(), 1u);
  const LinePlot p = boxPlot(boxes, "", "y");
  const Raster r = test::decodePng(renderLinePlot(p, ImageFormat::Png, {400, 400, 12}).bytes);
  int top_hits = 0;
  for (int y = 0; y < r.height / 4; ++y)
    for (int x = 0; x < r.width; ++x) top_hits += near(r.at(x, y), toHex(robotColour(0)));
  EXPECT_GT(top_hits, 4);
}

TEST(CoveragePlot, LongCurvesAreDownsampledWithoutNarrowingTheBand) {
  std::vector<std::vector<double>> curves;
  for (int c = 0; c < 3; ++c) {
    std::vector<double> v(30000 - 1000 * c);
    for (std::size_t k = 0; k < v.size(); ++k)
      v[k] = std::min(1.0, static_cast<double>(k) / (20000.0 + 3000.0 * c) +
                               0.01 * std::sin(static_cast<double>(k) * (1.0 + c)));
    curves.push_back(std::move(v));
  }
  const CurveSpread spread = curveSpread(curves);
  const std::vector<StrategyCoverage> s = {{"mindist", &spread, 4}};
  const LinePlot p = coveragePlot(s, "title", "min-max over runs", 1000);
  ASSERT_EQ(p.series.size(), 1u);
  ASSERT_EQ(p.bands.size(), 1u);
  const Series& line = p.series[0];
  const Band& band = p.bands[0];
  EXPECT_LE(line.points.size(), 1001u);
  EXPECT_GE(line.points.size(), 900u);
  EXPECT_EQ(line.points.back().x, 29999.0);
  EXPECT_EQ(line.points.back().y, spread.mean.back());
  EXPECT_EQ(line.name, "mindist (3 of 4 runs)");
  EXPECT_EQ(line.colour, 0);
  for (std::size_t i = 0; i < band.x.size(); ++i) {
    const auto k = static_cast<std::size_t>(band.x[i]);
    EXPECT_EQ(line.points[i].y, spread.mean[k]);
    EXPECT_LE(band.lower[i], spread.lower[k]);
    EXPECT_GE(band.upper[i], spread.upper[k]);
  }
  EXPECT_NE(p.x_label.find("min-max over runs"), std::string::npos);
  const EncodedImage png = renderLinePlot(p, ImageFormat::Png, {800, 500, 15});
  EXPECT_EQ(test::pngSize(png.bytes), std::make_pair(800, 500));
}

TEST(CoveragePlot, ShortCurvesAreDrawnPointByPointInStrategyColours) {
  const std::vector<std::vector<double>> a = {{0.0, 0.5, 1.0}}, b = {{0.0, 0.2}, {0.1, 0.3}};
  const CurveSpread sa = curveSpread(a), sb = curveSpread(b);
  const std::vector<StrategyCoverage> s = {{"a", &sa, 1}, {"b", &sb, 2}};
  const LinePlot p = coveragePlot(s, "t");
  ASSERT_EQ(p.series.size(), 2u);
  EXPECT_EQ(p.series[0].points.size(), 3u);
  EXPECT_EQ(p.series[1].points.size(), 2u);
  EXPECT_EQ(p.series[1].name, "b (2 runs)");
  EXPECT_EQ(p.series[1].colour, 1);
  EXPECT_EQ(p.bands[1].colour, 1);
  EXPECT_EQ(p.bands[1].lower, (std::vector<double>{0.0, 0.2}));
  EXPECT_EQ(p.bands[1].upper, (std::vector<double>{0.1, 0.3}));
  const Raster r = test::decodePng(renderLinePlot(p, ImageFormat::Png, {500, 300, 12}).bytes);
  EXPECT_GT(find(r, toHex(robotColour(0))).count, 20);
  EXPECT_GT(find(r, toHex(robotColour(1))).count, 20);
}

}  // namespace
}  // namespace dc::render
