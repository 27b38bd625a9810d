#pragma once
// Statistics behind the plots of a batch report: the spread of several coverage curves per
// iteration, box-plot statistics of a sample, and the grouping of runs into plot groups.
//
// Quantile definition (everywhere here): linear interpolation between order statistics, the
// "type 7" of Hyndman & Fan (R's and NumPy's default). For sorted values x[0] <= ... <= x[n-1]
// and 0 <= p <= 1: h = (n - 1)·p, quantile = x[⌊h⌋] + (h - ⌊h⌋)·(x[⌊h⌋ + 1] - x[⌊h⌋]). So p = 0 is
// the minimum, p = 1 the maximum, and p = 0.5 the median of summarize() (statistics.hpp).

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "discoverage/study/batch.hpp"

namespace dc {

/// Type-7 quantile (file comment) of `sorted` (ascending, no NaN, non-empty; asserted), 0 <= p <= 1.
double quantileSorted(std::span<const double> sorted, double p);

/// Per-iteration spread of several curves (e.g. explored fraction per iteration of the runs of
/// one strategy). All vectors have the length of the longest curve; index = iteration.
struct CurveSpread {
  int curves = 0;             ///< curves that entered (the non-empty ones)
  std::vector<double> mean;   ///< mean over the curves
  std::vector<double> lower;  ///< quantile `lower_p` over the curves
  std::vector<double> upper;  ///< quantile `upper_p` over the curves
};

/// Mean and the [lower_p, upper_p] quantile band (0 <= lower_p <= upper_p <= 1; 0 and 1 give the
/// min-max envelope) of `curves` at every iteration. Curves may have different lengths: **a
/// finished run keeps its final value after its last iteration** (a run that stopped early,
/// e.g. complete, still counts with what it reached), so every curve enters every iteration.
/// Empty curves have no value to hold and are left out (`curves` counts the others); with no
/// non-empty curve the result is empty. O(iterations · curves · log curves) time.
CurveSpread curveSpread(std::span<const std::vector<double>> curves, double lower_p = 0.0,
                        double upper_p = 1.0);

/// Box-plot statistics of a sample. Quartiles and median by the type-7 quantile (file comment);
/// whiskers after Tukey: the most extreme values inside the fences [q1 - 1.5·IQR, q3 + 1.5·IQR]
/// (IQR = q3 - q1), but never inside the box: when no value lies between a quartile and its fence
/// (interpolated quartiles can pass the last such value), that whisker stays at the quartile (as
/// matplotlib does). Values outside the fences are outliers. Every double is NaN when n == 0.
struct BoxStats {
  int n = 0;        ///< values that entered (not NaN)
  int missing = 0;  ///< NaN values left out (e.g. runs that never reached the milestone)
  double q1 = 0.0, median = 0.0, q3 = 0.0;
  double whisker_low = 0.0, whisker_high = 0.0;  ///< whisker_low <= q1, q3 <= whisker_high
  double min = 0.0, max = 0.0;
  std::vector<double> outliers;  ///< ascending
};
/// Box-plot statistics of `values`; NaN marks a missing value (counted in `missing`).
BoxStats boxStatistics(std::span<const double> values);

/// The runs of one plot group: one map x team size x range x speed x communication, split by
/// strategy variant. The same conditions as the report's groups (statistics.hpp) without the
/// strategy.
struct PlotGroup {
  std::string map;
  int team_size = 0;
  double range = 0.0, speed = 0.0;
  CommAxes comm;
  std::vector<std::string> strategies;            ///< variant labels, by lowest run index
  std::vector<std::vector<std::size_t>> members;  ///< members[s]: indices into `records` of strategies[s], by run index
};
/// Groups `records`; groups in order of their lowest run index (as the report).
std::vector<PlotGroup> plotGroups(std::span<const RunRecord> records);

}  // namespace dc
