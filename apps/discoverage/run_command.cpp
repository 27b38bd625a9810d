// `discoverage run` and `discoverage strategies`.

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "option_checks.hpp"
#include "progress_line.hpp"
#include "render_command.hpp"
#include "discoverage/explore/registry.hpp"
#include "discoverage/io/errors.hpp"
#include "discoverage/io/map_loader.hpp"
#include "discoverage/io/memory_budget.hpp"
#include "discoverage/io/run_options.hpp"
#include "discoverage/io/run_output.hpp"
#include "discoverage/io/scenario.hpp"
#include "discoverage/sim/experiment.hpp"

namespace dc::app {
namespace {

struct RunOptions {
  std::string scenario;
  std::string map;
  std::vector<std::string> values = std::vector<std::string>(io::runOptions().size());
  std::vector<std::string> params, sets;
  std::string out;
  std::string memory_limit;
  bool out_given = false;
  bool overwrite = false;
  bool quiet = false;
};

bool given(CLI::App* cmd, const char* name) { return cmd->count(name) > 0; }

bool holdsRunOutputs(const std::filesystem::path& dir) {
  std::error_code ec;
  for (const char* name : {"summary.json", "metrics.csv", "trajectories.csv"})
    if (std::filesystem::exists(dir / name, ec)) return true;
  return false;
}

int execute(CLI::App* cmd, const RunOptions& o, RunRenderHooks& render) {
  io::Scenario scenario;
  std::filesystem::path scenario_path = o.scenario;
  if (o.scenario.empty() && o.map.empty()) scenario_path = dataDirectory() / "scenarios" / "office.yaml";
  if (!scenario_path.empty()) scenario = io::loadScenario(scenario_path);
  SimConfig& c = scenario.config;
  if (!o.map.empty()) scenario.map_path = o.map;
  // Flags apply in the order of io::runOptions(), then --param and --set in the order given.
  for (std::size_t i = 0; i < io::runOptions().size(); ++i) {
    const io::RunOption& f = io::runOptions()[i];
    const std::string flag(f.flag);
    if (!given(cmd, flag.c_str())) continue;
    const std::string value = f.flag == "--start" ? io::startListYaml(o.values[i]) : o.values[i];
    io::setScenarioKey(scenario, f.key, value, f.flag);
  }
  applyParamsAndSets(scenario, o.params, o.sets);
  if (scenario.map_path.empty())
    throw io::InputError(scenario_path.string(), "no map given (add 'map:' to the scenario or pass --map)");
  if (o.out_given && o.out.empty()) throw io::InputError("--out", "the output directory is empty");
  // Configuration and strategy errors are reported before the map is read.
  if (const Status s = validateConfig(c); !s) throw io::InputError("configuration", s.error().message);
  Result<std::unique_ptr<Strategy>> strategy = makeStrategy(c.strategy, c.strategy_parameters);
  if (!strategy) throw io::InputError("strategy", strategy.error().message);

  // The map's declared size is checked against the memory budget before its cells are decoded,
  // and the loaded map (with its resolution) once more before the run allocates anything.
  const std::uint64_t budget = o.memory_limit.empty() ? io::defaultMemoryBudget()
                                                      : io::parseMemorySize(o.memory_limit, "--memory-limit");
  TruthMap truth =
      io::loadMapWithinBudget(scenario.map_path, c, *strategy.value(), budget, "--memory-limit");
  Result<std::unique_ptr<Simulation>> made =
      makeSimulation(std::move(truth), c, std::move(strategy).value());
  if (!made) {
    const Error& e = made.error();
    throw io::InputError(e.where == "starts" ? scenario.map_path.string() : e.where, e.message);
  }
  Simulation& sim = *made.value();

  std::filesystem::path out_dir = o.out;
  if (!o.out_given && scenario.output_dir) out_dir = *scenario.output_dir;
  if (out_dir.empty()) {
    // The default name never replaces an earlier run: the next free "-2", "-3", ... is taken.
    const std::string stem =
        "runs/" + scenario.map_path.stem().string() + "-" + c.strategy + "-seed" + std::to_string(c.seed);
    out_dir = stem;
    for (int k = 2; holdsRunOutputs(out_dir); ++k) out_dir = stem + "-" + std::to_string(k);
  } else if (!o.overwrite && holdsRunOutputs(out_dir)) {
    throw io::InputError(o.out_given ? "--out" : scenario_path.string() + ": output.dir",
                         out_dir.string() + " holds an earlier run; pass --overwrite to replace it, or choose "
                                            "another directory");
  }

  ProgressLine progress(!o.quiet);
  const auto t0 = std::chrono::steady_clock::now();
  render.begin(sim, out_dir);
  while (sim.step()) {
    render.afterStep(sim);
    if (progress.due()) {
      const IterationMetrics& m = sim.history().back();
      std::fprintf(stderr, "\riteration %6d  explored %6.2f %%  frontier cells %6d", m.iteration,
                   100.0 * m.explored_fraction, m.frontier_cells);
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  progress.clear();
  io::writeRunOutputs(out_dir, sim, {scenario.map_path, wall});
  const std::string pictures = render.finish(sim);
  if (!o.quiet) {
    const IterationMetrics& m = sim.history().back();
    std::printf("%s: %s after %d iterations, explored %.2f %% of %.1f m2, path %.1f m, %.3f s (%.3f ms/iteration)\n",
                c.strategy.c_str(), std::string(toString(sim.status())).c_str(), sim.iteration(),
                100.0 * m.explored_fraction, sim.explorableArea(), m.path_length_m, wall,
                sim.iteration() > 0 ? 1000.0 * wall / sim.iteration() : 0.0);
    if (sim.status() == RunStatus::MaxIterations)
      std::printf("the iteration cap stopped it before exploration completed; raise it with --max-iterations N "
                  "(scenario key limits.max_iterations)\n");
    else if (sim.status() == RunStatus::Stalled)
      std::printf("the explored area did not grow for %d iterations, the stall limit, which --stall-iterations N sets\n",
                  sim.stallLimit());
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
  for (std::size_t i = 0; i < io::runOptions().size(); ++i) {
    const io::RunOption& f = io::runOptions()[i];
    cmd->add_option(std::string(f.flag), opts->values[i],
                    std::string(f.help) + "  [scenario key " + std::string(f.key) + "]")
        ->type_name(std::string(f.type));
  }
  cmd->add_option("--param", opts->params, kParamHelp)->type_name("NAME=VALUE");
  cmd->add_option("--set", opts->sets, kSetHelp)->type_name("KEY=VALUE");
  cmd->add_option("--out", opts->out,
                  "Output directory (default runs/<map>-<strategy>-seed<seed>, or the next free "
                  "runs/<map>-<strategy>-seed<seed>-N when that holds an earlier run)")
      ->each([opts](const std::string&) { opts->out_given = true; });
  cmd->add_flag("--overwrite", opts->overwrite,
                "Replace the run in --out (or the scenario's output.dir); without it, a directory holding "
                "an earlier run is an error");
  cmd->add_option("--memory-limit", opts->memory_limit,
                  "Refuse a run whose estimated memory exceeds SIZE, e.g. 4G or 512M (default: 75 % of "
                  "physical memory)")
      ->type_name("SIZE");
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
      {
        char fallback[32];
        std::snprintf(fallback, sizeof fallback, "%g", p.default_value);
        const std::string shown = p.default_value == 0.0 && !p.zero_word.empty() ? std::string(p.zero_word) : fallback;
        std::printf("    %-22s default %-8s [%g, %g] %s\n        %s\n", std::string(p.name).c_str(), shown.c_str(),
                    p.min_value, p.max_value, std::string(p.unit).c_str(), std::string(p.doc).c_str());
      }
    }
    return 0;
  };
}

}  // namespace dc::app
