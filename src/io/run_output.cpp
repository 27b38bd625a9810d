#include "discoverage/io/run_output.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <system_error>

#include "discoverage/io/atomic_file.hpp"
#include "discoverage/io/errors.hpp"

namespace dc::io {
namespace {

// Shortest text that reads back to the same double: CSV files then compare bit for bit.
void appendNumber(std::string& out, double v) {
  char buf[32];
  const int n = std::snprintf(buf, sizeof buf, "%.17g", v);
  out.append(buf, static_cast<std::size_t>(n));
}

nlohmann::json configJson(const Simulation& sim, const RunInfo& info) {
  const SimConfig& c = sim.config();
  nlohmann::json j;
  // Absolute, so that the summary can be replayed from any directory.
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(info.map_path, ec);
  j["map"] = (ec ? info.map_path : absolute.lexically_normal()).string();
  nlohmann::json starts = nlohmann::json::array();
  for (std::size_t i = 0; i < c.starts.size(); ++i) {
    const double h = c.start_headings.empty() ? 0.0 : c.start_headings[i];
    starts.push_back({c.starts[i].x, c.starts[i].y, h});
  }
  j["robots"] = {
      {"count", c.starts.size()},
      {"starts", starts},
      {"dynamics", std::string(toString(c.dynamics))},
      {"range", c.sensor_range},
      {"speed", c.speed},
      {"radius", c.robot_radius},
      {"unicycle",
       {{"turn_rate", c.unicycle.turn_rate},
        {"heading_tolerance", c.unicycle.heading_tolerance},
        {"gain", c.unicycle.gain},
        {"heading_noise", c.unicycle.heading_noise},
        {"position_noise", c.unicycle.position_noise}}},
  };
  // From the strategy object itself, so the summary names what really decided the run.
  nlohmann::json strategy;
  strategy["name"] = std::string(sim.strategy().name());
  for (const auto& [name, value] : namedParameterValues(sim.strategy())) strategy[name] = value;
  j["strategy"] = strategy;
  j["geodesic"] = std::string(toString(c.distance_mode));
  j["seed"] = c.seed;
  j["limits"] = {{"max_iterations", c.max_iterations},
                 {"stall_iterations", c.stall_iterations},
                 {"coverage_iterations", c.coverage_iterations}};
  return j;
}

}  // namespace

int iterationsTo(const Simulation& sim, double fraction) {
  for (const IterationMetrics& m : sim.history())
    if (m.explored_fraction >= fraction - 1e-9) return m.iteration;
  return -1;
}

std::string metricsCsv(const Simulation& sim) {
  std::string out =
      "iteration,explored_m2,explored_fraction,optimum_m2,frontier_cells,unemployed_robots,path_length_m\n";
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
    out += '\n';
  }
  return out;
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
  j["reachable_free_m2"] = sim.reachableFreeArea();
  j["path_length_m"] = last.path_length_m;
  j["exploration_completed_at"] = sim.completedAt() < 0 ? nlohmann::json(nullptr) : nlohmann::json(sim.completedAt());
  j["stall_limit_iterations"] = sim.stallLimit();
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
