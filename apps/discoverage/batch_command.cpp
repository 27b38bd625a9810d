// `discoverage batch`, `discoverage merge` and `discoverage report` (docs/batch.md).

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <thread>
#include <unordered_map>
#include <unordered_set>

#include "commands.hpp"
#include "option_checks.hpp"
#include "progress_line.hpp"
#include "report_plots.hpp"
#include "discoverage/io/batch_output.hpp"
#include "discoverage/io/batch_report.hpp"
#include "discoverage/io/errors.hpp"
#include "discoverage/io/memory_budget.hpp"
#include "discoverage/io/read_file.hpp"
#include "discoverage/io/sweep.hpp"
#include "discoverage/study/statistics.hpp"

namespace dc::app {
namespace {

struct BatchOptions {
  std::string sweep, out, shard, memory_limit;
  int jobs = 0;
  bool resume = false, quiet = false;
};
struct MergeOptions {
  std::vector<std::string> inputs;
  std::string out;
  bool quiet = false;
};
struct ReportOptions {
  std::string dir;
  bool quiet = false;
};

// Writes report.md / report.csv and the plots of `dir` from its runs.csv and curves; returns the
// number of runs reported.
struct ReportWritten {
  std::size_t runs = 0;
  std::size_t plot_groups = 0;
};

ReportWritten writeDirectoryReport(const std::filesystem::path& dir) {
  const io::RunsTable table = io::readRunsCsv(io::runsCsvPath(dir));
  io::ReportContext context;
  context.title = dir.string();
  context.recorded_runs = table.records.size();
  const std::filesystem::path sweep = io::sweepCopyPath(dir);
  if (std::filesystem::exists(sweep))
    context.expected_runs =
        sweepSize(io::parseSweep(io::readFileText(sweep), sweep.string(), dir).spec);
  const std::vector<io::ReportPlotLinks> plots = writeReportPlots(dir, table.records);
  io::writeReport(dir, summarizeBatch(table.records), context, plots);
  return {table.records.size(), plots.size()};
}

std::string duration(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  return buf;
}

int executeBatch(const BatchOptions& o) {
  const std::filesystem::path sweep_path = o.sweep;
  const std::string sweep_text = io::readFileText(sweep_path);
  const io::Sweep sweep = io::parseSweep(sweep_text, sweep_path.string(), sweep_path.parent_path());
  Shard shard;
  if (!o.shard.empty()) {
    const auto s = parseShard(o.shard);
    if (!s)
      throw io::InputError("--shard",
                           "expected K/N with 1 <= K <= N, e.g. 2/8; got '" + o.shard + "'");
    shard = *s;
  }
  const int jobs =
      o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));

  const std::vector<RunSpec> all = expandSweep(sweep.spec);
  const std::vector<RunSpec> mine = shardRuns(all, shard);
  // Every worker holds one run: `jobs` runs of the largest kind on a map must fit the budget
  // together, checked from each map's declared size before its cells are decoded and again on
  // the loaded map.
  const std::uint64_t budget = o.memory_limit.empty() ? io::defaultMemoryBudget()
                                                      : io::parseMemorySize(o.memory_limit, "--memory-limit");
  const int at_once = std::max(1, std::min(jobs, static_cast<int>(mine.size())));
  const std::vector<TruthMap> maps =
      io::loadSweepMapsWithinBudget(sweep, mine, budget, at_once, "--memory-limit");

  const io::BatchLock lock(o.out);  // held until the batch and its report are written
  if (!lock.held())
    std::fprintf(stderr,
                 "discoverage: warning: cannot lock %s (%s); make sure no other batch writes it\n",
                 o.out.c_str(), lock.unavailable().c_str());
  int repaired = 0;
  const std::vector<RunRecord> done =
      io::openBatchDirectory(o.out, sweep_text, o.resume, &repaired);
  std::unordered_set<std::string> done_ids;
  for (const RunRecord& r : done) done_ids.insert(r.id);
  std::vector<RunSpec> todo;
  for (const RunSpec& r : mine)
    if (!done_ids.count(r.id)) todo.push_back(r);
  const std::size_t skipped = mine.size() - todo.size();
  if (repaired > 0 && !o.quiet)
    std::fprintf(stderr, "discoverage: dropped %d incomplete row(s) of %s; those runs are redone\n",
                 repaired, io::runsCsvPath(o.out).string().c_str());

  ProgressLine progress(!o.quiet);
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t finished = 0, invalid = 0;
  runBatch(sweep.spec, todo, maps, jobs, [&](RunResult&& result) {
    io::appendRun(o.out, result);
    ++finished;
    if (result.record.outcome == RunOutcome::InvalidStart) ++invalid;
    // The first and the last run always show.
    if (progress.due(finished == 1 || finished == todo.size())) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double rate = elapsed > 0.0 ? static_cast<double>(finished) / elapsed : 0.0;
      const double eta = rate > 0.0 ? static_cast<double>(todo.size() - finished) / rate : 0.0;
      std::fprintf(stderr, "\r%zu/%zu runs  %.2f runs/s  ETA %s   ", skipped + finished,
                   mine.size(), rate, duration(eta).c_str());
    }
  });
  if (progress.on() && !todo.empty()) std::fprintf(stderr, "\n");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::size_t reported = writeDirectoryReport(o.out).runs;
  if (!o.quiet) {
    std::printf(
        "batch: %zu run(s) done in %s on %d thread(s), %zu already done; shard %d/%d has %zu of "
        "%zu runs; "
        "%zu in %s/runs.csv, report in %s/report.md\n",
        finished, duration(wall).c_str(), jobs, skipped, shard.k, shard.n, mine.size(), all.size(),
        reported, o.out.c_str(), o.out.c_str());
    if (invalid > 0)
      std::printf("batch: %zu run(s) had no valid start configuration (status invalid_start)\n",
                  invalid);
  }
  return 0;
}

// "a, b, c and 7 more"
std::string listSome(const std::vector<std::string>& ids) {
  std::string out;
  const std::size_t shown = std::min<std::size_t>(ids.size(), 8);
  for (std::size_t i = 0; i < shown; ++i) out += (i ? ", " : "") + ids[i];
  if (ids.size() > shown) out += " and " + std::to_string(ids.size() - shown) + " more";
  return out;
}

int executeMerge(const MergeOptions& o) {
  std::vector<io::BatchDirectory> inputs;
  for (const std::string& dir : o.inputs) {
    inputs.push_back(io::readBatchDirectory(dir));
    if (inputs.back().sweep_text != inputs.front().sweep_text)
      throw io::InputError(io::sweepCopyPath(dir).string(),
                           "differs from " + io::sweepCopyPath(o.inputs.front()).string() +
                               ": shards of different sweeps cannot be merged");
  }
  const std::filesystem::path first_sweep = io::sweepCopyPath(o.inputs.front());
  const io::Sweep sweep =
      io::parseSweep(inputs.front().sweep_text, first_sweep.string(), o.inputs.front());

  std::vector<RunRecord> records;
  std::vector<std::filesystem::path> sources;
  std::vector<std::string> ids;
  std::unordered_map<std::string, std::string> where;  // id -> directories holding it
  for (std::size_t d = 0; d < inputs.size(); ++d) {
    const std::unordered_set<std::string> no_curve(inputs[d].missing_curves.begin(),
                                                   inputs[d].missing_curves.end());
    for (const RunRecord& r : inputs[d].runs.records) {
      if (no_curve.count(r.id)) continue;  // counts as missing: resume that shard first
      ids.push_back(r.id);
      where[r.id] += (where[r.id].empty() ? "" : " and ") + o.inputs[d];
      records.push_back(r);
      sources.emplace_back(o.inputs[d]);
    }
  }
  const CoverageCheck check = checkCoverage(expandSweep(sweep.spec), ids);
  if (!check.ok()) {
    std::string m = "cannot merge:";
    if (!check.missing.empty())
      m += "\n  " + std::to_string(check.missing.size()) +
           " run(s) missing (resume their shard): " + listSome(check.missing);
    if (!check.duplicated.empty()) {
      m += "\n  " + std::to_string(check.duplicated.size()) +
           " run(s) duplicated: " + listSome(check.duplicated);
      m += " (e.g. " + check.duplicated.front() + " in " + where[check.duplicated.front()] + ")";
    }
    if (!check.unexpected.empty())
      m += "\n  " + std::to_string(check.unexpected.size()) +
           " run(s) not in the sweep: " + listSome(check.unexpected);
    throw io::InputError(o.inputs.front(), m);
  }
  io::writeMergedDirectory(o.out, inputs.front().sweep_text, records, sources);
  writeDirectoryReport(o.out);
  if (!o.quiet)
    std::printf("merge: %zu runs from %zu directories into %s (report in %s/report.md)\n",
                records.size(), inputs.size(), o.out.c_str(), o.out.c_str());
  return 0;
}

}  // namespace

std::function<int()> addBatchCommands(CLI::App& app) {
  auto b = std::make_shared<BatchOptions>();
  CLI::App* batch = app.add_subcommand(
      "batch",
      "Run a sweep (maps x strategies x team sizes x ranges x speeds x seeded starts) on worker "
      "threads;\n"
      "writes DIR/runs.csv, DIR/curves/, DIR/report.{md,csv} and DIR/plots/. See docs/batch.md.");
  batch->add_option("sweep", b->sweep, "Sweep file (YAML)")->required()->check(CLI::ExistingFile);
  batch->add_option("--out", b->out, "Output directory (must be new or empty unless --resume)")
      ->required();
  batch->add_option("--jobs,-j", b->jobs, "Worker threads (default: all cores)")
      ->check(positiveWhole());
  batch->add_option("--shard", b->shard,
                    "Run only slice K of N (1-based), runs with index mod N = K - 1");
  batch->add_flag("--resume", b->resume,
                  "Continue the batch in --out: skip finished runs, redo the rest");
  batch->add_option("--memory-limit", b->memory_limit,
                    "Refuse a sweep whose --jobs parallel runs need more than SIZE together by "
                    "estimate, e.g. 8G (default: 75 % of physical memory)")
      ->type_name("SIZE");
  batch->add_flag("--quiet,-q", b->quiet, "No progress line and no summary");

  auto m = std::make_shared<MergeOptions>();
  CLI::App* merge = app.add_subcommand(
      "merge",
      "Combine shard directories of one sweep; fails naming runs that are missing or duplicated.");
  merge->add_option("dirs", m->inputs, "Shard output directories")
      ->required()
      ->check(CLI::ExistingDirectory);
  merge->add_option("--out", m->out, "Merged output directory (must be new or empty)")->required();
  merge->add_flag("--quiet,-q", m->quiet, "Print nothing on success");

  auto r = std::make_shared<ReportOptions>();
  CLI::App* report =
      app.add_subcommand("report",
                         "(Re)write DIR/report.md, DIR/report.csv and the plots DIR/plots/*.png\n"
                         "(coverage_<group>.png: mean explored fraction with min-max band per "
                         "strategy;\n"
                         "box99_<group>.png: iterations to 99 %) from DIR/runs.csv and "
                         "DIR/curves/.");
  report->add_option("dir", r->dir, "Batch output directory")
      ->required()
      ->check(CLI::ExistingDirectory);
  report->add_flag("--quiet,-q", r->quiet, "Print nothing on success");

  return [=] {
    if (batch->parsed()) return executeBatch(*b);
    if (merge->parsed()) return executeMerge(*m);
    if (report->parsed()) {
      std::error_code ec;
      if (!std::filesystem::exists(io::runsCsvPath(r->dir), ec) &&
          !std::filesystem::exists(io::sweepCopyPath(r->dir), ec))
        throw io::InputError(r->dir, "not a batch output directory (it has no runs.csv and no sweep.yaml)");
      const ReportWritten w = writeDirectoryReport(r->dir);
      if (!r->quiet)
        std::printf("report: %zu runs, wrote %s/report.md and report.csv%s\n", w.runs, r->dir.c_str(),
                    w.plot_groups > 0 ? " and plots/" : "");
      return 0;
    }
    return -1;
  };
}

}  // namespace dc::app
