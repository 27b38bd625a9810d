// `discoverage bench`: per-phase timing of complete runs without output files.

#include <cstdio>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "option_checks.hpp"
#include "progress_line.hpp"
#include "discoverage/io/errors.hpp"
#include "discoverage/io/map_loader.hpp"
#include "discoverage/io/scenario.hpp"
#include "discoverage/study/profile.hpp"
#include "discoverage/sim/experiment.hpp"
#include "discoverage/sim/simulation.hpp"

namespace dc::app {
namespace {

struct BenchCliOptions {
  std::string scenario, map, strategy;
  int robots = 0, iterations = 0, repeat = 1;
  std::uint64_t seed = 0;
  std::vector<std::string> params, sets;
  bool json = false;
};

int executeBench(CLI::App* cmd, const BenchCliOptions& o) {
  io::Scenario scenario;
  std::filesystem::path scenario_path = o.scenario;
  if (o.scenario.empty() && o.map.empty())
    scenario_path = dataDirectory() / "scenarios" / "office.yaml";
  if (!scenario_path.empty()) scenario = io::loadScenario(scenario_path);
  SimConfig& c = scenario.config;
  if (!o.map.empty()) scenario.map_path = o.map;
  if (cmd->count("--strategy")) {
    if (o.strategy != c.strategy) c.strategy_parameters.clear();
    c.strategy = o.strategy;
  }
  // A map without a scenario, or an explicit team size, uses seeded random starts.
  if (cmd->count("--robots") || (o.scenario.empty() && !o.map.empty())) {
    c.robot_count = o.robots > 0 ? o.robots : 1;
    c.starts.clear();
    c.start_headings.clear();
  }
  if (cmd->count("--seed")) c.seed = o.seed;
  applyParamsAndSets(scenario, o.params, o.sets);
  if (scenario.map_path.empty())
    throw io::InputError(scenario_path.string(),
                         "no map given (add 'map:' to the scenario or pass --map)");
  if (const Status s = validateConfig(c); !s) throw io::InputError("configuration", s.error().message);
  if (const auto strategy = makeStrategy(c.strategy, c.strategy_parameters); !strategy)
    throw io::InputError("strategy", strategy.error().message);

  const TruthMap truth = io::loadMap(scenario.map_path);
  const Result<std::vector<Vec2>> starts_or = resolveStarts(truth, c);
  if (!starts_or) throw io::InputError(scenario.map_path.string(), starts_or.error().message);
  const std::vector<Vec2>& starts = starts_or.value();

  BenchOptions options{o.repeat, o.iterations, {}};
  ProgressLine progress;
  if (progress.on()) {
    options.after_step = [&](int run, const Simulation& sim) {
      if (!progress.due()) return;
      std::fprintf(stderr, "\rrun %d of %d  iteration %6d  explored %6.2f %%", run + 1, o.repeat,
                   sim.iteration(), 100.0 * sim.history().back().explored_fraction);
    };
  }
  const BenchReport report = benchmarkRuns(truth, c, starts, options);
  progress.clear();
  if (o.json) {
    std::fputs(formatBenchJson(report).c_str(), stdout);
  } else {
    std::printf("%s, %s\n", scenario.map_path.string().c_str(), c.strategy.c_str());
    std::fputs(formatBenchTable(report).c_str(), stdout);
  }
  return 0;
}

}  // namespace

std::function<int()> addBenchCommand(CLI::App& app) {
  auto opts = std::make_shared<BenchCliOptions>();
  CLI::App* cmd = app.add_subcommand("bench",
                                     "Time complete runs per phase without writing any file "
                                     "(default: the bundled office scenario).");
  cmd->add_option("scenario", opts->scenario, "Scenario file (YAML)")->check(CLI::ExistingFile);
  cmd->add_option("--map", opts->map, "Map: ROS map_server YAML, or a text map (.txt)")
      ->check(CLI::ExistingFile);
  std::vector<std::string> names;
  for (const auto& s : strategies()) names.emplace_back(s.name);
  cmd->add_option("--strategy", opts->strategy, "Exploration strategy")
      ->check(CLI::IsMember(names));
  cmd->add_option("--robots", opts->robots, "Number of robots at random seeded starts")
      ->check(positiveWhole());
  cmd->add_option("--iterations", opts->iterations,
                  "Iteration cap per run (default: the scenario's)")
      ->check(positiveWhole());
  cmd->add_option("--repeat", opts->repeat, "Complete runs (default 1)")
      ->check(positiveWhole());
  cmd->add_option("--seed", opts->seed, "Seed for random starts and noise");
  cmd->add_option("--param", opts->params, kParamHelp)->type_name("NAME=VALUE");
  cmd->add_option("--set", opts->sets, kSetHelp)->type_name("KEY=VALUE");
  cmd->add_flag("--json", opts->json, "Print one JSON object instead of the table");
  return [cmd, opts] { return executeBench(cmd, *opts); };
}

}  // namespace dc::app
