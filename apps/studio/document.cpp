#include "document.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>

#include "discoverage/explore/registry.hpp"
#include "discoverage/io/errors.hpp"
#include "discoverage/io/map_loader.hpp"
#include "discoverage/io/map_writer.hpp"
#include "discoverage/io/memory_budget.hpp"
#include "discoverage/io/read_file.hpp"
#include "discoverage/io/run_output.hpp"
#include "discoverage/io/run_reader.hpp"
#include "discoverage/sim/experiment.hpp"

namespace dc::studio {
namespace fs = std::filesystem;

namespace {

std::string lowerExtension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// A ROS map_server YAML names its image; a scenario never has an `image` key. Looking at the
// top-level keys (not parsing) is enough to pick the reader, which then checks everything.
bool isRosMapYaml(const fs::path& path) {
  const std::string text = io::readFileText(path);
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    if (text.compare(pos, 6, "image:") == 0) return true;
    pos = end + 1;
  }
  return false;
}

}  // namespace

std::string cliMessage(const std::exception& e) {
  return e.what();
}

Document::Document() {
  newMap(100, 100, 0.1);
}

void Document::newMap(int width, int height, double resolution) {
  assert(width >= 1 && height >= 1 && resolution > 0.0);
  TruthMap truth;
  truth.geometry = GridGeometry{width, height, resolution, Vec2{0.0, 0.0}};
  io::Scenario scenario;
  scenario.config.starts = {truth.geometry.cellCentre(Cell{width / 2, height / 2})};
  scenario.config.start_headings = {0.0};
  scenario.config.robot_count = 1;
  // Checked before its cells are allocated, as a file's declared size is: over the budget, the
  // current document stays.
  const Result<std::unique_ptr<Strategy>> strategy =
      makeStrategy(scenario.config.strategy, scenario.config.strategy_parameters);
  assert(strategy.ok());  // the default strategy
  // A new map is all free: its whole area is the bound (the default).
  io::checkRunMemory(truth.geometry, scenario.config, *strategy.value(), memory_budget_, 1,
                     "new map", "--memory-limit");
  truth.cells = Grid<Truth>(width, height, Truth::Free);
  setMap(std::move(truth), std::move(scenario), SourceKind::New, {}, true);
  try {
    reset();
  } catch (const io::InputError&) {
    // A tiny map may leave no room for the default robot; simulationError() says why.
  }
}

void Document::setMap(TruthMap truth, io::Scenario scenario, SourceKind kind, const fs::path& from,
                      bool modified) {
  truth_ = std::move(truth);
  truth_belief_.reset();
  scenario_ = std::move(scenario);
  source_ = kind;
  source_path_ = from;
  map_modified_ = modified;
  sim_.reset();
  sim_error_.clear();
  pending_ = false;
  ++revision_;
}

const BeliefMap& Document::truthAsBelief() const {
  if (!truth_belief_) {
    truth_belief_ = std::make_unique<BeliefMap>(truth_.geometry);
    for (int i = 0; i < truth_.cells.size(); ++i)
      truth_belief_->observe(
          i, truth_.cells[i] == Truth::Free ? Knowledge::Free : Knowledge::Obstacle);
  }
  return *truth_belief_;
}

void Document::open(const fs::path& path) {
  io::Scenario scenario;
  SourceKind kind = SourceKind::Scenario;
  if (fs::is_directory(path)) {
    // Runs are deterministic: the recorded configuration (with its resolved starts) is run again.
    io::RunOutputs run = io::loadRunOutputs(path);
    scenario.config = std::move(run.config);
    scenario.map_path = run.map_path;
    // The map path is recorded relative to where the run was started; try the run directory's
    // surroundings too, so that a run can be opened from elsewhere.
    if (scenario.map_path.is_relative() && !fs::exists(scenario.map_path)) {
      for (fs::path dir = fs::absolute(path); dir.has_relative_path(); dir = dir.parent_path()) {
        if (fs::exists(dir / run.map_path)) {
          scenario.map_path = dir / run.map_path;
          break;
        }
      }
    }
    kind = SourceKind::RunDirectory;
  } else {
    const std::string ext = lowerExtension(path);
    const bool map = ext == ".txt" || ((ext == ".yaml" || ext == ".yml") && isRosMapYaml(path)) ||
                     ext == ".pgm" || ext == ".png";
    if (map) {
      scenario.map_path = path;  // loadMap names the accepted formats for .pgm / .png alone
      kind = SourceKind::Map;
    } else {
      scenario = io::loadScenario(path);
    }
  }
  if (scenario.map_path.empty())
    throw io::InputError(path.string(), "no map given (add 'map:' to the scenario or pass --map)");
  // Checked against the memory budget before its cells are decoded; a configuration that cannot
  // run is loaded as it is and reported by reset(), with the CLI's message.
  Result<std::unique_ptr<Strategy>> strategy =
      makeStrategy(scenario.config.strategy, scenario.config.strategy_parameters);
  TruthMap truth = strategy && validateConfig(scenario.config)
                       ? io::loadMapWithinBudget(scenario.map_path, scenario.config,
                                                 *strategy.value(), memory_budget_,
                                                 "--memory-limit")
                       : io::loadMap(scenario.map_path);

  // Only a complete, runnable document replaces the current one.
  Document next;
  next.memory_budget_ = memory_budget_;
  next.setMap(std::move(truth), std::move(scenario), kind, path, false);
  next.reset();
  *this = std::move(next);
  ++revision_;
}

void Document::setKey(std::string_view key, std::string_view value, std::string_view where) {
  io::setScenarioKey(scenario_, key, value, where, fs::current_path());
  edited();
}

std::vector<CellChange> Document::paint(Vec2 centre, double radius, Truth value) {
  const GridGeometry& g = truth_.geometry;
  // Nothing of a brush that does not reach the map changes; bounding the radius and the centre by
  // the map's extent keeps the cell arithmetic far from integer overflow.
  const double diagonal = std::hypot(g.widthMetres(), g.heightMetres()) + g.resolution;
  radius = std::min(std::max(radius, 0.0), diagonal);
  const Vec2 lo = g.origin, hi = g.origin + Vec2{g.widthMetres(), g.heightMetres()};
  if (!(centre.x >= lo.x - radius - g.resolution && centre.x <= hi.x + radius + g.resolution &&
        centre.y >= lo.y - radius - g.resolution && centre.y <= hi.y + radius + g.resolution))
    return {};
  const Cell c = g.cellAt(centre);
  // The brush's bounding box, clipped to the grid (a huge brush must not loop over empty space).
  const double reach = std::ceil(radius / g.resolution);
  const auto clip = [](double v, int top) {
    return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(top)));
  };
  const int x0 = clip(c.x - reach, g.width - 1), x1 = clip(c.x + reach, g.width - 1);
  const int y0 = clip(c.y - reach, g.height - 1), y1 = clip(c.y + reach, g.height - 1);
  std::vector<CellChange> changes;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const Cell cell{x, y};
      if (!g.contains(cell)) continue;
      const Vec2 d = g.cellCentre(cell) - centre;
      if (!(cell == c) && std::hypot(d.x, d.y) > radius) continue;
      const int i = g.index(cell);
      if (truth_.cells[i] == value) continue;
      changes.push_back({i, truth_.cells[i], value});
      truth_.cells[i] = value;
    }
  }
  if (!changes.empty()) {
    truth_belief_.reset();
    map_modified_ = true;
    edited();
  }
  return changes;
}

void Document::applyCells(std::span<const CellChange> changes, bool forward) {
  for (const CellChange& ch : changes) {
    assert(ch.index >= 0 && ch.index < truth_.cells.size());
    truth_.cells[ch.index] = forward ? ch.after : ch.before;
  }
  truth_belief_.reset();
  map_modified_ = true;
  edited();
}

std::vector<StartPose> Document::starts() const {
  const SimConfig& c = scenario_.config;
  std::vector<Vec2> positions = c.starts;
  if (positions.empty()) {
    // Random starts: the same draw makeSimulation makes.
    Result<std::vector<Vec2>> drawn = resolveStarts(truth_, c);
    if (!drawn) return {};
    positions = std::move(drawn).value();
  }
  std::vector<StartPose> out;
  out.reserve(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i)
    out.push_back({positions[i], i < c.start_headings.size() ? c.start_headings[i] : 0.0});
  return out;
}

void Document::setStarts(std::span<const StartPose> starts) {
  SimConfig& c = scenario_.config;
  c.starts.clear();
  c.start_headings.clear();
  for (const StartPose& s : starts) {
    c.starts.push_back(s.position);
    c.start_headings.push_back(s.heading);
  }
  c.robot_count = static_cast<int>(starts.size());
  edited();
}

int Document::startAt(Vec2 p, double tolerance) const {
  const std::vector<StartPose> all = starts();
  int best = -1;
  double best_d = tolerance;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Vec2 d = all[i].position - p;
    const double dist = std::hypot(d.x, d.y);
    if (dist <= best_d) {
      best_d = dist;
      best = static_cast<int>(i);
    }
  }
  return best;
}

void Document::reset() {
  sim_.reset();
  pending_ = false;
  ++revision_;
  try {
    // The checks, their order and their messages are those of `discoverage run`.
    const SimConfig& c = scenario_.config;
    if (const Status s = validateConfig(c); !s)
      throw io::InputError("configuration", s.error().message);
    Result<std::unique_ptr<Strategy>> strategy = makeStrategy(c.strategy, c.strategy_parameters);
    if (!strategy) throw io::InputError("strategy", strategy.error().message);
    const std::string map =
        scenario_.map_path.empty() ? std::string("map") : scenario_.map_path.string();
    io::checkRunMemory(truth_.geometry, c, *strategy.value(), memory_budget_, 1, map,
                       "--memory-limit");
    Result<std::unique_ptr<Simulation>> made =
        makeSimulation(truth_, c, std::move(strategy).value());
    if (!made) {
      const Error& e = made.error();
      throw io::InputError(e.where == "starts" ? map : e.where, e.message);
    }
    sim_ = std::move(made).value();
    sim_error_.clear();
  } catch (const io::InputError& e) {
    sim_error_ = cliMessage(e);
    throw;
  }
}

int Document::step(int n) {
  if (!sim_) return 0;
  int done = 0;
  while (done < n && sim_->status() == RunStatus::Running) {
    sim_->step();
    ++done;
  }
  if (done > 0) ++revision_;
  return done;
}

bool Document::running() const {
  return sim_ && sim_->status() == RunStatus::Running;
}

void Document::edited() {
  ++revision_;
  if (!sim_ || sim_->iteration() == 0) {
    try {
      reset();
    } catch (const io::InputError&) {
      // Kept in simulationError(); the edit itself stands (e.g. a robot being dragged through a
      // wall).
    }
  } else {
    pending_ = true;
  }
}

void Document::saveMap(const fs::path& yaml_path) {
  io::saveRosMap(truth_, yaml_path);
  scenario_.map_path = fs::absolute(yaml_path);
  map_modified_ = false;
}

void Document::saveScenario(const fs::path& path) {
  if (map_modified_ || scenario_.map_path.empty()) {
    const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
    saveMap(dir / (path.stem().string() + "_map.yaml"));
  }
  io::saveScenario(path, scenario_);
}

void Document::writeRun(const fs::path& dir) const {
  assert(sim_);
  io::writeRunOutputs(dir, *sim_, io::RunInfo{scenario_.map_path, 0.0});
}

std::string Document::scenarioText(const fs::path& base_dir) const {
  return io::formatScenario(scenario_, base_dir);
}

}  // namespace dc::studio
