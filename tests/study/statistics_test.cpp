#include "discoverage/study/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace dc {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(Statistics, StudentTQuantilesMatchTables) {
  EXPECT_NEAR(studentTQuantile(0.975, 1), 12.706204736174698, 1e-8);
  EXPECT_NEAR(studentTQuantile(0.975, 2), 4.302652729749464, 1e-9);
  EXPECT_NEAR(studentTQuantile(0.975, 7), 2.3646242515927849, 1e-9);
  EXPECT_NEAR(studentTQuantile(0.975, 10), 2.2281388519862744, 1e-9);
  EXPECT_NEAR(studentTQuantile(0.975, 30), 2.0422724563012373, 1e-9);
  EXPECT_NEAR(studentTQuantile(0.975, 1000), 1.9623390808264078, 1e-9);
  EXPECT_NEAR(studentTQuantile(0.025, 10), -2.2281388519862744, 1e-9);
  EXPECT_NEAR(studentTQuantile(0.5, 4), 0.0, 1e-12);
  EXPECT_NEAR(studentTQuantile(0.995, 5), 4.032142983557536, 1e-8);
}

TEST(Statistics, SummaryOfAHandComputedSample) {
  // mean 5, squared deviations 32, sample variance 32/7, median (4+5)/2.
  const std::vector<double> v = {9, 2, 4, 4, 5, 4, 7, 5};
  const Summary s = summarize(v);
  EXPECT_EQ(s.n, 8);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_NEAR(s.std, std::sqrt(32.0 / 7.0), 1e-12);
  EXPECT_DOUBLE_EQ(s.median, 4.5);
  const double half = 2.3646242515927849 * std::sqrt(32.0 / 7.0) / std::sqrt(8.0);
  EXPECT_NEAR(s.ci_low, 5.0 - half, 1e-8);
  EXPECT_NEAR(s.ci_high, 5.0 + half, 1e-8);
  EXPECT_DOUBLE_EQ(summarize(std::vector<double>{3, 1, 2}).median, 2.0);
}

TEST(Statistics, SmallSamplesGiveNaNWhereUndefined) {
  const Summary none = summarize(std::vector<double>{});
  EXPECT_EQ(none.n, 0);
  EXPECT_TRUE(std::isnan(none.mean) && std::isnan(none.median) && std::isnan(none.ci_low));
  const Summary one = summarize(std::vector<double>{7});
  EXPECT_EQ(one.mean, 7.0);
  EXPECT_EQ(one.median, 7.0);
  EXPECT_TRUE(std::isnan(one.std) && std::isnan(one.ci_low) && std::isnan(one.ci_high));
}

TEST(Statistics, PairedComparisonCountsWinsTiesLossesAndUnpaired) {
  const std::vector<double> cand = {8, 20, 35, kNaN, 4};
  const std::vector<double> base = {10, 20, 30, 5, kNaN};
  const PairedComparison p = comparePaired(cand, base);
  EXPECT_EQ(p.wins, 1);
  EXPECT_EQ(p.ties, 1);
  EXPECT_EQ(p.losses, 1);
  EXPECT_EQ(p.unpaired, 2);
  // differences -2, 0, 5: mean 1, sample variance (9 + 1 + 16) / 2 = 13.
  EXPECT_EQ(p.difference.n, 3);
  EXPECT_DOUBLE_EQ(p.difference.mean, 1.0);
  EXPECT_NEAR(p.difference.std, std::sqrt(13.0), 1e-12);
  EXPECT_DOUBLE_EQ(p.difference.median, 0.0);
  EXPECT_NEAR(p.difference.ci_high, 1.0 + 4.302652729749464 * std::sqrt(13.0 / 3.0), 1e-8);
}

RunRecord record(std::string strategy, int start, int it90, int it100, double path) {
  RunRecord r;
  r.map = "m";
  r.strategy = strategy;
  r.strategy_name = strategy == "mindist" ? "mindist" : "discoverage";
  r.team_size = 2;
  r.range = 1.0;
  r.speed = 0.1;
  r.start = start;
  r.index = static_cast<std::size_t>(start * 2 + (strategy == "mindist" ? 0 : 1));
  r.iterations_to = {it90 / 2, it90, it90, it100, it100};
  r.outcome = it100 < 0 ? RunOutcome::Stalled : RunOutcome::Complete;
  r.path_length_m = path;
  return r;
}

TEST(Statistics, BatchSummaryOfATinySweep) {
  // Three starts; discoverage never finishes from start 2 (excluded from it99/it100/path).
  const std::vector<RunRecord> records = {
      record("discoverage(theta=0.3)", 0, 8, 12, 3.0),
      record("mindist", 0, 10, 14, 4.0),
      record("mindist", 1, 20, 24, 5.0),
      record("discoverage(theta=0.3)", 1, 20, 22, 5.5),
      record("discoverage(theta=0.3)", 2, 35, -1, 9.0),
      record("mindist", 2, 30, 40, 6.0),
  };
  const BatchSummary s = summarizeBatch(records);
  EXPECT_EQ(s.baseline, "mindist");
  ASSERT_EQ(s.groups.size(), 2u);
  const GroupSummary& base = s.groups[0];  // lowest run index first
  EXPECT_EQ(base.strategy, "mindist");
  EXPECT_EQ(base.runs, 3);
  EXPECT_EQ(base.complete, 3);
  const Summary& it90 = base.metrics[0].summary;  // 10, 20, 30
  EXPECT_DOUBLE_EQ(it90.mean, 20.0);
  EXPECT_DOUBLE_EQ(it90.std, 10.0);
  EXPECT_DOUBLE_EQ(it90.median, 20.0);
  EXPECT_NEAR(it90.ci_low, 20.0 - 4.302652729749464 * 10.0 / std::sqrt(3.0), 1e-8);
  const GroupSummary& dis = s.groups[1];
  EXPECT_EQ(dis.complete, 2);
  EXPECT_EQ(dis.metrics[2].not_reached, 1);  // it100
  EXPECT_EQ(dis.metrics[2].summary.n, 2);
  EXPECT_DOUBLE_EQ(dis.metrics[2].summary.mean, 17.0);  // 12, 22
  EXPECT_EQ(dis.metrics[3].not_reached, 1);             // path of the stalled run left out
  EXPECT_DOUBLE_EQ(dis.metrics[3].summary.mean, 4.25);  // 3.0, 5.5

  ASSERT_EQ(s.paired.size(), 1u);
  const PairedSummary& p = s.paired[0];
  EXPECT_EQ(p.strategy, "discoverage(theta=0.3)");
  const PairedComparison& d90 = p.metrics[0];  // -2, 0, +5
  EXPECT_EQ(d90.wins, 1);
  EXPECT_EQ(d90.ties, 1);
  EXPECT_EQ(d90.losses, 1);
  EXPECT_DOUBLE_EQ(d90.difference.mean, 1.0);
  const PairedComparison& d100 = p.metrics[2];  // -2, -2, unpaired
  EXPECT_EQ(d100.wins, 2);
  EXPECT_EQ(d100.unpaired, 1);
  EXPECT_DOUBLE_EQ(d100.difference.mean, -2.0);
  EXPECT_DOUBLE_EQ(d100.difference.std, 0.0);
  const PairedComparison& path = p.metrics[3];  // -1, +0.5
  EXPECT_EQ(path.wins, 1);
  EXPECT_EQ(path.losses, 1);
  EXPECT_DOUBLE_EQ(path.difference.mean, -0.25);
}

TEST(Statistics, NoBaselineNoPairs) {
  const std::vector<RunRecord> records = {record("discoverage", 0, 8, 12, 3.0)};
  const BatchSummary s = summarizeBatch(records);
  EXPECT_TRUE(s.baseline.empty());
  EXPECT_TRUE(s.paired.empty());
  EXPECT_EQ(s.groups.size(), 1u);
}

}  // namespace
}  // namespace dc
