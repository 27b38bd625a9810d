#include "discoverage/study/plot_statistics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "discoverage/study/statistics.hpp"

namespace dc {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(PlotStatistics, Type7QuantilesInterpolateBetweenOrderStatistics) {
  const std::vector<double> v = {1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(quantileSorted(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantileSorted(v, 0.25), 1.75);  // h = 0.75
  EXPECT_DOUBLE_EQ(quantileSorted(v, 0.5), 2.5);    // h = 1.5
  EXPECT_DOUBLE_EQ(quantileSorted(v, 0.75), 3.25);  // h = 2.25
  EXPECT_DOUBLE_EQ(quantileSorted(v, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(quantileSorted(std::vector<double>{7}, 0.3), 7.0);
}

TEST(PlotStatistics, MedianAgreesWithTheSummaryOnRandomSamples) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> v(1 + trial % 9);
    for (double& x : v) x = u(rng);
    const BoxStats b = boxStatistics(v);
    EXPECT_DOUBLE_EQ(b.median, summarize(v).median);
    EXPECT_LE(b.whisker_low, b.q1);
    EXPECT_LE(b.q1, b.median);
    EXPECT_LE(b.median, b.q3);
    EXPECT_LE(b.q3, b.whisker_high);
    EXPECT_EQ(b.min, *std::min_element(v.begin(), v.end()));
    EXPECT_EQ(b.max, *std::max_element(v.begin(), v.end()));
  }
}

TEST(PlotStatistics, BoxOfAHandComputedSampleWithAHighOutlier) {
  // Sorted 1 2 3 4 100: q1 = x[1] = 2, median 3, q3 = x[3] = 4, IQR 2, fences [-1, 7].
  const std::vector<double> v = {4, 100, 1, kNaN, 3, 2};
  const BoxStats b = boxStatistics(v);
  EXPECT_EQ(b.n, 5);
  EXPECT_EQ(b.missing, 1);
  EXPECT_DOUBLE_EQ(b.q1, 2.0);
  EXPECT_DOUBLE_EQ(b.median, 3.0);
  EXPECT_DOUBLE_EQ(b.q3, 4.0);
  EXPECT_DOUBLE_EQ(b.whisker_low, 1.0);
  EXPECT_DOUBLE_EQ(b.whisker_high, 4.0);
  EXPECT_EQ(b.outliers, std::vector<double>{100.0});
  EXPECT_DOUBLE_EQ(b.min, 1.0);
  EXPECT_DOUBLE_EQ(b.max, 100.0);
}

TEST(PlotStatistics, BoxOfAHandComputedSampleWithALowOutlier) {
  // Sorted -50 10 11 12 13: q1 10, median 11, q3 12, fences [7, 15].
  const BoxStats b = boxStatistics(std::vector<double>{13, 12, -50, 11, 10});
  EXPECT_EQ(b.outliers, std::vector<double>{-50.0});
  EXPECT_DOUBLE_EQ(b.whisker_low, 10.0);
  EXPECT_DOUBLE_EQ(b.whisker_high, 13.0);
  // Even n: quartiles interpolate (sorted 1 2 3 10: q1 = 1.75, q3 = 4.75, fences [-2.75, 9.25]).
  const BoxStats e = boxStatistics(std::vector<double>{10, 1, 3, 2});
  EXPECT_DOUBLE_EQ(e.q1, 1.75);
  EXPECT_DOUBLE_EQ(e.median, 2.5);
  EXPECT_DOUBLE_EQ(e.q3, 4.75);
  // No value lies in (q3, 9.25], so the upper whisker stays at q3 (never inside the box).
  EXPECT_DOUBLE_EQ(e.whisker_high, 4.75);
  EXPECT_DOUBLE_EQ(e.whisker_low, 1.0);
  EXPECT_EQ(e.outliers, std::vector<double>{10.0});
}

TEST(PlotStatistics, DegenerateBoxes) {
  const BoxStats one = boxStatistics(std::vector<double>{5});
  EXPECT_EQ(one.n, 1);
  EXPECT_DOUBLE_EQ(one.q1, 5.0);
  EXPECT_DOUBLE_EQ(one.q3, 5.0);
  EXPECT_DOUBLE_EQ(one.whisker_low, 5.0);
  EXPECT_DOUBLE_EQ(one.whisker_high, 5.0);
  EXPECT_TRUE(one.outliers.empty());
  const BoxStats none = boxStatistics(std::vector<double>{kNaN, kNaN});
  EXPECT_EQ(none.n, 0);
  EXPECT_EQ(none.missing, 2);
  EXPECT_TRUE(std::isnan(none.median));
  EXPECT_TRUE(std::isnan(none.whisker_high));
  EXPECT_EQ(boxStatistics(std::vector<double>{}).n, 0);
}

TEST(PlotStatistics, CurvesOfDifferentLengthsHoldTheirFinalValue) {
  // Column by column with held final values: {.1 .2 .3}, {.5 .4 .3}, {1 .4 .3}; the empty curve
  // is left out.
  const std::vector<std::vector<double>> curves = {{0.1, 0.5, 1.0}, {0.2, 0.4}, {}, {0.3}};
  const CurveSpread s = curveSpread(curves);
  EXPECT_EQ(s.curves, 3);
  ASSERT_EQ(s.mean.size(), 3u);
  EXPECT_DOUBLE_EQ(s.mean[0], 0.2);
  EXPECT_DOUBLE_EQ(s.mean[1], 0.4);
  EXPECT_DOUBLE_EQ(s.mean[2], 1.7 / 3.0);
  EXPECT_EQ(s.lower, (std::vector<double>{0.1, 0.3, 0.3}));
  EXPECT_EQ(s.upper, (std::vector<double>{0.3, 0.5, 1.0}));
  // 10-90 % at the last column (sorted .3 .4 1): h = 0.2 -> 0.32, h = 1.8 -> 0.88.
  const CurveSpread q = curveSpread(curves, 0.1, 0.9);
  EXPECT_NEAR(q.lower[2], 0.32, 1e-12);
  EXPECT_NEAR(q.upper[2], 0.88, 1e-12);
  EXPECT_DOUBLE_EQ(q.mean[2], s.mean[2]);
  const CurveSpread m = curveSpread(curves, 0.5, 0.5);
  EXPECT_EQ(m.lower, (std::vector<double>{0.2, 0.4, 0.4}));
}

TEST(PlotStatistics, NoCurvesGiveAnEmptySpread) {
  const std::vector<std::vector<double>> curves = {{}, {}};
  const CurveSpread s = curveSpread(curves);
  EXPECT_EQ(s.curves, 0);
  EXPECT_TRUE(s.mean.empty());
}

TEST(PlotStatistics, SpreadMatchesANaiveReferenceOnRandomCurves) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> len(1, 30);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::vector<double>> curves(7);
  for (auto& c : curves) {
    c.resize(static_cast<std::size_t>(len(rng)));
    for (double& v : c) v = u(rng);
  }
  const CurveSpread s = curveSpread(curves, 0.1, 0.9);
  const CurveSpread e = curveSpread(curves);
  for (std::size_t k = 0; k < s.mean.size(); ++k) {
    std::vector<double> col;
    for (const auto& c : curves) col.push_back(k < c.size() ? c[k] : c.back());
    std::sort(col.begin(), col.end());
    double sum = 0;
    for (double v : col) sum += v;
    EXPECT_NEAR(s.mean[k], sum / 7.0, 1e-12);
    EXPECT_NEAR(s.lower[k], col[0] + 0.6 * (col[1] - col[0]), 1e-12);  // h = 0.6
    EXPECT_NEAR(s.upper[k], col[5] + 0.4 * (col[6] - col[5]), 1e-12);  // h = 5.4
    EXPECT_EQ(e.lower[k], col.front());
    EXPECT_EQ(e.upper[k], col.back());
  }
}

RunRecord record(std::size_t index, std::string map, std::string strategy, int team) {
  RunRecord r;
  r.index = index;
  r.map = std::move(map);
  r.strategy = std::move(strategy);
  r.team_size = team;
  r.range = 2.0;
  r.speed = 0.1;
  return r;
}

TEST(PlotStatistics, GroupsByConditionInRunOrderWithStrategiesInside) {
  const std::vector<RunRecord> records = {
      record(5, "b", "mindist", 1), record(1, "a", "discoverage", 1), record(0, "a", "mindist", 1),
      record(3, "a", "mindist", 2),  record(2, "a", "mindist", 1),     record(4, "a", "discoverage", 1)};
  const std::vector<PlotGroup> g = plotGroups(records);
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[0].map, "a");
  EXPECT_EQ(g[0].team_size, 1);
  EXPECT_EQ(g[0].strategies, (std::vector<std::string>{"mindist", "discoverage"}));
  EXPECT_EQ(g[0].members[0], (std::vector<std::size_t>{2, 4}));
  EXPECT_EQ(g[0].members[1], (std::vector<std::size_t>{1, 5}));
  EXPECT_EQ(g[1].team_size, 2);
  EXPECT_EQ(g[2].map, "b");
  EXPECT_EQ(g[2].members[0], (std::vector<std::size_t>{0}));
}

}  // namespace
}  // namespace dc
