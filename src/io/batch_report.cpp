#include "discoverage/io/batch_report.hpp"

#include <cmath>
#include <cstdio>
#include <system_error>
#include <unordered_set>

#include "discoverage/io/atomic_file.hpp"
#include "discoverage/io/errors.hpp"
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

std::string metres(double v) {
  return std::isinf(v) ? std::string("inf") : detail::formatDouble(v);
}

// "ideal", or the link range, loss and latency of a limited run: "c = 5 m, loss 0.3, latency 0".
std::string commText(const CommAxes& c) {
  if (c.model == CommModel::Ideal) return "ideal";
  return "c = " + metres(c.range) + (std::isinf(c.range) ? "" : " m") + ", loss " +
         detail::formatDouble(c.loss) + ", latency " + std::to_string(c.latency);
}

// The communication column appears only when some group communicates over limited links.
bool anyLimited(const BatchSummary& s) {
  for (const GroupSummary& g : s.groups)
    if (g.comm.model == CommModel::Limited) return true;
  return false;
}

template <class G>
std::string conditionCells(const G& g, bool comm) {
  return "| " + g.map + " | " + g.strategy + " | " + std::to_string(g.team_size) + " | " +
         detail::formatDouble(g.range) + " | " + detail::formatDouble(g.speed) + " | " +
         (comm ? commText(g.comm) + " | " : std::string());
}

std::string csvField(std::string_view s) {
  if (s.find_first_of(",\"") == std::string_view::npos) return std::string(s);
  std::string out = "\"";
  for (const char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

std::string safeSlug(std::string_view text) {
  std::string out;
  for (const char ch : text) {
    const bool keep = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
                      ch == '.' || ch == '=' || ch == '-';
    out += keep ? ch : '-';
  }
  if (!out.empty() && out[0] == '.') out[0] = '-';
  return out;
}

std::string plotsSection(std::span<const ReportPlotLinks> plots) {
  std::string out =
      "\n## Plots\n\n"
      "Per map x team size x range x speed. **Coverage**: mean explored fraction per iteration of "
      "each strategy's runs\n"
      "(line) and the min-max band over those runs (shaded); a run that ended early keeps its final "
      "value. **Iterations to\n"
      "99 %**: box = quartiles (type-7 quantiles), thick line = median, whiskers = most extreme "
      "values within 1.5 IQR\n"
      "of the box, circles = outliers; runs that never reached 99 % are left out (`n = k of runs` "
      "under each box).\n";
  for (const ReportPlotLinks& p : plots)
    out += "\n### " + p.heading + "\n\n![coverage: " + p.heading + "](" + p.coverage +
           ")\n![iterations to 99 %: " + p.heading + "](" + p.box99 + ")\n";
  return out;
}

}  // namespace

std::vector<ReportPlotLinks> reportPlotLinks(std::span<const PlotGroup> groups) {
  std::vector<ReportPlotLinks> out;
  std::unordered_set<std::string> taken;
  for (const PlotGroup& g : groups) {
    std::string base = safeSlug(g.map) + "_n" + std::to_string(g.team_size) + "_r" +
                       detail::formatDouble(g.range) + "_v" + detail::formatDouble(g.speed);
    if (g.comm.model == CommModel::Limited)
      base += "_c" + metres(g.comm.range) + "_l" + detail::formatDouble(g.comm.loss) + "_d" +
              std::to_string(g.comm.latency);
    std::string slug = base;
    for (int k = 2; !taken.insert(slug).second; ++k) slug = base + "-" + std::to_string(k);
    ReportPlotLinks l;
    l.heading = g.map + ", " + std::to_string(g.team_size) +
                (g.team_size == 1 ? " robot" : " robots") + ", r = " +
                detail::formatDouble(g.range) + " m, v = " + detail::formatDouble(g.speed) +
                " m/iteration" +
                (g.comm.model == CommModel::Limited ? ", " + commText(g.comm) : std::string());
    l.coverage = "plots/coverage_" + slug + ".png";
    l.box99 = "plots/box99_" + slug + ".png";
    out.push_back(std::move(l));
  }
  return out;
}

std::string reportMarkdown(const BatchSummary& s, const ReportContext& c,
                           std::span<const ReportPlotLinks> plots) {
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

  const bool comm = anyLimited(s);
  if (comm)
    out +=
        "- comm: communication range c [m] between robots, message loss probability and latency\n"
        "  [iterations] (docs/model.md, \"Communication\").\n";
  const std::string comm_head = comm ? " comm |" : "";
  const std::string comm_rule = comm ? "---|" : "";
  out += "\n## Runs\n\n| map | strategy | robots | r | v |" + comm_head +
         " runs | complete |\n|---|---|---|---|---|" + comm_rule + "---|---|\n";
  for (const GroupSummary& g : s.groups) {
    const double share = g.runs > 0 ? 100.0 * g.complete / g.runs : 0.0;
    out += conditionCells(g, comm) + std::to_string(g.runs) + " | " + std::to_string(g.complete) + " (" +
           fixed(share, 0) + " %) |\n";
  }
  for (std::size_t m = 0; m < kReportMetricCount; ++m) {
    const int d = digitsFor(m);
    out += "\n## " + std::string(metricTitle(m)) +
           "\n\n| map | strategy | robots | r | v |" + comm_head +
           " n | excl. | mean +- std | median | 95 % CI |\n|---|---|---|---|---|" + comm_rule +
           "---|---|---|---|---|\n";
    for (const GroupSummary& g : s.groups) {
      const MetricSummary& ms = g.metrics[m];
      const Summary& x = ms.summary;
      out += conditionCells(g, comm) + std::to_string(x.n) + " | " + std::to_string(ms.not_reached) +
             " | " + fixed(x.mean, d) + " +- " + fixed(x.std, d) + " | " + fixed(x.median, d) +
             " | [" + fixed(x.ci_low, d) + ", " + fixed(x.ci_high, d) + "] |\n";
    }
    if (s.paired.empty()) continue;
    out += "\n### Paired against " + s.baseline +
           "\n\n| map | strategy | robots | r | v |" + comm_head +
           " pairs | unpaired | mean difference | 95 % CI | W/T/L |\n|---|---|---|---|---|" +
           comm_rule + "---|---|---|---|---|\n";
    for (const PairedSummary& p : s.paired) {
      const PairedComparison& pc = p.metrics[m];
      const Summary& x = pc.difference;
      out += conditionCells(p, comm) + std::to_string(x.n) + " | " + std::to_string(pc.unpaired) + " | " +
             fixed(x.mean, d) + " | [" + fixed(x.ci_low, d) + ", " + fixed(x.ci_high, d) + "] | " +
             std::to_string(pc.wins) + "/" + std::to_string(pc.ties) + "/" +
             std::to_string(pc.losses) + " |\n";
    }
  }
  if (!plots.empty()) out += plotsSection(plots);
  return out;
}

std::string reportCsv(const BatchSummary& s) {
  std::string out =
      "section,map,strategy,baseline,team_size,range_m,speed_m_per_it,metric,runs,complete,n,"
      "excluded,mean,std,"
      "median,ci_low,ci_high,wins,ties,losses,comm_model,comm_range_m,comm_loss,comm_latency_it\n";
  auto stats = [](const Summary& x, int excluded) {
    return std::to_string(x.n) + "," + std::to_string(excluded) + "," + exact(x.mean) + "," +
           exact(x.std) + "," + exact(x.median) + "," + exact(x.ci_low) + "," + exact(x.ci_high);
  };
  auto condition = [](const auto& g, std::string_view baseline) {
    return csvField(g.map) + "," + csvField(g.strategy) + "," + csvField(baseline) + "," +
           std::to_string(g.team_size) + "," + detail::formatDouble(g.range) + "," +
           detail::formatDouble(g.speed);
  };
  auto comm = [](const CommAxes& c) {
    return "," + std::string(toString(c.model)) + "," + metres(c.range) + "," +
           detail::formatDouble(c.loss) + "," + std::to_string(c.latency) + "\n";
  };
  for (const GroupSummary& g : s.groups)
    for (std::size_t m = 0; m < kReportMetricCount; ++m)
      out += "summary," + condition(g, "") + "," +
             std::string(toString(static_cast<ReportMetric>(m))) + "," + std::to_string(g.runs) +
             "," + std::to_string(g.complete) + "," +
             stats(g.metrics[m].summary, g.metrics[m].not_reached) + ",,," + comm(g.comm);
  for (const PairedSummary& p : s.paired)
    for (std::size_t m = 0; m < kReportMetricCount; ++m) {
      const PairedComparison& pc = p.metrics[m];
      out += "paired," + condition(p, p.baseline) + "," +
             std::string(toString(static_cast<ReportMetric>(m))) + ",,," +
             stats(pc.difference, pc.unpaired) + "," + std::to_string(pc.wins) + "," +
             std::to_string(pc.ties) + "," + std::to_string(pc.losses) + comm(p.comm);
    }
  return out;
}

void writeReport(const std::filesystem::path& dir, const BatchSummary& summary,
                 const ReportContext& context, std::span<const ReportPlotLinks> plots) {
  writeFileAtomic(dir / "report.md", reportMarkdown(summary, context, plots));
  writeFileAtomic(dir / "report.csv", reportCsv(summary));
}

void writeReportFile(const std::filesystem::path& dir, const std::string& relative,
                     std::span<const std::uint8_t> bytes) {
  const std::filesystem::path path = dir / relative;
  std::error_code ec;
  std::filesystem::create_directories(path.parent_path(), ec);
  if (ec) throw OutputError(path.parent_path().string() + ": cannot create: " + ec.message());
  writeFileAtomic(path, bytes);
}

}  // namespace dc::io
