#include "discoverage/io/run_output.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <system_error>

#include "discoverage/io/atomic_file.hpp"
#include "discoverage/io/errors.hpp"
#include "scenario_json.hpp"

namespace dc::io {
namespace {

// Shortest text that reads back to the same double: CSV files then compare bit for bit.
void appendNumber(std::string& out, double v) {
  char buf[32];
  const int n = std::snprintf(buf, sizeof buf, "%.17g", v);
  out.append(buf, static_cast<std::size_t>(n));
}

// The run's configuration as it really ran: the resolved starts, and the strategy's name and
// values from the strategy object itself, so the summary names what decided the run.
nlohmann::json configJson(const Simulation& sim, const RunInfo& info) {
  Scenario s;
  s.config = sim.config();
  s.config.strategy = std::string(sim.strategy().name());
  s.config.strategy_parameters = namedParameterValues(sim.strategy());
  // Absolute, so that the summary can be replayed from any directory.
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(info.map_path, ec);
  // The summary's objects keep their keys sorted, as they always have.
  return nlohmann::json::parse(scenarioJson(s, ec ? info.map_path : absolute.lexically_normal()).dump());
}

}  // namespace

int iterationsTo(const Simulation& sim, double fraction) {
  for (const IterationMetrics& m : sim.history())
    if (m.explored_fraction >= fraction - 1e-9) return m.iteration;
  return -1;
}

std::string metricsCsvHeader(CommModel model, int robots) {
  std::string out =
      "iteration,explored_m2,explored_fraction,optimum_m2,frontier_cells,unemployed_robots,path_length_m";
  // Under limited communication only, so that the files of ideal runs stay as they were.
  if (model == CommModel::Limited) {
    out += ",min_own_fraction";
    for (int r = 0; r < robots; ++r) out += ",own_fraction_" + std::to_string(r);
    out += ",overlap_fraction,found_fraction_std,messages_sent,messages_lost,cells_sent,links,isolated_robots";
  }
  return out;
}

std::string metricsCsv(const Simulation& sim) {
  const bool comm = sim.knowledge() != nullptr;
  const std::size_t robots = sim.robots().size();
  std::string out = metricsCsvHeader(comm ? CommModel::Limited : CommModel::Ideal, static_cast<int>(robots));
  out += '\n';
  for (const IterationMetrics& m : sim.history()) {
    out += std::to_string(m.iteration);
    out += ',';
    appendNumber(out, m.explored_m2);
    out += ',';
    appendNumber(out, m.explored_fraction);
    out += ',';
    appendNumber(out, m.optimum_m2);
    out += ',';
    out += std::to_string(m.frontier_cells);
    out += ',';
    out += std::to_string(m.unemployed_robots);
    out += ',';
    appendNumber(out, m.path_length_m);
    if (comm) {
      const auto k = static_cast<std::size_t>(m.iteration);
      const CommMetrics& c = sim.commHistory()[k];
      out += ',';
      appendNumber(out, c.min_own_fraction);
      for (std::size_t r = 0; r < robots; ++r) {
        out += ',';
        appendNumber(out, sim.ownFractionHistory()[k * robots + r]);
      }
      out += ',';
      appendNumber(out, c.overlap_fraction);
      out += ',';
      appendNumber(out, c.found_fraction_std);
      for (const std::uint64_t v : {c.messages_sent, c.messages_lost, c.cells_sent}) out += ',' + std::to_string(v);
      out += ',' + std::to_string(c.links) + ',' + std::to_string(c.isolated_robots);
    }
    out += '\n';
  }
  return out;
}

static nlohmann::json communicationJson(const Simulation& sim) {
  const std::size_t robots = sim.robots().size();
  const auto& own = sim.ownFractionHistory();
  const auto& comm = sim.commHistory();
  auto first = [](auto&& holds, std::size_t count) {
    for (std::size_t k = 0; k < count; ++k)
      if (holds(k)) return nlohmann::json(static_cast<int>(k));
    return nlohmann::json(nullptr);
  };
  nlohmann::json j;
  j["team_knowledge_99_at"] = first([&](std::size_t k) { return comm[k].min_own_fraction >= 0.99 - 1e-9; }, comm.size());
  // A robot's own map is complete once it holds every cell the team knew when exploration completed.
  const int completed = sim.completedAt();
  const double union_done = completed < 0 ? 0.0 : sim.history()[static_cast<std::size_t>(completed)].explored_fraction;
  nlohmann::json own_complete = nlohmann::json::array(), own_99 = nlohmann::json::array();
  for (std::size_t r = 0; r < robots; ++r) {
    auto at = [&](std::size_t k) { return own[k * robots + r]; };
    own_99.push_back(first([&](std::size_t k) { return at(k) >= 0.99 - 1e-9; }, comm.size()));
    own_complete.push_back(completed < 0 ? nlohmann::json(nullptr)
                                         : first([&](std::size_t k) { return at(k) >= union_done; }, comm.size()));
  }
  j["own_map_99_at"] = own_99;
  j["own_map_completed_at"] = own_complete;
  j["isolated_iterations"] = std::vector<int>(sim.isolatedIterations().begin(), sim.isolatedIterations().end());
  const CommMetrics& last = comm.back();
  j["overlap_fraction"] = last.overlap_fraction;
  j["found_fraction_std"] = last.found_fraction_std;
  j["messages_sent"] = last.messages_sent;
  j["messages_lost"] = last.messages_lost;
  j["cells_sent"] = last.cells_sent;
  return j;
}

std::string trajectoriesCsv(const Simulation& sim) {
  std::string out = "iteration,robot,x,y,heading,mode\n";
  const std::size_t robots = sim.robots().size();
  const auto& t = sim.trajectory();
  for (std::size_t k = 0; k < t.size(); ++k) {
    out += std::to_string(k / robots);
    out += ',';
    out += std::to_string(k % robots);
    out += ',';
    appendNumber(out, t[k].position.x);
    out += ',';
    appendNumber(out, t[k].position.y);
    out += ',';
    appendNumber(out, t[k].heading);
    out += ',';
    out += toString(t[k].mode);
    out += '\n';
  }
  return out;
}

std::string summaryJson(const Simulation& sim, const RunInfo& info) {
  nlohmann::json j;
  j["status"] = std::string(toString(sim.status()));
  j["iterations"] = sim.iteration();
  nlohmann::json to;
  for (int pct : {50, 90, 95, 99, 100}) {
    const int it = iterationsTo(sim, pct / 100.0);
    to[std::to_string(pct)] = it < 0 ? nlohmann::json(nullptr) : nlohmann::json(it);
  }
  j["iterations_to"] = to;
  const IterationMetrics& last = sim.history().back();
  j["explored_fraction"] = last.explored_fraction;
  j["explored_m2"] = last.explored_m2;
  j["explorable_m2"] = sim.explorableArea();
  j["reachable_free_m2"] = sim.reachableFreeArea();
  j["path_length_m"] = last.path_length_m;
  j["exploration_completed_at"] = sim.completedAt() < 0 ? nlohmann::json(nullptr) : nlohmann::json(sim.completedAt());
  j["stall_limit_iterations"] = sim.stallLimit();
  j["iteration_cap"] = sim.iterationCap();
  if (sim.knowledge()) j["communication"] = communicationJson(sim);
  j["config"] = configJson(sim, info);
  j["wall_time_s"] = info.wall_time_s;
  return j.dump(2) + "\n";
}

void writeRunOutputs(const std::filesystem::path& dir, const Simulation& sim, const RunInfo& info) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw OutputError(dir.string() + ": cannot create the output directory: " + ec.message());
  writeFileAtomic(dir / "metrics.csv", metricsCsv(sim));
  writeFileAtomic(dir / "trajectories.csv", trajectoriesCsv(sim));
  writeFileAtomic(dir / "summary.json", summaryJson(sim, info));
}

}  // namespace dc::io
