// `discoverage run` and `discoverage strategies`.

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "render_command.hpp"
#include "discoverage/explore/registry.hpp"
#include "discoverage/io/errors.hpp"
#include "discoverage/io/map_loader.hpp"
#include "discoverage/io/run_output.hpp"
#include "discoverage/io/scenario.hpp"
#include "discoverage/sim/experiment.hpp"

namespace dc::app {
namespace {

struct RunOptions {
  std::string scenario;
  std::string map;
  std::string strategy;
  int robots = 0;
  std::string start;
  double range = 0.0, speed = 0.0, robot_radius = 0.0, theta = 0.0;
  std::string sigma;
  std::uint64_t seed = 0;
  int max_iterations = 0, stall_iterations = 0, coverage_iterations = 0;
  std::string dynamics, geodesic, out;
  std::vector<std::string> params;
  bool quiet = false;
};

bool given(CLI::App* cmd, const char* name) { return cmd->count(name) > 0; }

int execute(CLI::App* cmd, const RunOptions& o, RunRenderHooks& render) {
  io::Scenario scenario;
  std::filesystem::path scenario_path = o.scenario;
  if (o.scenario.empty() && o.map.empty()) scenario_path = dataDirectory() / "scenarios" / "office.yaml";
  if (!scenario_path.empty()) scenario = io::loadScenario(scenario_path);
  SimConfig& c = scenario.config;
  if (!o.map.empty()) scenario.map_path = o.map;
  if (scenario.map_path.empty())
    throw io::InputError(scenario_path.string(), "no map given (add 'map:' to the scenario or pass --map)");
  if (given(cmd, "--strategy")) {
    if (!findStrategy(o.strategy)) throw io::InputError("--strategy", makeStrategy(o.strategy, {}).error().message);
    if (o.strategy != c.strategy) c.strategy_parameters.clear();
    c.strategy = o.strategy;
  }
  if (given(cmd, "--robots")) {
    c.robot_count = o.robots;
    c.starts.clear();
    c.start_headings.clear();
  }
  if (given(cmd, "--start")) io::parseStartList(o.start, "--start", c);
  if (given(cmd, "--range")) c.sensor_range = o.range;
  if (given(cmd, "--speed")) c.speed = o.speed;
  if (given(cmd, "--robot-radius")) c.robot_radius = o.robot_radius;
  if (given(cmd, "--seed")) c.seed = o.seed;
  if (given(cmd, "--max-iterations")) c.max_iterations = o.max_iterations;
  if (given(cmd, "--stall-iterations")) c.stall_iterations = o.stall_iterations;
  if (given(cmd, "--coverage-iterations")) c.coverage_iterations = o.coverage_iterations;
  // The option checks admit only the names of the enums' tables.
  if (given(cmd, "--dynamics")) c.dynamics = parseDynamicsKind(o.dynamics).value();
  if (given(cmd, "--geodesic")) c.distance_mode = parseDistanceMode(o.geodesic).value();
  auto setParam = [&](const std::string& key, double value) {
    for (auto& [k, v] : c.strategy_parameters)
      if (k == key) {
        v = value;
        return;
      }
    c.strategy_parameters.emplace_back(key, value);
  };
  if (given(cmd, "--theta")) setParam("theta", o.theta);
  if (given(cmd, "--sigma")) {
    const auto s = io::parseSigma(o.sigma);
    if (!s) throw io::InputError("--sigma", "expected a positive number of metres or 'auto', got '" + o.sigma + "'");
    setParam("sigma", *s);
  }
  for (const std::string& kv : o.params) {
    const auto eq = kv.find('=');
    char* end = nullptr;
    const double v = eq == std::string::npos ? 0.0 : std::strtod(kv.c_str() + eq + 1, &end);
    if (eq == std::string::npos || end == kv.c_str() + eq + 1 || *end != '\0')
      throw io::InputError("--param", "expected NAME=NUMBER, got '" + kv + "'");
    setParam(kv.substr(0, eq), v);
  }
  // Configuration and strategy errors are reported before the map is read.
  if (const Status s = validateConfig(c); !s) throw io::InputError("configuration", s.error().message);
  Result<std::unique_ptr<Strategy>> strategy = makeStrategy(c.strategy, c.strategy_parameters);
  if (!strategy) throw io::InputError("strategy", strategy.error().message);

  Result<std::unique_ptr<Simulation>> made =
      makeSimulation(io::loadMap(scenario.map_path), c, std::move(strategy).value());
  if (!made) {
    const Error& e = made.error();
    throw io::InputError(e.where == "starts" ? scenario.map_path.string() : e.where, e.message);
  }
  Simulation& sim = *made.value();

  std::filesystem::path out_dir = o.out;
  if (out_dir.empty()) {
    if (scenario.output_dir) {
      out_dir = *scenario.output_dir;
    } else {
      out_dir = std::filesystem::path("runs") /
                (scenario.map_path.stem().string() + "-" + c.strategy + "-seed" + std::to_string(c.seed));
    }
  }

  const bool progress = !o.quiet && isatty(STDERR_FILENO);
  const auto t0 = std::chrono::steady_clock::now();
  auto last_print = t0;
  render.begin(sim, out_dir);
  while (sim.step()) {
    render.afterStep(sim);
    const auto now = std::chrono::steady_clock::now();
    if (progress && now - last_print > std::chrono::milliseconds(200)) {
      last_print = now;
      const IterationMetrics& m = sim.history().back();
      std::fprintf(stderr, "\riteration %6d  explored %6.2f %%  frontier cells %6d", m.iteration,
                   100.0 * m.explored_fraction, m.frontier_cells);
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (progress) std::fprintf(stderr, "\r%70s\r", "");
  io::writeRunOutputs(out_dir, sim, {scenario.map_path, wall});
  const std::string pictures = render.finish(sim);
  if (!o.quiet) {
    const IterationMetrics& m = sim.history().back();
    std::printf("%s: %s after %d iterations, explored %.2f %% of %.1f m2, path %.1f m, %.3f s (%.3f ms/iteration)\n",
                c.strategy.c_str(), std::string(toString(sim.status())).c_str(), sim.iteration(),
                100.0 * m.explored_fraction, sim.reachableFreeArea(), m.path_length_m, wall,
                sim.iteration() > 0 ? 1000.0 * wall / sim.iteration() : 0.0);
    std::printf("wrote %s/{metrics.csv,trajectories.csv,summary.json}\n", out_dir.string().c_str());
    if (!pictures.empty()) std::printf("wrote %s/{%s}\n", out_dir.string().c_str(), pictures.c_str());
  }
  return 0;
}

}  // namespace

std::filesystem::path dataDirectory() {
  if (const char* env = std::getenv("DISCOVERAGE_DATA_DIR")) return env;
  return DISCOVERAGE_DATA_DIR;
}

std::function<int()> addRunCommand(CLI::App& app) {
  auto opts = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Run one exploration simulation and write metrics.csv, trajectories.csv and summary.json.\n"
             "Without SCENARIO and --map, runs the bundled office scenario (paper Fig. 4 setting).\n"
             "Flags override the scenario file.");
  cmd->add_option("scenario", opts->scenario, "Scenario file (YAML)")->check(CLI::ExistingFile);
  cmd->add_option("--map", opts->map, "Map: ROS map_server YAML, or a text map (.txt)")->check(CLI::ExistingFile);
  std::vector<std::string> names;
  for (const auto& s : strategies()) names.emplace_back(s.name);
  cmd->add_option("--strategy", opts->strategy, "Exploration strategy")->check(CLI::IsMember(names));
  cmd->add_option("--robots", opts->robots, "Number of robots at random seeded starts")->check(CLI::PositiveNumber);
  cmd->add_option("--start", opts->start, "Start positions \"x,y;x,y\" [m] (optional heading: x,y,h [rad])");
  cmd->add_option("--range", opts->range, "Sensing radius r [m] (default 2)");
  cmd->add_option("--speed", opts->speed, "Speed v [m/iteration] (default 0.1)");
  cmd->add_option("--robot-radius", opts->robot_radius, "Robot radius [m]; obstacles are inflated by it (default 0)");
  cmd->add_option("--theta", opts->theta, "DisCoverage angular standard deviation theta [rad] (default 0.5)");
  cmd->add_option("--sigma", opts->sigma, "DisCoverage distance standard deviation sigma [m] or 'auto' (default auto)");
  cmd->add_option("--param", opts->params, "Any strategy tunable as NAME=VALUE (see `discoverage strategies`)");
  cmd->add_option("--seed", opts->seed, "Seed for random starts and noise (default 1)");
  cmd->add_option("--max-iterations", opts->max_iterations, "Iteration cap (default 20000)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--stall-iterations", opts->stall_iterations,
                  "Stop as stalled when the explored area has not grown this long; 0 = auto (default)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--coverage-iterations", opts->coverage_iterations,
                  "Iterations of coverage after exploration completes (default 0)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--dynamics", opts->dynamics, "integrator (default) or unicycle")
      ->check(CLI::IsMember(kDynamicsKindNames.names()));
  cmd->add_option("--geodesic", opts->geodesic, "Geodesic distances: octile (default) or any-angle")
      ->check(CLI::IsMember(kDistanceModeNames.names()));
  cmd->add_option("--out", opts->out, "Output directory (default runs/<map>-<strategy>-seed<seed>)");
  cmd->add_flag("--quiet,-q", opts->quiet, "Print nothing on success");
  auto render = addRunRenderOptions(cmd);
  return [cmd, opts, render] { return execute(cmd, *opts, *render); };
}

std::function<int()> addStrategiesCommand(CLI::App& app) {
  app.add_subcommand("strategies", "List the exploration strategies and their tunables.");
  return [] {
    for (const StrategyInfo& s : strategies()) {
      std::printf("%s  (%s)\n", std::string(s.name).c_str(), std::string(s.citation).c_str());
      if (s.parameters.empty()) std::printf("    no tunables\n");
      for (const ParameterSpec& p : s.parameters)
        std::printf("    %-22s default %-8g [%g, %g] %s\n        %s\n", std::string(p.name).c_str(), p.default_value,
                    p.min_value, p.max_value, std::string(p.unit).c_str(), std::string(p.doc).c_str());
    }
    return 0;
  };
}

}  // namespace dc::app
