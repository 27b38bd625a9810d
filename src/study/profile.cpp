#include "discoverage/study/profile.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cstdio>
#include <numeric>

#include "discoverage/core/geodesic.hpp"
#include "discoverage/sim/simulation.hpp"

namespace dc {

TimeStats timeStats(std::vector<double>& samples) {
  if (samples.empty()) return {};
  TimeStats s;
  s.mean_s =
      std::accumulate(samples.begin(), samples.end(), 0.0) / static_cast<double>(samples.size());
  const std::size_t mid = samples.size() / 2;
  std::nth_element(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(mid),
                   samples.end());
  s.median_s = samples[mid];
  if (samples.size() % 2 == 0) {
    const double lower =
        *std::max_element(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(mid));
    s.median_s = 0.5 * (s.median_s + lower);
  }
  return s;
}

std::int64_t peakResidentBytes() {
  rusage u{};
  if (getrusage(RUSAGE_SELF, &u) != 0) return 0;
  return static_cast<std::int64_t>(u.ru_maxrss) * 1024;  // Linux reports KiB
}

BenchReport benchmarkRuns(const TruthMap& truth, SimConfig config, const std::vector<Vec2>& starts,
                          const BenchOptions& options) {
  assert(options.repeat > 0 && options.iterations >= 0);
  using Clock = std::chrono::steady_clock;
  if (options.iterations > 0) config.max_iterations = options.iterations;
  BenchReport report;
  report.cells = truth.cells.size();
  report.robots = static_cast<int>(starts.size());
  std::array<std::vector<double>, kPhaseCount> phase_samples;
  std::vector<double> iteration_samples, run_samples;
  for (int r = 0; r < options.repeat; ++r) {
    const auto t0 = Clock::now();
    Result<std::unique_ptr<Strategy>> strategy = makeStrategy(config.strategy, config.strategy_parameters);
    assert(strategy.ok());
    Simulation sim(truth, config, starts, std::move(strategy).value());
    PhaseTimes times;
    sim.setProfiler(&times);
    while (true) {
      const auto s0 = Clock::now();
      const bool more = sim.step();
      const double step_s = std::chrono::duration<double>(Clock::now() - s0).count();
      if (!more) break;  // the final call only detects the end
      iteration_samples.push_back(step_s);
      for (std::size_t p = 0; p < kPhaseCount; ++p) phase_samples[p].push_back(times.seconds[p]);
      if (options.after_step) options.after_step(r, sim);
    }
    run_samples.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    report.iterations += sim.iteration();
    report.reachable_cells =
        static_cast<int>(sim.reachableFreeArea() / truth.geometry.cellArea() + 0.5);
    report.status = std::string(toString(sim.status()));
    report.explored_fraction = sim.history().back().explored_fraction;
  }
  report.runs = options.repeat;
  for (std::size_t p = 0; p < kPhaseCount; ++p) report.phase[p] = timeStats(phase_samples[p]);
  report.iteration = timeStats(iteration_samples);
  const double total_run_s = std::accumulate(run_samples.begin(), run_samples.end(), 0.0);
  report.run = timeStats(run_samples);
  report.runs_per_second = total_run_s > 0.0 ? report.runs / total_run_s : 0.0;
  report.cells_per_second =
      report.iteration.mean_s > 0.0 ? report.cells / report.iteration.mean_s : 0.0;
  report.peak_rss_bytes = peakResidentBytes();
  report.search_kernel = toString(resolveSearchKernel(SearchKernel::Fastest));
  return report;
}

std::string formatBenchTable(const BenchReport& r) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line,
                "%d run(s), %lld iterations, %d robots, %d cells (%d reachable free), last run %s "
                "at %.2f %%\n",
                r.runs, static_cast<long long>(r.iterations), r.robots, r.cells, r.reachable_cells,
                r.status.c_str(), 100.0 * r.explored_fraction);
  out += line;
  std::snprintf(line, sizeof line, "%-12s %12s %12s %7s\n", "phase", "mean [us]", "median [us]",
                "share");
  out += line;
  double sum_mean = 0.0;
  for (const TimeStats& s : r.phase) sum_mean += s.mean_s;
  for (std::size_t p = 0; p < kPhaseCount; ++p) {
    const TimeStats& s = r.phase[p];
    std::snprintf(line, sizeof line, "%-12s %12.3f %12.3f %6.1f%%\n",
                  std::string(toString(static_cast<Phase>(p))).c_str(), 1e6 * s.mean_s,
                  1e6 * s.median_s, sum_mean > 0.0 ? 100.0 * s.mean_s / sum_mean : 0.0);
    out += line;
  }
  std::snprintf(line, sizeof line, "%-12s %12.3f %12.3f\n", "iteration", 1e6 * r.iteration.mean_s,
                1e6 * r.iteration.median_s);
  out += line;
  std::snprintf(line, sizeof line,
                "run: mean %.4f s, median %.4f s, %.2f runs/s; %.3g cells/s; peak RSS %.1f MiB; "
                "search kernel %s\n",
                r.run.mean_s, r.run.median_s, r.runs_per_second, r.cells_per_second,
                static_cast<double>(r.peak_rss_bytes) / (1024.0 * 1024.0), r.search_kernel.c_str());
  out += line;
  return out;
}

std::string formatBenchJson(const BenchReport& r) {
  std::string out = "{";
  char buf[512];
  std::snprintf(
      buf, sizeof buf,
      "\"runs\": %d, \"iterations\": %lld, \"robots\": %d, \"cells\": %d, \"reachable_cells\": %d, "
      "\"status\": \"%s\", \"explored_fraction\": %.6g, ",
      r.runs, static_cast<long long>(r.iterations), r.robots, r.cells, r.reachable_cells,
      r.status.c_str(), r.explored_fraction);
  out += buf;
  out += "\"phases\": {";
  for (std::size_t p = 0; p < kPhaseCount; ++p) {
    std::snprintf(buf, sizeof buf, "%s\"%s\": {\"mean_s\": %.9g, \"median_s\": %.9g}",
                  p ? ", " : "", std::string(toString(static_cast<Phase>(p))).c_str(),
                  r.phase[p].mean_s, r.phase[p].median_s);
    out += buf;
  }
  std::snprintf(
      buf, sizeof buf,
      "}, \"iteration\": {\"mean_s\": %.9g, \"median_s\": %.9g}, \"run\": {\"mean_s\": %.9g, "
      "\"median_s\": %.9g}, \"runs_per_second\": %.6g, \"cells_per_second\": %.6g, "
      "\"peak_rss_bytes\": %lld, \"search_kernel\": \"%s\"}\n",
      r.iteration.mean_s, r.iteration.median_s, r.run.mean_s, r.run.median_s, r.runs_per_second,
      r.cells_per_second, static_cast<long long>(r.peak_rss_bytes), r.search_kernel.c_str());
  out += buf;
  return out;
}

}  // namespace dc
