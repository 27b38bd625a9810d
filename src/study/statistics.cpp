#include "discoverage/study/statistics.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

namespace dc {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Continued fraction of the regularised incomplete beta function (modified Lentz), valid for
// x < (a + 1) / (a + b + 2) where it converges quickly.
double betaContinuedFraction(double a, double b, double x) {
  constexpr double tiny = 1e-300;
  double c = 1.0;
  double d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::abs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 500; ++m) {
    const double md = m;
    const double even = md * (b - md) * x / ((a + 2.0 * md - 1.0) * (a + 2.0 * md));
    d = 1.0 + even * d;
    c = 1.0 + even / c;
    if (std::abs(d) < tiny) d = tiny;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    h *= d * c;
    const double odd = -(a + md) * (a + b + md) * x / ((a + 2.0 * md) * (a + 2.0 * md + 1.0));
    d = 1.0 + odd * d;
    c = 1.0 + odd / c;
    if (std::abs(d) < tiny) d = tiny;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < 1e-15) break;
  }
  return h;
}

double incompleteBeta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double log_front =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  if (x < (a + 1.0) / (a + b + 2.0))
    return std::exp(log_front) * betaContinuedFraction(a, b, x) / a;
  return 1.0 - std::exp(log_front) * betaContinuedFraction(b, a, 1.0 - x) / b;
}

double studentTCdf(double t, int df) {
  const double v = df;
  const double tail = 0.5 * incompleteBeta(0.5 * v, 0.5, v / (v + t * t));
  return t >= 0.0 ? 1.0 - tail : tail;
}

}  // namespace

double studentTQuantile(double p, int df) {
  assert(p > 0.0 && p < 1.0 && df >= 1);
  if (p == 0.5) return 0.0;
  if (p < 0.5) return -studentTQuantile(1.0 - p, df);
  double lo = 0.0, hi = 1.0;
  while (studentTCdf(hi, df) < p && hi < 1e300) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * std::max(1.0, hi); ++i) {
    const double mid = 0.5 * (lo + hi);
    (studentTCdf(mid, df) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Summary summarize(std::span<const double> values) {
  Summary s;
  s.n = static_cast<int>(values.size());
  if (s.n == 0) {
    s.mean = s.std = s.median = s.ci_low = s.ci_high = kNaN;
    return s;
  }
  double sum = 0.0;
  for (const double v : values) sum += v;
  s.mean = sum / s.n;
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  const std::size_t half = sorted.size() / 2;
  s.median = sorted.size() % 2 == 1 ? sorted[half] : 0.5 * (sorted[half - 1] + sorted[half]);
  if (s.n < 2) {
    s.std = s.ci_low = s.ci_high = kNaN;
    return s;
  }
  double squares = 0.0;
  for (const double v : values) squares += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(squares / (s.n - 1));
  const double half_width =
      studentTQuantile(0.975, s.n - 1) * s.std / std::sqrt(static_cast<double>(s.n));
  s.ci_low = s.mean - half_width;
  s.ci_high = s.mean + half_width;
  return s;
}

PairedComparison comparePaired(std::span<const double> candidate,
                               std::span<const double> baseline) {
  assert(candidate.size() == baseline.size());
  PairedComparison out;
  std::vector<double> diff;
  for (std::size_t i = 0; i < candidate.size(); ++i) {
    if (std::isnan(candidate[i]) || std::isnan(baseline[i])) {
      ++out.unpaired;
      continue;
    }
    const double d = candidate[i] - baseline[i];
    diff.push_back(d);
    if (d < 0.0)
      ++out.wins;
    else if (d > 0.0)
      ++out.losses;
    else
      ++out.ties;
  }
  out.difference = summarize(diff);
  return out;
}

std::string_view toString(ReportMetric m) {
  switch (m) {
    case ReportMetric::Iterations90:
      return "it90";
    case ReportMetric::Iterations99:
      return "it99";
    case ReportMetric::Iterations100:
      return "it100";
    case ReportMetric::PathLength:
      return "path_m";
  }
  return "it90";
}

double metricValue(const RunRecord& r, ReportMetric m) {
  auto iterations = [&](std::size_t milestone) {
    const int it = r.iterations_to[milestone];
    return it < 0 ? kNaN : static_cast<double>(it);
  };
  switch (m) {
    case ReportMetric::Iterations90:
      return iterations(1);
    case ReportMetric::Iterations99:
      return iterations(3);
    case ReportMetric::Iterations100:
      return iterations(4);
    case ReportMetric::PathLength:
      return r.outcome == RunOutcome::Complete ? r.path_length_m : kNaN;
  }
  return kNaN;
}

BatchSummary summarizeBatch(std::span<const RunRecord> records,
                            std::string_view baseline_strategy) {
  std::vector<const RunRecord*> sorted;
  for (const RunRecord& r : records) sorted.push_back(&r);
  std::sort(sorted.begin(), sorted.end(),
            [](const RunRecord* a, const RunRecord* b) { return a->index < b->index; });

  // map, team, range, speed, communication
  using Condition = std::tuple<std::string, int, double, double, CommAxes>;
  using Key = std::tuple<Condition, std::string>;                  // + strategy label
  std::map<Key, std::size_t> group_of;
  std::vector<std::vector<const RunRecord*>> members;
  BatchSummary out;
  for (const RunRecord* r : sorted) {
    if (out.baseline.empty() && r->strategy_name == baseline_strategy) out.baseline = r->strategy;
    const Key key{Condition{r->map, r->team_size, r->range, r->speed, commAxes(*r)}, r->strategy};
    auto [it, inserted] = group_of.try_emplace(key, out.groups.size());
    if (inserted) {
      GroupSummary g;
      g.map = r->map;
      g.strategy = r->strategy;
      g.team_size = r->team_size;
      g.range = r->range;
      g.speed = r->speed;
      g.comm = commAxes(*r);
      out.groups.push_back(g);
      members.emplace_back();
    }
    members[it->second].push_back(r);
  }

  for (std::size_t g = 0; g < out.groups.size(); ++g) {
    GroupSummary& group = out.groups[g];
    group.runs = static_cast<int>(members[g].size());
    for (const RunRecord* r : members[g])
      group.complete += r->outcome == RunOutcome::Complete ? 1 : 0;
    for (std::size_t m = 0; m < kReportMetricCount; ++m) {
      std::vector<double> values;
      for (const RunRecord* r : members[g]) {
        const double v = metricValue(*r, static_cast<ReportMetric>(m));
        if (std::isnan(v))
          ++group.metrics[m].not_reached;
        else
          values.push_back(v);
      }
      group.metrics[m].summary = summarize(values);
    }
  }

  if (out.baseline.empty()) return out;
  for (std::size_t g = 0; g < out.groups.size(); ++g) {
    const GroupSummary& group = out.groups[g];
    if (group.strategy == out.baseline) continue;
    const Condition condition{group.map, group.team_size, group.range, group.speed, group.comm};
    const auto base = group_of.find(Key{condition, out.baseline});
    PairedSummary p;
    p.map = group.map;
    p.strategy = group.strategy;
    p.baseline = out.baseline;
    p.team_size = group.team_size;
    p.range = group.range;
    p.speed = group.speed;
    p.comm = group.comm;
    std::map<int, const RunRecord*> baseline_by_start;
    if (base != group_of.end())
      for (const RunRecord* r : members[base->second]) baseline_by_start.emplace(r->start, r);
    for (std::size_t m = 0; m < kReportMetricCount; ++m) {
      std::vector<double> cand, ref;
      for (const RunRecord* r : members[g]) {
        const auto b = baseline_by_start.find(r->start);
        cand.push_back(metricValue(*r, static_cast<ReportMetric>(m)));
        ref.push_back(b == baseline_by_start.end()
                          ? kNaN
                          : metricValue(*b->second, static_cast<ReportMetric>(m)));
      }
      p.metrics[m] = comparePaired(cand, ref);
    }
    out.paired.push_back(std::move(p));
  }
  return out;
}

}  // namespace dc
