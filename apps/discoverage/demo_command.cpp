// `discoverage demo`: the paper's experiments on the bundled scenarios, as figures and a table.

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "discoverage/io/atomic_file.hpp"
#include "discoverage/io/comparison_table.hpp"
#include "discoverage/io/errors.hpp"
#include "discoverage/io/file_stream.hpp"
#include "discoverage/io/map_loader.hpp"
#include "discoverage/io/scenario.hpp"
#include "discoverage/render/figures.hpp"
#include "discoverage/render/map_picture.hpp"
#include "discoverage/render/scenes.hpp"
#include "discoverage/sim/experiment.hpp"
#include "discoverage/sim/replay.hpp"
#include "discoverage/study/stages.hpp"

namespace dc::app {
namespace {

namespace fs = std::filesystem;

// --quick: office runs stop here, enough to show every figure kind (the e-puck run is short
// anyway and stays complete, so that its stages exist).
constexpr int kQuickOfficeIterations = 150;

struct DemoOptions {
  std::string out = "demo", format = "png";
  bool quick = false, quiet = false;
};

struct Writer {
  fs::path dir;
  bool quiet;
  void operator()(const std::string& name, const render::EncodedImage& image,
                  const std::string& what) const {
    write(name, std::string(image.bytes.begin(), image.bytes.end()), what);
  }
  void write(const std::string& name, const std::string& bytes, const std::string& what) const {
    io::writeFileAtomic(dir / name, bytes);
    if (!quiet) std::printf("wrote %-28s %s\n", (dir / name).string().c_str(), what.c_str());
  }
};

struct LoadedScenario {
  fs::path path;
  io::Scenario scenario;
  TruthMap truth;
};

LoadedScenario load(const char* name) {
  LoadedScenario s;
  s.path = dataDirectory() / "scenarios" / name;
  s.scenario = io::loadScenario(s.path);
  s.truth = io::loadMap(s.scenario.map_path);
  return s;
}

FinishedRun simulate(const LoadedScenario& s, const SimConfig& config) {
  Result<FinishedRun> run = runToEnd(s.truth, config);
  if (!run) throw io::InputError(s.path.string(), run.error().message);
  return std::move(run).value();
}

std::string fixed1(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

std::string runSummary(const Simulation& sim) {
  const std::string end = sim.status() == RunStatus::Complete
                              ? "complete after "
                              : std::string(toString(sim.status())) + " at ";
  return end + std::to_string(sim.iteration()) + " iterations, path " +
         fixed1(sim.history().back().path_length_m) + " m";
}

void office(const DemoOptions& o, const Writer& write, render::ImageFormat format) {
  const LoadedScenario s = load("office.yaml");
  const std::string ext(render::extension(format));
  struct Entry {
    const char* name;
    const char* label;
    const char* file;
  };
  const Entry entries[] = {{"discoverage", "DisCoverage", "fig4a"},
                           {"mindist", "MinDist", "fig4b"}};
  std::vector<FinishedRun> runs;
  std::vector<io::ComparisonRow> rows;
  for (const Entry& e : entries) {
    SimConfig c = s.scenario.config;
    if (c.strategy != e.name) c.strategy_parameters.clear();
    c.strategy = e.name;
    if (o.quick) c.max_iterations = std::min(c.max_iterations, kQuickOfficeIterations);
    runs.push_back(simulate(s, c));
    const Simulation& sim = *runs.back().sim;
    rows.push_back(io::comparisonRow(sim, e.name, runs.back().wall_time_s));
    render::MapStyle style;
    style.sensing_disks = false;
    style.min_robot_px = 8.0;  // one small robot on a 1600 px map: keep its end pose findable
    style.title =
        std::string("Fig. 4") + e.file[4] + ": " + e.label + " in the office, " + runSummary(sim);
    write(std::string(e.file) + "." + ext,
          render::renderMap(render::simulationScene(sim), format, style),
          std::string(e.label) + " trajectory on the final map");
  }
  const render::ProgressRun progress[] = {{entries[0].label, runs[0].sim->history()},
                                          {entries[1].label, runs[1].sim->history()}};
  write(
      "fig4c." + ext,
      render::renderLinePlot(
          render::progressPlot(progress, "Fig. 4c: exploration progress in the office, one robot"),
          format),
      "explored area of both runs and the theoretical optimum");
  write.write("fig4_table.csv", io::comparisonCsv(rows),
              "iterations to 90/99/100 %, path length, wall time (last column)");
  const std::string md = io::comparisonMarkdown(rows);
  write.write("fig4_table.md", md, "the same table in markdown");
  if (!o.quiet) std::printf("\n%s\n", md.c_str());
}

void epuck(const Writer& write, render::ImageFormat format) {
  const LoadedScenario s = load("epuck.yaml");
  const std::string ext(render::extension(format));
  const FinishedRun run = simulate(s, s.scenario.config);
  const Simulation& sim = *run.sim;
  const int robots = static_cast<int>(sim.robots().size());
  const std::vector<Stage> stages =
      pickStages(sim.history(), sim.trajectory(), robots, sim.completedAt());
  char letter = 'a';
  for (const Stage& stage : stages) {
    const ReplayedState state =
        replayState(sim.truth(), sim.config(), sim.trajectory(), robots, stage.iteration);
    render::MapStyle style;
    const std::string caption = stageCaption(stage);
    style.title = std::string("Fig. 5") + letter + ", two e-pucks, " + caption;
    write(std::string("fig5") + letter + "." + ext,
          render::renderMap(render::replayedScene(state, sim), format, style), caption);
    ++letter;
  }
  render::MapStyle style;
  style.sensing_disks = false;
  style.partition = false;
  style.title = "Fig. 5j: trajectories of both e-pucks, " + runSummary(sim);
  write("fig5j." + ext, render::renderMap(render::simulationScene(sim), format, style),
        "trajectories of both robots");
}

// Three robots that hear each other only within 3 m and in line of sight (relayed over the
// team) on the office: robot 1's own map halfway through the run, the links of that iteration
// and where robot 1 last heard the others.
void officeCommunication(const DemoOptions& o, const Writer& write, render::ImageFormat format) {
  const LoadedScenario s = load("office.yaml");
  SimConfig c = s.scenario.config;
  c.starts = {{1.0, 5.0}, {1.6, 4.6}, {1.6, 5.4}};
  c.start_headings.clear();
  c.robot_count = 3;
  c.comm.model = CommModel::Limited;
  c.comm.range = 3.0;
  c.comm.line_of_sight = true;
  c.comm.relay = true;
  if (o.quick) c.max_iterations = std::min(c.max_iterations, kQuickOfficeIterations);
  const FinishedRun run = simulate(s, c);
  const Simulation& sim = *run.sim;
  const int robots = sim.robotCount();
  // Halfway to completion, or the first iteration after it with both a link to draw and a robot
  // out of contact (the figure is about both).
  const int end = sim.completedAt() >= 0 ? sim.completedAt() : sim.iteration();
  const std::vector<CommMetrics>& comm = sim.commHistory();
  const auto shown = std::find_if(comm.begin() + end / 2, comm.begin() + end + 1,
                                  [](const CommMetrics& m) { return m.links > 0 && m.isolated_robots > 0; });
  const int mid = shown == comm.begin() + end + 1 ? end / 2 : static_cast<int>(shown - comm.begin());
  const ReplayedState state = replayState(sim.truth(), sim.config(), sim.trajectory(), robots, mid);
  const std::unique_ptr<TeamKnowledge> knowledge =
      replayKnowledge(sim.truth(), sim.config(), sim.trajectory(), robots, mid);
  const render::CommMarks marks = render::commMarks(*knowledge, 0);
  render::MapScene scene = render::replayedScene(state, sim);
  render::showCommunication(scene, *knowledge, marks, 0, true);  // robot 1's own map
  render::MapStyle style;
  style.sensing_disks = false;
  style.title = "Limited communication (3 m, line of sight, relay): robot 1's own map, iteration " +
                std::to_string(mid);
  write("comm_office." + std::string(render::extension(format)), render::renderMap(scene, format, style),
        "limited communication: robot 1's own map, links, last heard positions (" + runSummary(sim) + ")");
}

int executeDemo(const DemoOptions& o) {
  const auto format = render::parseImageFormat(o.format);
  if (!format) throw io::InputError("--format", "expected png, svg or pdf, got '" + o.format + "'");
  io::createDirectories(o.out);
  const Writer write{o.out, o.quiet};
  office(o, write, *format);
  epuck(write, *format);
  officeCommunication(o, write, *format);
  return 0;
}

}  // namespace

std::function<int()> addDemoCommand(CLI::App& app) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* cmd = app.add_subcommand(
      "demo",
      "Reproduce the paper's experiments on the bundled scenarios and write their figures:\n"
      "fig4a/fig4b (DisCoverage and MinDist trajectories in the office), fig4c (their progress "
      "with the\n"
      "theoretical optimum), fig4_table.{md,csv} (iterations to 90/99/100 %, path length, wall "
      "time),\n"
      "fig5a... (stages of the two e-puck run: start, a robot unemployed and employed again, "
      "exploration\n"
      "complete, final coverage), fig5j (both e-pucks' trajectories) and comm_office (three robots\n"
      "with a 3 m line-of-sight communication range in the office: robot 1's own map halfway through,\n"
      "the links in range and where it last heard the others). Same bytes on every run, apart\n"
      "from the wall times in the tables.");
  cmd->add_option("--out", o->out, "Output directory (default demo)");
  cmd->add_option("--format", o->format, "Figure format: png (default), svg or pdf")
      ->check(CLI::IsMember({"png", "svg", "pdf"}));
  cmd->add_flag("--quick", o->quick,
                "Stop the office runs after " + std::to_string(kQuickOfficeIterations) +
                    " iterations (for tests; the figures are then not the paper's)");
  cmd->add_flag("--quiet,-q", o->quiet, "Print nothing on success");
  return [o] { return executeDemo(*o); };
}

}  // namespace dc::app
