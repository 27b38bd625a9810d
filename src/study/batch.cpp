#include "discoverage/study/batch.hpp"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <charconv>
#include <chrono>
#include <exception>
#include <mutex>
#include <random>
#include <thread>
#include <unordered_map>
#include <unordered_set>

#include "discoverage/sim/experiment.hpp"

namespace dc {
namespace {

std::string number(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Labels may hold '(' ',' ')' which are awkward in file names; ids are used as file names.
std::string slug(std::string_view label) {
  std::string out;
  for (const char ch : label) {
    const bool keep = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                      (ch >= '0' && ch <= '9') || ch == '.' || ch == '-' || ch == '=';
    if (keep)
      out += ch;
    else if (ch != ')')
      out += '-';
  }
  return out;
}

}  // namespace

std::size_t sweepSize(const SweepSpec& s) {
  return s.maps.size() * s.team_sizes.size() * static_cast<std::size_t>(std::max(s.starts, 0)) *
         s.strategies.size() * s.ranges.size() * s.speeds.size() * s.comm_ranges.size() *
         s.comm_losses.size() * s.comm_latencies.size();
}

std::uint64_t startSeed(std::uint64_t base_seed, std::string_view map_name, int team_size,
                        int start_index) {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a: stable across platforms, unlike std::hash
  for (const char ch : map_name) {
    h ^= static_cast<unsigned char>(ch);
    h *= 0x100000001b3ULL;
  }
  std::uint64_t x = splitmix64(base_seed ^ h);
  x = splitmix64(x ^ static_cast<std::uint64_t>(team_size));
  return splitmix64(x ^ static_cast<std::uint64_t>(start_index));
}

std::vector<RunSpec> expandSweep(const SweepSpec& s) {
  std::vector<RunSpec> runs;
  runs.reserve(sweepSize(s));
  for (int m = 0; m < static_cast<int>(s.maps.size()); ++m)
    for (int t = 0; t < static_cast<int>(s.team_sizes.size()); ++t)
      for (int st = 0; st < s.starts; ++st) {
        const std::uint64_t seed = startSeed(s.seed, s.maps[static_cast<std::size_t>(m)],
                                             s.team_sizes[static_cast<std::size_t>(t)], st);
        for (int v = 0; v < static_cast<int>(s.strategies.size()); ++v)
          for (int r = 0; r < static_cast<int>(s.ranges.size()); ++r)
            for (int sp = 0; sp < static_cast<int>(s.speeds.size()); ++sp)
              for (int cr = 0; cr < static_cast<int>(s.comm_ranges.size()); ++cr)
                for (int cl = 0; cl < static_cast<int>(s.comm_losses.size()); ++cl)
                  for (int cd = 0; cd < static_cast<int>(s.comm_latencies.size()); ++cd) {
                    RunSpec run;
                    run.index = runs.size();
                    run.map = m;
                    run.team = t;
                    run.start = st;
                    run.strategy = v;
                    run.range = r;
                    run.speed = sp;
                    run.comm_range = cr;
                    run.comm_loss = cl;
                    run.comm_latency = cd;
                    run.seed = seed;
                    run.id = s.maps[static_cast<std::size_t>(m)] + "_n" +
                             std::to_string(s.team_sizes[static_cast<std::size_t>(t)]) + "_s" +
                             std::to_string(st) + "_" +
                             slug(s.strategies[static_cast<std::size_t>(v)].label) + "_r" +
                             number(s.ranges[static_cast<std::size_t>(r)]) + "_v" +
                             number(s.speeds[static_cast<std::size_t>(sp)]);
                    // Ideal runs keep the ids they had before communication was an axis.
                    if (s.base.comm.model == CommModel::Limited)
                      run.id += "_c" + number(s.comm_ranges[static_cast<std::size_t>(cr)]) + "_l" +
                                number(s.comm_losses[static_cast<std::size_t>(cl)]) + "_d" +
                                std::to_string(s.comm_latencies[static_cast<std::size_t>(cd)]);
                    runs.push_back(std::move(run));
                  }
      }
  return runs;
}

std::optional<Shard> parseShard(std::string_view text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string_view::npos) return std::nullopt;
  auto whole = [](std::string_view t) -> std::optional<int> {
    int v = 0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || ec != std::errc() || ptr != t.data() + t.size()) return std::nullopt;
    return v;
  };
  const auto k = whole(text.substr(0, slash));
  const auto n = whole(text.substr(slash + 1));
  if (!k || !n || *n < 1 || *n > 1'000'000 || *k < 1 || *k > *n) return std::nullopt;
  return Shard{*k, *n};
}

std::vector<RunSpec> shardRuns(std::span<const RunSpec> runs, Shard shard) {
  assert(shard.n >= 1 && shard.k >= 1 && shard.k <= shard.n);
  std::vector<RunSpec> out;
  for (const RunSpec& r : runs)
    if (r.index % static_cast<std::size_t>(shard.n) == static_cast<std::size_t>(shard.k - 1))
      out.push_back(r);
  return out;
}

SimConfig runConfig(const SweepSpec& s, const RunSpec& run) {
  SimConfig c = s.base;
  const StrategyVariant& v = s.strategies[static_cast<std::size_t>(run.strategy)];
  c.robot_count = s.team_sizes[static_cast<std::size_t>(run.team)];
  c.starts.clear();
  c.start_headings.clear();
  c.strategy = v.name;
  c.strategy_parameters = v.parameters;
  c.sensor_range = s.ranges[static_cast<std::size_t>(run.range)];
  c.speed = s.speeds[static_cast<std::size_t>(run.speed)];
  if (c.comm.model == CommModel::Limited) {
    c.comm.range = s.comm_ranges[static_cast<std::size_t>(run.comm_range)];
    c.comm.loss = s.comm_losses[static_cast<std::size_t>(run.comm_loss)];
    c.comm.latency = s.comm_latencies[static_cast<std::size_t>(run.comm_latency)];
  }
  c.seed = run.seed;
  return c;
}

RunResult executeRun(const SweepSpec& s, const RunSpec& run, const TruthMap& truth) {
  const auto t0 = std::chrono::steady_clock::now();
  SimConfig c = runConfig(s, run);
  RunResult out;
  RunRecord& rec = out.record;
  const StrategyVariant& v = s.strategies[static_cast<std::size_t>(run.strategy)];
  rec.id = run.id;
  rec.index = run.index;
  rec.map = s.maps[static_cast<std::size_t>(run.map)];
  rec.strategy = v.label;
  rec.strategy_name = v.name;
  rec.dynamics = std::string(toString(c.dynamics));
  rec.team_size = c.robot_count;
  rec.start = run.start;
  rec.range = c.sensor_range;
  rec.speed = c.speed;
  rec.robot_radius = c.robot_radius;
  rec.seed = run.seed;
  rec.comm_model = c.comm.model;
  if (c.comm.model == CommModel::Limited) {
    rec.comm_range = c.comm.range;
    rec.comm_loss = c.comm.loss;
    rec.comm_latency = c.comm.latency;
  }
  rec.iterations_to.fill(-1);

  // The same starts as `discoverage run --seed`, so a run can be repeated there.
  Result<std::vector<Vec2>> starts = resolveStarts(truth, c);
  if (!starts) {
    rec.outcome = RunOutcome::InvalidStart;
    return out;
  }
  rec.starts = std::move(starts).value();
  Result<std::unique_ptr<Strategy>> strategy = makeStrategy(c.strategy, c.strategy_parameters);
  assert(strategy.ok() && "sweep strategies are validated when parsed");
  Simulation sim(truth, c, rec.starts, std::move(strategy).value());
  sim.run();

  switch (sim.status()) {
    case RunStatus::Complete:
      rec.outcome = RunOutcome::Complete;
      break;
    case RunStatus::MaxIterations:
      rec.outcome = RunOutcome::MaxIterations;
      break;
    case RunStatus::Stalled:
    case RunStatus::Running:
      rec.outcome = RunOutcome::Stalled;
      break;
  }
  rec.iterations = sim.iteration();
  out.curve.reserve(sim.history().size());
  for (const IterationMetrics& m : sim.history()) {
    out.curve.push_back(m.explored_fraction);
    rec.unemployed_robot_iterations += m.unemployed_robots;
    for (std::size_t i = 0; i < kMilestones.size(); ++i)
      if (rec.iterations_to[i] < 0 && m.explored_fraction >= kMilestones[i] - 1e-9)
        rec.iterations_to[i] = m.iteration;
  }
  rec.team_known_iteration = rec.iterations_to[3];  // it99: under Ideal every robot knows the union
  if (c.comm.model == CommModel::Limited) {
    rec.team_known_iteration = -1;
    for (std::size_t k = 0; k < sim.commHistory().size(); ++k)
      if (sim.commHistory()[k].min_own_fraction >= 0.99 - 1e-9) {
        rec.team_known_iteration = static_cast<int>(k);
        break;
      }
    if (!sim.commHistory().empty())
      rec.messages_sent = static_cast<long long>(sim.commHistory().back().messages_sent);
  }
  rec.explored_fraction = sim.history().back().explored_fraction;
  rec.path_length_m = sim.history().back().path_length_m;
  rec.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

void runBatch(const SweepSpec& spec, std::span<const RunSpec> runs, std::span<const TruthMap> maps,
              int jobs, const std::function<void(RunResult&&)>& sink) {
  assert(jobs >= 1);
  assert(maps.size() == spec.maps.size());
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex sink_mutex, failure_mutex;
  std::exception_ptr failure;
  auto fail = [&] {
    const std::lock_guard lock(failure_mutex);
    if (!failure) failure = std::current_exception();
    stop.store(true);
  };
  auto worker = [&] {
    while (!stop.load()) {
      const std::size_t i = next.fetch_add(1);
      if (i >= runs.size()) return;
      RunResult result;
      try {
        result = executeRun(spec, runs[i], maps[static_cast<std::size_t>(runs[i].map)]);
      } catch (...) {
        fail();
        return;
      }
      // `stop` is set before the sink lock is released, so no result is handed over after a
      // failed sink call.
      const std::lock_guard lock(sink_mutex);
      if (stop.load()) return;
      try {
        sink(std::move(result));
      } catch (...) {
        fail();
        return;
      }
    }
  };
  const int threads =
      static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(jobs), runs.size()));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  if (threads > 0) worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

CoverageCheck checkCoverage(std::span<const RunSpec> expected, std::span<const std::string> found) {
  std::unordered_map<std::string, int> seen;
  for (const std::string& id : found) ++seen[id];
  CoverageCheck out;
  std::unordered_set<std::string> known;
  for (const RunSpec& r : expected) {
    known.insert(r.id);
    const auto it = seen.find(r.id);
    if (it == seen.end())
      out.missing.push_back(r.id);
    else if (it->second > 1)
      out.duplicated.push_back(r.id);
  }
  std::unordered_set<std::string> reported;
  for (const std::string& id : found)
    if (!known.count(id) && reported.insert(id).second) {
      out.unexpected.push_back(id);
      if (seen[id] > 1) out.duplicated.push_back(id);
    }
  return out;
}

}  // namespace dc
