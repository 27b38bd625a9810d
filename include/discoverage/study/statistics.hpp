#pragma once
// Descriptive statistics of batch results and the per-group summary of a sweep.
//
// Confidence intervals are two-sided 95 % Student-t intervals, mean ± t(0.975, n-1)·s/√n with the
// sample standard deviation s (n-1 in the denominator); they need n >= 2 (NaN otherwise). The
// paired comparison applies the same interval to the per-start differences.

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "discoverage/study/batch.hpp"

namespace dc {

/// Quantile of Student's t distribution with `df` >= 1 degrees of freedom, 0 < p < 1, accurate to
/// about 1e-10 (regularised incomplete beta function inverted by bisection).
double studentTQuantile(double p, int df);

/// Summary of a sample; every field but n is NaN when n == 0, std and the CI when n < 2.
struct Summary {
  int n = 0;
  double mean = 0.0;
  double std = 0.0;                    ///< sample standard deviation (n - 1)
  double median = 0.0;                 ///< mean of the two middle values for even n
  double ci_low = 0.0, ci_high = 0.0;  ///< 95 % t interval of the mean
};
Summary summarize(std::span<const double> values);

/// Paired comparison of a candidate against a baseline over matched samples (lower is better):
/// difference = candidate - baseline; win when < 0, tie when == 0, loss when > 0.
struct PairedComparison {
  Summary difference;
  int wins = 0, ties = 0, losses = 0;
  int unpaired = 0;  ///< pairs left out because either side lacks the value
};
/// `candidate[i]` and `baseline[i]` form pair i; NaN marks a missing value. Equal lengths.
PairedComparison comparePaired(std::span<const double> candidate, std::span<const double> baseline);

/// The metrics of the report, in this order.
enum class ReportMetric : std::uint8_t { Iterations90, Iterations99, Iterations100, PathLength };
inline constexpr std::size_t kReportMetricCount = 4;
/// Short column name: "it90", "it99", "it100", "path_m".
std::string_view toString(ReportMetric metric);
/// The value of `metric` for `record`, NaN when it does not apply: iterations to a milestone the
/// run never reached, and the path length of a run that did not complete (its length depends on
/// where the cap or the stall cut it off).
double metricValue(const RunRecord& record, ReportMetric metric);

struct MetricSummary {
  Summary summary;      ///< over the runs that have the value
  int not_reached = 0;  ///< runs excluded because they lack it
};

/// One map x strategy variant x team size (x range x speed x communication) cell of the report.
struct GroupSummary {
  std::string map, strategy;
  int team_size = 0;
  double range = 0.0, speed = 0.0;
  CommAxes comm;
  int runs = 0;      ///< records in the group
  int complete = 0;  ///< of which RunOutcome::Complete
  std::array<MetricSummary, kReportMetricCount> metrics;
};

/// A strategy variant against the baseline in the same map, team size, range, speed and
/// communication; pairs are matched by start index (same start configuration).
struct PairedSummary {
  std::string map, strategy, baseline;
  int team_size = 0;
  double range = 0.0, speed = 0.0;
  CommAxes comm;
  std::array<PairedComparison, kReportMetricCount> metrics;
};

struct BatchSummary {
  std::vector<GroupSummary> groups;  ///< in order of the lowest run index of each group
  std::vector<PairedSummary> paired;
  std::string baseline;  ///< label of the baseline variant; empty when the sweep has none
};

/// Groups `records` and summarises them. The baseline is the first variant (by run index) whose
/// strategy name is `baseline_strategy`; without one, `paired` is empty.
BatchSummary summarizeBatch(std::span<const RunRecord> records,
                            std::string_view baseline_strategy = "mindist");

}  // namespace dc
