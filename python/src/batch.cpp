// Batch sweeps from Python: `discoverage batch` without its progress line and plots (report.md and
// report.csv are written), and runs.csv read back as columns.

#include <pybind11/stl.h>

#include <optional>
#include <thread>
#include <unordered_set>

#include "common.hpp"
#include "discoverage/io/batch_output.hpp"
#include "discoverage/io/batch_report.hpp"
#include "discoverage/io/errors.hpp"
#include "discoverage/io/memory_budget.hpp"
#include "discoverage/io/read_file.hpp"
#include "discoverage/io/sweep.hpp"
#include "discoverage/study/statistics.hpp"

namespace dcpy {
namespace {

// As executeBatch in apps/discoverage/batch_command.cpp; returns the runs done by this call.
std::size_t runSweep(const std::filesystem::path& sweep_path, const std::filesystem::path& out,
                     int jobs, bool resume, const std::optional<std::string>& shard_text,
                     const py::object& memory_limit) {
  const std::string sweep_text = dc::io::readFileText(sweep_path);
  const dc::io::Sweep sweep =
      dc::io::parseSweep(sweep_text, sweep_path.string(), sweep_path.parent_path());
  dc::Shard shard;
  if (shard_text) {
    const auto s = dc::parseShard(*shard_text);
    if (!s)
      throw dc::io::InputError(
          "--shard", "expected K/N with 1 <= K <= N, e.g. 2/8; got '" + *shard_text + "'");
    shard = *s;
  }
  if (jobs <= 0) jobs = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const std::vector<dc::RunSpec> mine = dc::shardRuns(dc::expandSweep(sweep.spec), shard);
  const std::uint64_t budget = memoryBudget(memory_limit);
  const int at_once = std::max(1, std::min(jobs, static_cast<int>(mine.size())));
  const std::vector<dc::TruthMap> maps =
      dc::io::loadSweepMapsWithinBudget(sweep, mine, budget, at_once, "memory_limit=");

  const dc::io::BatchLock lock(out);
  const std::vector<dc::RunRecord> done = dc::io::openBatchDirectory(out, sweep_text, resume);
  std::unordered_set<std::string> done_ids;
  for (const dc::RunRecord& r : done) done_ids.insert(r.id);
  std::vector<dc::RunSpec> todo;
  for (const dc::RunSpec& r : mine)
    if (!done_ids.count(r.id)) todo.push_back(r);
  {
    const py::gil_scoped_release release;  // Python strategies take it back while they decide
    dc::runBatch(sweep.spec, todo, maps, jobs,
                 [&](dc::RunResult&& result) { dc::io::appendRun(out, result); });
  }
  const dc::io::RunsTable table = dc::io::readRunsCsv(dc::io::runsCsvPath(out));
  dc::io::ReportContext context;
  context.title = out.string();
  context.recorded_runs = table.records.size();
  context.expected_runs = dc::sweepSize(sweep.spec);
  dc::io::writeReport(out, dc::summarizeBatch(table.records), context);
  return todo.size();
}

template <class T, class F>
py::array_t<T> column(const std::vector<dc::RunRecord>& rows, F get) {
  py::array_t<T> out(static_cast<py::ssize_t>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i)
    out.mutable_at(static_cast<py::ssize_t>(i)) = static_cast<T>(get(rows[i]));
  return out;
}

template <class F>
py::list strings(const std::vector<dc::RunRecord>& rows, F get) {
  py::list out;
  for (const dc::RunRecord& r : rows) out.append(get(r));
  return out;
}

py::dict readRuns(const py::object& where) {
  std::filesystem::path path = toPath(where);
  if (std::filesystem::is_directory(path)) path = dc::io::runsCsvPath(path);
  const dc::io::RunsTable table = dc::io::readRunsCsv(path);
  using R = dc::RunRecord;
  const auto& rows = table.records;
  py::dict d;  // the columns of runs.csv (io/batch_output.hpp), strings as lists
  d["run_id"] = strings(rows, [](const R& r) { return r.id; });
  d["index"] = column<std::int64_t>(rows, [](const R& r) { return r.index; });
  d["map"] = strings(rows, [](const R& r) { return r.map; });
  d["strategy"] = strings(rows, [](const R& r) { return r.strategy; });
  d["strategy_name"] = strings(rows, [](const R& r) { return r.strategy_name; });
  d["team_size"] = column<std::int64_t>(rows, [](const R& r) { return r.team_size; });
  d["range_m"] = column<double>(rows, [](const R& r) { return r.range; });
  d["speed_m_per_it"] = column<double>(rows, [](const R& r) { return r.speed; });
  d["robot_radius_m"] = column<double>(rows, [](const R& r) { return r.robot_radius; });
  d["dynamics"] = strings(rows, [](const R& r) { return r.dynamics; });
  d["start_index"] = column<std::int64_t>(rows, [](const R& r) { return r.start; });
  d["seed"] = column<std::uint64_t>(rows, [](const R& r) { return r.seed; });
  d["starts"] = strings(rows, [](const R& r) {
    py::list s;
    for (const dc::Vec2 p : r.starts) s.append(py::make_tuple(p.x, p.y));
    return s;
  });
  d["status"] = strings(rows, [](const R& r) { return std::string(dc::toString(r.outcome)); });
  d["iterations"] = column<std::int64_t>(rows, [](const R& r) { return r.iterations; });
  static constexpr const char* kMilestoneColumns[] = {"it50", "it90", "it95", "it99", "it100"};
  for (std::size_t k = 0; k < dc::kMilestones.size(); ++k)  // -1: never reached (empty in the file)
    d[kMilestoneColumns[k]] =
        column<std::int64_t>(rows, [k](const R& r) { return r.iterations_to[k]; });
  d["explored_fraction"] = column<double>(rows, [](const R& r) { return r.explored_fraction; });
  d["path_length_m"] = column<double>(rows, [](const R& r) { return r.path_length_m; });
  d["unemployed_robot_iterations"] =
      column<std::int64_t>(rows, [](const R& r) { return r.unemployed_robot_iterations; });
  d["wall_time_s"] = column<double>(rows, [](const R& r) { return r.wall_time_s; });
  d["comm_model"] = strings(rows, [](const R& r) { return std::string(dc::toString(r.comm_model)); });
  d["comm_range_m"] = column<double>(rows, [](const R& r) { return r.comm_range; });  // inf: unlimited
  d["comm_loss"] = column<double>(rows, [](const R& r) { return r.comm_loss; });
  d["comm_latency_it"] = column<std::int64_t>(rows, [](const R& r) { return r.comm_latency; });
  d["team_known_iteration"] =  // -1: never (empty in the file)
      column<std::int64_t>(rows, [](const R& r) { return r.team_known_iteration; });
  d["messages_sent"] = column<std::int64_t>(rows, [](const R& r) { return r.messages_sent; });
  return d;
}

}  // namespace

void bindBatch(py::module_& m) {
  m.def(
      "batch",
      [](const py::object& sweep, const py::object& out, int jobs, bool resume,
         const std::optional<std::string>& shard, const py::object& memory_limit) {
        return runSweep(toPath(sweep), toPath(out), jobs, resume, shard, memory_limit);
      },
      py::arg("sweep"), py::arg("out"), py::kw_only(), py::arg("jobs") = 0,
      py::arg("resume") = false, py::arg("shard") = py::none(),
      py::arg("memory_limit") = py::none(),
      R"doc(batch(sweep, out, *, jobs=0, resume=False, shard=None, memory_limit=None) -> int

Runs the sweep file `sweep` (docs/batch.md) into directory `out` as `discoverage batch` does:
sweep.yaml, runs.csv, curves/, report.md and report.csv (no plots). jobs: worker threads (0 = one
per core); resume: continue an interrupted batch; shard: "K/N"; memory_limit: "4G", "512M", ...
(default 75 % of physical memory): `jobs` runs of the largest kind on each map must fit it
together, or ValueError names the estimate before anything large is allocated. Runs on threads
with the GIL released; Python strategies take it while they decide. Returns the number of runs
done by this call. ValueError/FileNotFoundError carry the CLI's messages.)doc");
  m.def("read_runs", &readRuns, py::arg("path"),
        "read_runs(path) -> dict: runs.csv (or a batch directory's) as columns: NumPy arrays for "
        "numbers "
        "(it50..it100 -1 when never reached), lists for strings and starts.");
}

}  // namespace dcpy
