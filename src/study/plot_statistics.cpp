#include "discoverage/study/plot_statistics.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

namespace dc {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

double quantileSorted(std::span<const double> sorted, double p) {
  assert(!sorted.empty() && p >= 0.0 && p <= 1.0);
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

CurveSpread curveSpread(std::span<const std::vector<double>> curves, double lower_p,
                        double upper_p) {
  assert(0.0 <= lower_p && lower_p <= upper_p && upper_p <= 1.0);
  std::vector<const std::vector<double>*> used;
  std::size_t length = 0;
  for (const std::vector<double>& c : curves)
    if (!c.empty()) {
      used.push_back(&c);
      length = std::max(length, c.size());
    }
  CurveSpread out;
  out.curves = static_cast<int>(used.size());
  out.mean.resize(length);
  out.lower.resize(length);
  out.upper.resize(length);
  // The min-max envelope needs no sort; quantiles sort one column at a time in reused scratch.
  const bool envelope = lower_p == 0.0 && upper_p == 1.0;
  std::vector<double> column(used.size());
  for (std::size_t k = 0; k < length; ++k) {
    double sum = 0.0;
    for (std::size_t i = 0; i < used.size(); ++i) {
      const std::vector<double>& c = *used[i];
      column[i] = k < c.size() ? c[k] : c.back();
      sum += column[i];
    }
    out.mean[k] = sum / static_cast<double>(used.size());
    if (envelope) {
      const auto [mn, mx] = std::minmax_element(column.begin(), column.end());
      out.lower[k] = *mn;
      out.upper[k] = *mx;
    } else {
      std::sort(column.begin(), column.end());
      out.lower[k] = quantileSorted(column, lower_p);
      out.upper[k] = quantileSorted(column, upper_p);
    }
  }
  return out;
}

BoxStats boxStatistics(std::span<const double> values) {
  BoxStats b;
  std::vector<double> sorted;
  for (const double v : values) {
    if (std::isnan(v))
      ++b.missing;
    else
      sorted.push_back(v);
  }
  b.n = static_cast<int>(sorted.size());
  if (sorted.empty()) {
    b.q1 = b.median = b.q3 = b.whisker_low = b.whisker_high = b.min = b.max = kNaN;
    return b;
  }
  std::sort(sorted.begin(), sorted.end());
  b.q1 = quantileSorted(sorted, 0.25);
  b.median = quantileSorted(sorted, 0.5);
  b.q3 = quantileSorted(sorted, 0.75);
  b.min = sorted.front();
  b.max = sorted.back();
  const double iqr = b.q3 - b.q1;
  const double fence_low = b.q1 - 1.5 * iqr, fence_high = b.q3 + 1.5 * iqr;
  b.whisker_low = b.q1;
  b.whisker_high = b.q3;
  for (const double v : sorted) {
    if (v < fence_low || v > fence_high) {
      b.outliers.push_back(v);
      continue;
    }
    b.whisker_low = std::min(b.whisker_low, v);
    b.whisker_high = std::max(b.whisker_high, v);
  }
  return b;
}

std::vector<PlotGroup> plotGroups(std::span<const RunRecord> records) {
  std::vector<std::size_t> order(records.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return records[a].index < records[b].index;
  });
  using Condition = std::tuple<std::string, int, double, double, CommAxes>;
  std::map<Condition, std::size_t> group_of;
  std::vector<PlotGroup> out;
  for (const std::size_t i : order) {
    const RunRecord& r = records[i];
    const auto [it, inserted] =
        group_of.try_emplace(Condition{r.map, r.team_size, r.range, r.speed, commAxes(r)}, out.size());
    if (inserted) {
      PlotGroup g;
      g.map = r.map;
      g.team_size = r.team_size;
      g.range = r.range;
      g.speed = r.speed;
      g.comm = commAxes(r);
      out.push_back(std::move(g));
    }
    PlotGroup& g = out[it->second];
    const auto s = static_cast<std::size_t>(
        std::find(g.strategies.begin(), g.strategies.end(), r.strategy) - g.strategies.begin());
    if (s == g.strategies.size()) {
      g.strategies.push_back(r.strategy);
      g.members.emplace_back();
    }
    g.members[s].push_back(i);
  }
  return out;
}

}  // namespace dc
