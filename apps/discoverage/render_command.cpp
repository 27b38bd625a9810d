// `discoverage run --render/--snapshots/--animate` and `discoverage render RUN_DIR`.

#include "render_command.hpp"

#include "option_checks.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "discoverage/explore/discoverage_endgame_strategy.hpp"
#include "discoverage/explore/discoverage_strategy.hpp"
#include "discoverage/explore/registry.hpp"
#include "discoverage/io/atomic_file.hpp"
#include "discoverage/io/errors.hpp"
#include "discoverage/io/map_loader.hpp"
#include "discoverage/io/run_reader.hpp"
#include "discoverage/render/figures.hpp"
#include "discoverage/render/map_picture.hpp"
#include "discoverage/render/plot.hpp"
#include "discoverage/render/scenes.hpp"
#include "discoverage/sim/replay.hpp"

namespace dc::app {
namespace {

namespace fs = std::filesystem;

// "the objective decides" and so on: what steered the variant's robot in this view.
std::string endgameRuleText(DisCoverageEndgameStrategy& strategy, const TeamView& view, int robot) {
  using Rule = DisCoverageEndgameStrategy::Rule;
  int nearest = -1;
  double largest = 0.0;
  switch (strategy.classify(view, robot, nearest, largest)) {
    case Rule::Objective: return "the objective decides";
    case Rule::Collect: return "it collects the remnant of its nearest frontier cell";
    case Rule::Handover: return "it hands over to its nearest frontier cell";
    case Rule::None:
    case Rule::Undecided: break;  // not with frontier cells on the complete field
  }
  return "";
}

constexpr int kMaxAutoFrames = 300;
// Frames of at most 800 px, at least 1 px per cell.
const render::MapStyle kAnimationStyle{1, 24, 800};
constexpr int kFrameDelayCs = 5;
constexpr int kLastFrameDelayCs = 200;
// Measured (docs/performance.md, "Animations"); say it again when the encoders change.
constexpr const char* kAnimateCost =
    "0.3 s of CPU time without an animation, 1.4-2.0 s with a GIF and 1.5-1.8 s with an MP4";

// A file name (no directory) whose extension names an encoder this build has.
CLI::Validator animationName() {
  return CLI::Validator(
      [](std::string& name) -> std::string {
        if (fs::path(name).filename() != fs::path(name))
          return "expected a file name ending in .gif or .mp4 (written in the output directory), got '" + name + "'";
        const Result<render::AnimationFormat> format = render::animationFormatOf(name);
        return format ? std::string() : format.error().message;
      },
      "NAME.gif|NAME.mp4");
}

render::ImageFormat formatOf(const std::string& name) {
  const auto f = render::parseImageFormat(name);
  if (!f) throw io::InputError("--format", "expected png, svg or pdf, got '" + name + "'");
  return *f;
}

std::string iterationName(const char* stem, int iteration, std::string_view ext) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s%06d.%s", stem, iteration, std::string(ext).c_str());
  return buf;
}

render::MapScene sceneOf(const BeliefMap& belief, const TruthMap& truth, const GeodesicField& field,
                         std::span<const RobotState> trajectory, int robots, const SimConfig& c) {
  render::MapScene scene;
  scene.belief = &belief;
  scene.truth = &truth.cells;
  if (field.owner.width() == belief.geometry().width && field.owner.height() == belief.geometry().height)
    scene.owner = &field.owner;
  scene.trajectory = trajectory;
  scene.robot_count = robots;
  scene.sensor_range = c.sensor_range;
  scene.robot_radius = c.robot_radius;
  return scene;
}

render::MapScene sceneOf(const Simulation& sim) {
  return sceneOf(sim.belief(), sim.truth(), sim.field(), sim.trajectory(),
                 static_cast<int>(sim.robots().size()), sim.config());
}

void writeImage(const fs::path& path, const render::EncodedImage& image) {
  io::writeFileAtomic(path, image.bytes);
}

// map.EXT and progress.EXT; returns their names.
std::string writeMapAndProgress(const fs::path& dir, render::ImageFormat format, const render::MapScene& scene,
                                std::span<const IterationMetrics> metrics, const std::string& name) {
  const std::string ext(render::extension(format));
  writeImage(dir / ("map." + ext), render::renderMap(scene, format));
  const render::ProgressRun run{name, metrics};
  writeImage(dir / ("progress." + ext),
             render::renderLinePlot(render::progressPlot(std::span(&run, 1)), format));
  return "map." + ext + ", progress." + ext;
}

}  // namespace

void RunRenderHooks::begin(const Simulation& sim, const fs::path& out_dir) {
  out_dir_ = out_dir;
  format_ = formatOf(options.format);
  const bool animate = !options.animate.empty();
  if (options.snapshots > 0 || animate) io::createDirectories(out_dir_);
  if (options.snapshots > 0) io::createDirectories(out_dir_ / "snapshots");
  if (animate) {
    stride_ = options.animate_every;
    auto_stride_ = stride_ <= 0;
    if (auto_stride_) {
      // Frames for about 5 times the theoretical optimum (paper V-A): N robots sweep at most
      // 2·v·r m² per iteration each.
      const SimConfig& c = sim.config();
      const double rate = static_cast<double>(sim.robots().size()) * 2.0 * c.speed * c.sensor_range;
      const double left_m2 = sim.explorableArea() * (1.0 - sim.history().back().explored_fraction);
      const double expected = 5.0 * std::max(0.0, left_m2) / rate + c.coverage_iterations;
      stride_ = std::max(1, static_cast<int>(std::ceil(expected / kMaxAutoFrames)));
    }
    animation_file_ = std::make_unique<io::AtomicFileStream>(out_dir_ / options.animate);
    const render::Raster first = render::renderMapRaster(sceneOf(sim), kAnimationStyle, frame_cells_);
    io::AtomicFileStream* file = animation_file_.get();
    auto sink = [file](std::span<const std::uint8_t> b) { file->write(b); };
    // The option's check accepted the name, so the format is known and this build has it.
    animation_ = render::makeAnimationEncoder(render::animationFormatOf(options.animate).value(), first.width,
                                              first.height, sink);
    addFrame(first, sim.iteration(), kFrameDelayCs);
  }
  if (options.snapshots > 0) afterStep(sim);
}

void RunRenderHooks::addFrame(const render::Raster& frame, int iteration, int delay_cs) {
  animation_->addFrame(frame, delay_cs);
  last_frame_iteration_ = iteration;
  // Runs much longer than expected: keep the frame count growing slowly (the stride doubles at
  // 300 frames, and again every further 100).
  const int frames = animation_->frameCount();
  if (auto_stride_ && frames >= kMaxAutoFrames && (frames - kMaxAutoFrames) % 100 == 0)
    stride_ *= 2;
}

void RunRenderHooks::afterStep(const Simulation& sim) {
  const int k = sim.iteration();
  if (options.snapshots > 0 && k % options.snapshots == 0 && k != last_snapshot_iteration_) {
    writeImage(out_dir_ / "snapshots" / iterationName("iter_", k, render::extension(format_)),
               render::renderMap(sceneOf(sim), format_));
    last_snapshot_iteration_ = k;
  }
  if (animation_ && k - last_frame_iteration_ >= stride_)
    addFrame(render::renderMapRaster(sceneOf(sim), kAnimationStyle, frame_cells_), k, kFrameDelayCs);
}

std::string RunRenderHooks::finish(const Simulation& sim) {
  std::string wrote;
  auto add = [&](const std::string& s) { wrote += (wrote.empty() ? "" : ", ") + s; };
  const int k = sim.iteration();
  if (options.snapshots > 0 && k != last_snapshot_iteration_) {
    writeImage(out_dir_ / "snapshots" / iterationName("iter_", k, render::extension(format_)),
               render::renderMap(sceneOf(sim), format_));
    last_snapshot_iteration_ = k;
  }
  if (options.snapshots > 0) add("snapshots/");
  if (animation_) {
    // The final state, held on screen before the animation loops (or the video ends).
    addFrame(render::renderMapRaster(sceneOf(sim), kAnimationStyle, frame_cells_), k, kLastFrameDelayCs);
    animation_->finish();
    animation_file_->commit();
    add(options.animate + " (" + std::to_string(animation_->frameCount()) + " frames)");
  }
  if (options.render) add(writeMapAndProgress(out_dir_, format_, sceneOf(sim), sim.history(), sim.config().strategy));
  return wrote;
}

std::shared_ptr<RunRenderHooks> addRunRenderOptions(CLI::App* run) {
  auto hooks = std::make_shared<RunRenderHooks>();
  RunRenderHooks::Options& o = hooks->options;
  run->add_flag("--render", o.render,
                "Also write map.<format> (final belief, trajectories, Voronoi partition tint with 2+ robots) and progress.<format> "
                "(explored area and theoretical optimum over iterations)");
  run->add_option("--render-format", o.format, "Picture format of --render and --snapshots: png (default), svg or pdf")
      ->check(CLI::IsMember({"png", "svg", "pdf"}));
  run->add_option("--snapshots", o.snapshots,
                  "Write snapshots/iter_NNNNNN.<format> (map picture) every K iterations, and of the final state")
      ->check(positiveWhole());
  run->add_flag("--animate{run.gif}", o.animate,
                "Write an animation of the map: --animate writes run.gif, --animate=NAME.gif or --animate=NAME.mp4 "
                "that file in the output directory (MP4: H.264, a quarter of the GIF's size on a real map; needs a "
                "build with FFmpeg). Frames are encoded as the run goes, 20 a second, the final one held 2 s. It costs: the "
                "bundled office run takes " + std::string(kAnimateCost) + " (docs/performance.md)")
      ->check(animationName());
  run->add_option("--animate-every", o.animate_every,
                  "An animation frame every K iterations (default: chosen from the theoretical optimum so that a typical "
                  "run has at most ~300 frames; longer runs then double the step at 300 frames and every 100 after)")
      ->check(positiveWhole());
  return hooks;
}

namespace {

struct RenderOptions {
  std::string run_dir, format = "png", map, out;
  int iteration = -1, robot = 0, own_map = -1;
  bool objective = false, star = false, quiet = false, links = false, heard = false;
};

// The flag of the first communication layer asked for, or null.
const char* commFlag(const RenderOptions& o) {
  if (o.own_map >= 0) return "--own-map";
  if (o.links) return "--links";
  if (o.heard) return "--heard";
  return nullptr;
}

int executeRender(const RenderOptions& o) {
  const render::ImageFormat format = formatOf(o.format);
  const fs::path dir = o.run_dir;
  io::RunOutputs run = io::loadRunOutputs(dir);
  const fs::path map_path = o.map.empty() ? run.map_path : fs::path(o.map);
  if (o.map.empty() && !fs::exists(map_path))
    throw io::InputError((dir / "summary.json").string(),
                         "the recorded map '" + map_path.string() +
                             "' does not exist (relative paths are taken from the current directory); pass --map");
  const TruthMap truth = io::loadMap(map_path);
  for (const RobotState& r : run.trajectory)
    if (!truth.geometry.containsPoint(r.position) || truth.cells.at(truth.geometry.cellAt(r.position)) != Truth::Free)
      throw io::InputError(map_path.string(), "the run's trajectory leaves the free cells of this map: wrong --map?");
  if (o.robot < 0 || o.robot >= run.robot_count)
    throw io::InputError("--robot", "expected 0.." + std::to_string(run.robot_count - 1));
  const int last_iteration = static_cast<int>(run.metrics.size()) - 1;
  if (o.iteration > last_iteration)
    throw io::InputError("--iteration", "the run has iterations 0 to " + std::to_string(last_iteration) + ", got " +
                                            std::to_string(o.iteration));
  const char* comm_flag = commFlag(o);
  if (comm_flag && run.config.comm.model != CommModel::Limited)
    throw io::InputError(comm_flag, "the run used ideal communication (one map shared by the whole team): it has no "
                                    "own maps, links or last heard positions; run it with --comm limited");
  if (o.own_map >= run.robot_count)
    throw io::InputError("--own-map", "expected 0.." + std::to_string(run.robot_count - 1));
  const bool progress = !o.quiet && isatty(STDERR_FILENO);
  if (progress) std::fprintf(stderr, "replaying %zu iterations...", run.metrics.size());
  const ReplayedState state = replayState(truth, run.config, run.trajectory, run.robot_count, o.iteration);
  if (progress) std::fprintf(stderr, "\r%40s\r", "");

  const fs::path out = o.out.empty() ? dir : fs::path(o.out);
  io::createDirectories(out);
  const std::size_t n = static_cast<std::size_t>(run.robot_count);
  const std::span<const RobotState> upto(run.trajectory.data(), (static_cast<std::size_t>(state.iteration) + 1) * n);
  render::MapScene scene = sceneOf(state.belief, truth, state.field, upto, run.robot_count, run.config);
  std::unique_ptr<TeamKnowledge> knowledge;
  render::CommMarks marks;
  if (comm_flag) {
    knowledge = replayKnowledge(truth, run.config, run.trajectory, run.robot_count, state.iteration);
    const int viewer = o.own_map >= 0 ? o.own_map : o.robot;
    marks = render::commMarks(*knowledge, o.heard ? viewer : -1);
    render::showCommunication(scene, *knowledge, marks, o.own_map, o.links);
  }
  const std::span<const IterationMetrics> metrics(run.metrics.data(), static_cast<std::size_t>(state.iteration) + 1);
  std::string wrote = writeMapAndProgress(out, format, scene, metrics, run.config.strategy);

  const std::string ext(render::extension(format));
  char tag_buf[48];
  std::snprintf(tag_buf, sizeof tag_buf, "_iter%06d_robot%d", state.iteration, o.robot);
  const std::string tag = tag_buf;
  if (o.objective) {
    Result<std::unique_ptr<Strategy>> built = makeStrategy(run.config.strategy, run.config.strategy_parameters);
    if (!built) throw io::InputError("--objective", built.error().message);
    Strategy& strategy = *built.value();
    auto* endgame = dynamic_cast<DisCoverageEndgameStrategy*>(&strategy);
    const auto* paper = endgame ? &endgame->objective() : dynamic_cast<const DisCoverageStrategy*>(&strategy);
    if (!paper)
      throw io::InputError("--objective", "the run's strategy '" + run.config.strategy +
                                              "' has no heading objective; it is drawn for discoverage and "
                                              "discoverage-endgame runs");
    std::vector<HeadingTerm> terms;
    const TeamView view = state.view();
    const double sigma = paper->objectiveTerms(view, o.robot, terms);
    std::vector<Decision> decisions(n);
    strategy.decide(view, decisions);
    if (terms.empty()) {
      // Say what moved the robot instead, so that a user looking at a stretch of the run learns
      // why there is no objective to draw.
      const std::string instead =
          !endgame ? "" : endgame->seeks(o.robot) ? ": it heads for another robot's frontier (seek_frontier)"
                                                  : ": it covers its Voronoi cell";
      throw io::InputError("--objective", "robot " + std::to_string(o.robot) +
                                              " has no frontier cells at iteration " +
                                              std::to_string(state.iteration) + instead);
    }
    char sigma_text[32];
    std::snprintf(sigma_text, sizeof sigma_text, "σ = %.3g m", sigma);
    std::string title = std::string(endgame ? "discoverage-endgame" : "DisCoverage") + " objective, robot " +
                        std::to_string(o.robot) + ", iteration " + std::to_string(state.iteration) + ", " +
                        sigma_text;
    // The variant steers by the objective or by one of its rules; the marker is where it steered.
    const std::string rule = endgame ? endgameRuleText(*endgame, view, o.robot) : "";
    if (!rule.empty()) title += ": " + rule;
    if (!o.quiet)
      std::printf("robot %d after iteration %d: %s%s%s, heading %.4f rad\n", o.robot, state.iteration, sigma_text,
                  rule.empty() ? "" : ", ", rule.c_str(), decisions[o.robot].heading);
    writeImage(out / ("objective" + tag + "." + ext),
               render::renderLinePlot(render::objectivePlot(terms, paper->theta(), decisions[o.robot].heading, title), format));
    wrote += ", objective" + tag + "." + ext;
  }
  if (o.star) {
    render::StarScene s;
    s.belief = &state.belief;
    s.field = &state.field;
    s.directions = &state.directions;
    s.robot = state.positions[static_cast<std::size_t>(o.robot)];
    s.frontier = state.frontiers.of(o.robot);
    s.path_stride = std::max(1, static_cast<int>(s.frontier.size()) / 150);
    s.robot_colour = o.robot;
    writeImage(out / ("star" + tag + "." + ext), render::renderStarTransform(s, format));
    wrote += ", star" + tag + "." + ext;
  }
  if (!o.quiet) std::printf("wrote %s/{%s}\n", out.string().c_str(), wrote.c_str());
  return 0;
}

}  // namespace

std::function<int()> addRenderCommand(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Redraw the pictures of a finished run from its output directory without running it again:\n"
      "map.<format> and progress.<format>. The belief is rebuilt by sensing again along trajectories.csv\n"
      "on the map recorded in summary.json. For a run with --comm limited, --own-map, --links and --heard\n"
      "draw a robot's own map, the communication links and the last heard positions (its exchanges are\n"
      "replayed too).");
  cmd->add_option("run_dir", o->run_dir, "Output directory of a run (summary.json, metrics.csv, trajectories.csv)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--format", o->format, "png (default), svg or pdf")->check(CLI::IsMember({"png", "svg", "pdf"}));
  cmd->add_option("--map", o->map, "Map to use instead of the one recorded in summary.json")->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "Directory for the pictures (default: RUN_DIR)");
  cmd->add_option("--iteration", o->iteration,
                  "Draw the state after this iteration (default: the last; the progress plot stops there too)")
      ->check(nonNegativeWhole());
  cmd->add_flag("--objective", o->objective,
                "Also write objective_iterNNNNNN_robotR.<format>: DisCoverage's H*(delta) of --robot at that "
                "iteration, with the heading it chose (discoverage runs; for discoverage-endgame runs the objective on its "
                "distance scale, the heading it steered and which rule chose it)");
  cmd->add_flag("--star", o->star,
                "Also write star_iterNNNNNN_robotR.<format>: --robot's frontier cells, their geodesic paths and "
                "their star-shaped transforms q* = T_p(q)");
  cmd->add_option("--robot", o->robot, "Robot of --objective, --star and --heard (default 0)")->check(nonNegativeWhole());
  cmd->add_option("--own-map", o->own_map,
                  "Runs with --comm limited: draw robot N's own map (0-based, as --robot) in map.<format> instead of "
                  "the team's union, without the partition tint")
      ->check(nonNegativeWhole());
  cmd->add_flag("--links", o->links,
                "Runs with --comm limited: draw the direct communication links in range at that iteration as "
                "segments between the linked robots");
  cmd->add_flag("--heard", o->heard,
                "Runs with --comm limited: draw where the robot of --own-map (else --robot) last heard each other "
                "robot, as a hollow ring in that robot's colour labelled with the age in iterations (dashed: older "
                "than comm.forget_after, left out of its partition)");
  cmd->add_flag("--quiet,-q", o->quiet, "Print nothing on success");
  return [o] { return executeRender(*o); };
}

}  // namespace dc::app
