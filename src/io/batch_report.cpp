#include "discoverage/io/batch_report.hpp"

#include <cmath>
#include <cstdio>

#include "discoverage/io/atomic_file.hpp"
#include "number_text.hpp"

namespace dc::io {
namespace {

std::string fixed(double v, int digits) {
  if (std::isnan(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string exact(double v) {
  return std::isnan(v) ? std::string() : detail::formatDouble(v);
}

int digitsFor(std::size_t metric) {
  return static_cast<ReportMetric>(metric) == ReportMetric::PathLength ? 2 : 1;
}

std::string_view metricTitle(std::size_t metric) {
  switch (static_cast<ReportMetric>(metric)) {
    case ReportMetric::Iterations90:
      return "Iterations to 90 % explored";
    case ReportMetric::Iterations99:
      return "Iterations to 99 % explored";
    case ReportMetric::Iterations100:
      return "Iterations to 100 % explored";
    case ReportMetric::PathLength:
      return "Path length of complete runs [m] (summed over robots)";
  }
  return "";
}

template <class G>
std::string conditionCells(const G& g) {
  return "| " + g.map + " | " + g.strategy + " | " + std::to_string(g.team_size) + " | " +
         detail::formatDouble(g.range) + " | " + detail::formatDouble(g.speed) + " | ";
}

std::string csvField(std::string_view s) {
  if (s.find_first_of(",\"") == std::string_view::npos) return std::string(s);
  std::string out = "\"";
  for (const char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

}  // namespace

std::string reportMarkdown(const BatchSummary& s, const ReportContext& c) {
  std::string out = "# Batch report: " + c.title + "\n\n";
  out += std::to_string(c.recorded_runs) + " runs recorded";
  if (c.expected_runs > 0) {
    out += " of " + std::to_string(c.expected_runs) + " in the sweep";
    if (c.recorded_runs < c.expected_runs)
      out += " (**" + std::to_string(c.expected_runs - c.recorded_runs) +
             " missing**: resume or merge first)";
  }
  out +=
      ".\n\n"
      "- One row per map x strategy variant x team size (x sensing range r [m] x speed v "
      "[m/iteration]).\n"
      "- Iterations to X %: first iteration at which X % of the free area reachable from the "
      "starts is known.\n"
      "  Runs that never reached it are **excluded** from that statistic and counted in `excl.`; "
      "the path\n"
      "  length is taken over complete runs only (`excl.` counts the others).\n"
      "- std: sample standard deviation (n - 1). 95 % CI: Student-t interval of the mean,\n"
      "  mean +- t(0.975, n - 1) std / sqrt(n); needs n >= 2.\n";
  if (!s.baseline.empty())
    out +=
        "- Paired comparison: per start configuration (the same starts for every strategy), "
        "difference =\n"
        "  strategy - " +
        s.baseline +
        "; lower is better; W/T/L = strategy lower / equal / higher. Pairs in\n"
        "  which either run lacks the value are left out (`unpaired`).\n";
  else
    out += "- No paired comparison: the sweep has no mindist variant.\n";

  out +=
      "\n## Runs\n\n| map | strategy | robots | r | v | runs | complete "
      "|\n|---|---|---|---|---|---|---|\n";
  for (const GroupSummary& g : s.groups) {
    const double share = g.runs > 0 ? 100.0 * g.complete / g.runs : 0.0;
    out += conditionCells(g) + std::to_string(g.runs) + " | " + std::to_string(g.complete) + " (" +
           fixed(share, 0) + " %) |\n";
  }
  for (std::size_t m = 0; m < kReportMetricCount; ++m) {
    const int d = digitsFor(m);
    out += "\n## " + std::string(metricTitle(m)) +
           "\n\n| map | strategy | robots | r | v | n | excl. | mean +- std | median | 95 % CI |\n"
           "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const GroupSummary& g : s.groups) {
      const MetricSummary& ms = g.metrics[m];
      const Summary& x = ms.summary;
      out += conditionCells(g) + std::to_string(x.n) + " | " + std::to_string(ms.not_reached) +
             " | " + fixed(x.mean, d) + " +- " + fixed(x.std, d) + " | " + fixed(x.median, d) +
             " | [" + fixed(x.ci_low, d) + ", " + fixed(x.ci_high, d) + "] |\n";
    }
    if (s.paired.empty()) continue;
    out += "\n### Paired against " + s.baseline +
           "\n\n| map | strategy | robots | r | v | pairs | unpaired | mean difference | 95 % CI | "
           "W/T/L |\n"
           "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const PairedSummary& p : s.paired) {
      const PairedComparison& pc = p.metrics[m];
      const Summary& x = pc.difference;
      out += conditionCells(p) + std::to_string(x.n) + " | " + std::to_string(pc.unpaired) + " | " +
             fixed(x.mean, d) + " | [" + fixed(x.ci_low, d) + ", " + fixed(x.ci_high, d) + "] | " +
             std::to_string(pc.wins) + "/" + std::to_string(pc.ties) + "/" +
             std::to_string(pc.losses) + " |\n";
    }
  }
  return out;
}

std::string reportCsv(const BatchSummary& s) {
  std::string out =
      "section,map,strategy,baseline,team_size,range_m,speed_m_per_it,metric,runs,complete,n,"
      "excluded,mean,std,"
      "median,ci_low,ci_high,wins,ties,losses\n";
  auto stats = [](const Summary& x, int excluded) {
    return std::to_string(x.n) + "," + std::to_string(excluded) + "," + exact(x.mean) + "," +
           exact(x.std) + "," + exact(x.median) + "," + exact(x.ci_low) + "," + exact(x.ci_high);
  };
  auto condition = [](const auto& g, std::string_view baseline) {
    return csvField(g.map) + "," + csvField(g.strategy) + "," + csvField(baseline) + "," +
           std::to_string(g.team_size) + "," + detail::formatDouble(g.range) + "," +
           detail::formatDouble(g.speed);
  };
  for (const GroupSummary& g : s.groups)
    for (std::size_t m = 0; m < kReportMetricCount; ++m)
      out += "summary," + condition(g, "") + "," +
             std::string(toString(static_cast<ReportMetric>(m))) + "," + std::to_string(g.runs) +
             "," + std::to_string(g.complete) + "," +
             stats(g.metrics[m].summary, g.metrics[m].not_reached) + ",,,\n";
  for (const PairedSummary& p : s.paired)
    for (std::size_t m = 0; m < kReportMetricCount; ++m) {
      const PairedComparison& pc = p.metrics[m];
      out += "paired," + condition(p, p.baseline) + "," +
             std::string(toString(static_cast<ReportMetric>(m))) + ",,," +
             stats(pc.difference, pc.unpaired) + "," + std::to_string(pc.wins) + "," +
             std::to_string(pc.ties) + "," + std::to_string(pc.losses) + "\n";
    }
  return out;
}

void writeReport(const std::filesystem::path& dir, const BatchSummary& summary,
                 const ReportContext& context) {
  writeFileAtomic(dir / "report.md", reportMarkdown(summary, context));
  writeFileAtomic(dir / "report.csv", reportCsv(summary));
}

}  // namespace dc::io
