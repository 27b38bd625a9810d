#include "discoverage/control/controller.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <sstream>

namespace dc {
namespace {

std::optional<Error> checkConfig(const ControllerConfig& c) {
  std::ostringstream e;
  if (!(c.sensor_range > 0.0 && std::isfinite(c.sensor_range)))
    e << "sensor_range: must be a positive number of metres (got " << c.sensor_range << ")";
  else if (!(c.speed > 0.0 && std::isfinite(c.speed)))
    e << "speed: must be a positive number of metres per iteration (got " << c.speed << ")";
  else if (!(c.robot_radius >= 0.0 && std::isfinite(c.robot_radius)))
    e << "robot_radius: must be >= 0 m (got " << c.robot_radius << ")";
  else if (!(c.unicycle.turn_rate > 0.0 && std::isfinite(c.unicycle.turn_rate)))
    e << "unicycle.turn_rate: must be > 0 rad/iteration (got " << c.unicycle.turn_rate << ")";
  else if (!(c.unicycle.heading_tolerance >= 0.0))
    e << "unicycle.heading_tolerance: must be >= 0 rad (got " << c.unicycle.heading_tolerance << ")";
  else if (!(c.unicycle.gain > 0.0 && std::isfinite(c.unicycle.gain)))
    e << "unicycle.gain: must be > 0 (got " << c.unicycle.gain << ")";
  else if (!(c.thresholds.free_max >= 0 && c.thresholds.free_max < c.thresholds.occupied_min &&
             c.thresholds.occupied_min <= 100))
    e << "thresholds: need 0 <= free_max < occupied_min <= 100 (got free_max " << c.thresholds.free_max
      << ", occupied_min " << c.thresholds.occupied_min << ")";
  else if (!(c.min_frontier_size >= 0.0 && std::isfinite(c.min_frontier_size)))
    e << "min_frontier_size: must be >= 0 m (got " << c.min_frontier_size << ")";
  if (e.str().empty()) return std::nullopt;
  return Error{"configuration", e.str()};
}

std::optional<Error> checkGeometry(const GridGeometry& g) {
  std::ostringstream e;
  if (g.width <= 0 || g.height <= 0)
    e << "the grid must have at least one cell (got " << g.width << " x " << g.height << ")";
  else if (static_cast<long long>(g.width) * g.height > std::numeric_limits<int>::max() / 2)
    e << "the grid of " << g.width << " x " << g.height << " cells is too large";
  else if (!(g.resolution > 0.0 && std::isfinite(g.resolution)))
    e << "resolution: must be a positive number of metres (got " << g.resolution << ")";
  else if (!std::isfinite(g.origin.x) || !std::isfinite(g.origin.y))
    e << "origin: must be finite (got " << g.origin.x << ", " << g.origin.y << ")";
  if (e.str().empty()) return std::nullopt;
  return Error{"map", e.str()};
}

}  // namespace

Controller::Controller(ControllerConfig config, std::unique_ptr<Strategy> strategy)
    : config_(std::move(config)),
      strategy_(std::move(strategy)),
      planner_(PlannerSettings{.speed = config_.speed,
                               .sensor_range = config_.sensor_range,
                               .distance_mode = config_.distance_mode,
                               .min_frontier_size = config_.min_frontier_size}) {}

Result<Controller> Controller::make(const ControllerConfig& config,
                                    std::unique_ptr<Strategy> strategy) {
  if (!strategy) return Error{"strategy", "no strategy object given"};
  if (auto e = checkConfig(config)) return *e;
  ControllerConfig c = config;
  c.strategy = std::string(strategy->name());
  c.strategy_parameters = namedParameterValues(*strategy);
  return Controller(std::move(c), std::move(strategy));
}

Result<Controller> Controller::make(const ControllerConfig& config) {
  if (auto e = checkConfig(config)) return *e;
  Result<std::unique_ptr<Strategy>> strategy = makeStrategy(config.strategy, config.strategy_parameters);
  if (!strategy) return strategy.error();
  return make(config, std::move(strategy).value());
}

Knowledge Controller::classify(std::int8_t value) const {
  if (value < 0) return Knowledge::Unknown;
  if (value <= config_.thresholds.free_max) return Knowledge::Free;
  if (value >= config_.thresholds.occupied_min) return Knowledge::Obstacle;
  return Knowledge::Unknown;
}

Knowledge Controller::classifyAt(int index) const {
  const Knowledge k = classify(occupancy_[static_cast<std::size_t>(index)]);
  if (k == Knowledge::Unknown && !blacklisted_.empty() &&
      blacklisted_[static_cast<std::size_t>(index)] != 0)
    return Knowledge::Obstacle;
  return k;
}

void Controller::markBlacklist() {
  blacklisted_.clear();
  if (blacklist_.empty() || !has_map_) return;
  blacklisted_.assign(static_cast<std::size_t>(geometry_.cellCount()), 0);
  const double r = blacklist_radius_ / geometry_.resolution;  // [cells]
  for (const Vec2& centre : blacklist_) {
    const Vec2 g = geometry_.toGridUnits(centre);
    // Clamped in doubles first: a centre far off the grid never reaches an int conversion.
    const auto lo = [](double v, int n) {
      return static_cast<int>(std::clamp(std::floor(v), 0.0, static_cast<double>(n)));
    };
    const int x0 = lo(g.x - r, geometry_.width), x1 = lo(g.x + r + 1.0, geometry_.width);
    const int y0 = lo(g.y - r, geometry_.height), y1 = lo(g.y + r + 1.0, geometry_.height);
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        const double dx = x + 0.5 - g.x, dy = y + 0.5 - g.y;
        if (dx * dx + dy * dy <= r * r)
          blacklisted_[static_cast<std::size_t>(geometry_.index({x, y}))] = 1;
      }
  }
}

Status Controller::setBlacklist(std::span<const Vec2> centres, double radius) {
  if (!(radius > 0.0 && std::isfinite(radius))) {
    std::ostringstream e;
    e << "radius: must be a positive number of metres (got " << radius << ")";
    return Error{"blacklist", e.str()};
  }
  for (std::size_t i = 0; i < centres.size(); ++i)
    if (!std::isfinite(centres[i].x) || !std::isfinite(centres[i].y)) {
      std::ostringstream e;
      e << "centre " << i << " (" << centres[i].x << ", " << centres[i].y << ") is not finite";
      return Error{"blacklist", e.str()};
    }
  blacklist_.assign(centres.begin(), centres.end());
  blacklist_radius_ = radius;
  markBlacklist();
  // Blacklisted cells turn back to unknown when the blacklist shrinks: knowledge is taken back.
  if (has_map_) rebuildBelief();
  return {};
}

Status Controller::checkValues(std::span<const std::int8_t> cells) const {
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells[i] >= -1 && cells[i] <= 100) continue;
    std::ostringstream e;
    e << "cell " << i << " of the data has occupancy " << static_cast<int>(cells[i])
      << "; expected -1 (unknown) or 0..100";
    return Error{"map", e.str()};
  }
  return {};
}

void Controller::rebuildBelief() {
  belief_ = BeliefMap(geometry_, config_.robot_radius);
  for (int i = 0; i < geometry_.cellCount(); ++i) {
    const Knowledge k = classifyAt(i);
    if (k != Knowledge::Unknown) belief_.observe(i, k);
  }
  planner_.resetMasks();
}

void Controller::syncBelief(int x0, int y0, int width, int height) {
  // Knowledge is monotone in a BeliefMap; a map that takes knowledge back needs a new one.
  for (int y = y0; y < y0 + height; ++y)
    for (int x = x0; x < x0 + width; ++x) {
      const int i = geometry_.index({x, y});
      const Knowledge now = belief_.at(i);
      if (now != Knowledge::Unknown && classifyAt(i) != now) {
        rebuildBelief();
        return;
      }
    }
  for (int y = y0; y < y0 + height; ++y)
    for (int x = x0; x < x0 + width; ++x) {
      const int i = geometry_.index({x, y});
      const Knowledge k = classifyAt(i);
      if (k != Knowledge::Unknown) belief_.observe(i, k);
    }
}

Status Controller::setMap(const OccupancyGridView& map) {
  if (auto e = checkGeometry(map.geometry)) return *e;
  if (map.cells.size() != static_cast<std::size_t>(map.geometry.cellCount())) {
    std::ostringstream e;
    e << "the grid of " << map.geometry.width << " x " << map.geometry.height << " cells needs "
      << map.geometry.cellCount() << " values, got " << map.cells.size();
    return Error{"map", e.str()};
  }
  if (Status s = checkValues(map.cells); !s) return s;
  const bool same_grid = has_map_ && map.geometry == geometry_;
  geometry_ = map.geometry;
  occupancy_.assign(map.cells.begin(), map.cells.end());
  has_map_ = true;
  if (same_grid) {
    syncBelief(0, 0, geometry_.width, geometry_.height);
  } else {
    markBlacklist();
    rebuildBelief();
  }
  return {};
}

Status Controller::updateMap(const OccupancyGridPatch& p) {
  if (!has_map_) return Error{"map", "a map update came before the first whole map (setMap)"};
  if (p.width < 0 || p.height < 0 || p.x0 < 0 || p.y0 < 0 || p.x0 > geometry_.width - p.width ||
      p.y0 > geometry_.height - p.height) {
    std::ostringstream e;
    e << "the update window " << p.width << " x " << p.height << " at (" << p.x0 << ", " << p.y0
      << ") does not lie inside the " << geometry_.width << " x " << geometry_.height << " grid";
    return Error{"map", e.str()};
  }
  if (p.cells.size() != static_cast<std::size_t>(p.width) * static_cast<std::size_t>(p.height)) {
    std::ostringstream e;
    e << "the update window of " << p.width << " x " << p.height << " cells needs "
      << p.width * p.height << " values, got " << p.cells.size();
    return Error{"map", e.str()};
  }
  if (Status s = checkValues(p.cells); !s) return s;
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x)
      occupancy_[static_cast<std::size_t>(geometry_.index({p.x0 + x, p.y0 + y}))] =
          p.cells[static_cast<std::size_t>(y) * static_cast<std::size_t>(p.width) + x];
  syncBelief(p.x0, p.y0, p.width, p.height);
  return {};
}

Result<std::span<const RobotCommand>> Controller::decide(std::span<const Pose> poses) {
  if (!has_map_) return Error{"map", "no map yet: call setMap() before decide()"};
  if (poses.empty()) return Error{"poses", "no robot poses given"};
  for (std::size_t r = 0; r < poses.size(); ++r) {
    const Pose& p = poses[r];
    // Compared in grid units first, so that huge coordinates never reach an int conversion.
    const Vec2 g = geometry_.toGridUnits(p.position);
    if (!std::isfinite(p.heading) || !(g.x >= 0.0 && g.x < geometry_.width) ||
        !(g.y >= 0.0 && g.y < geometry_.height)) {
      std::ostringstream e;
      e << "robot " << r << " pose (" << p.position.x << ", " << p.position.y << ", " << p.heading
        << ") is not finite or lies outside the map [" << geometry_.origin.x << ", "
        << geometry_.origin.x + geometry_.widthMetres() << "] x [" << geometry_.origin.y << ", "
        << geometry_.origin.y + geometry_.heightMetres() << "] m";
      return Error{"poses", e.str()};
    }
  }
  positions_.clear();
  headings_.clear();
  for (const Pose& p : poses) {
    positions_.push_back(p.position);
    headings_.push_back(p.heading);
  }
  // Decided exactly as Simulation::step() does: bounded fields first, the complete field when
  // some robot falls back to coverage.
  planner_.computeFields(belief_, positions_, headings_, *strategy_, true);
  exploration_complete_ = planner_.frontierPartition().total() == 0;
  decisions_.resize(poses.size());
  planner_.decide(*strategy_, decisions_);
  // Every change so far is in the masks now.
  belief_.clearChanges();

  fillCommands(poses);
  return std::span<const RobotCommand>(commands_);
}

Result<std::span<const RobotCommand>> Controller::commandsToward(std::span<const Pose> poses,
                                                                 std::span<const Vec2> goals,
                                                                 double arrive_tolerance) {
  if (planner_.positions().empty() || planner_.positions().size() != poses.size() ||
      goals.size() != poses.size())
    return Error{"goals", "call decide() for the same robots first; one goal per robot"};
  if (!std::isfinite(arrive_tolerance) || arrive_tolerance < 0.0)
    return Error{"goals", "arrive_tolerance must be a finite number >= 0 m"};
  for (const Vec2 g : goals)
    if (!std::isfinite(g.x) || !std::isfinite(g.y)) return Error{"goals", "a goal is not finite"};
  const GridGeometry& geo = belief_.geometry();
  decisions_.resize(poses.size());
  for (std::size_t r = 0; r < poses.size(); ++r) {
    Decision& d = decisions_[r];
    d = Decision{};
    d.heading = poses[r].heading;
    if (distance(poses[r].position, goals[r]) <= arrive_tolerance) continue;  // Idle: arrived
    const std::optional<RouteLeg> leg =
        routeLeg(planner_.traversable(), planner_.blocking(), geo, planner_.positions()[r],
                 goals[r], config_.distance_mode, route_scratch_);
    if (!leg) continue;  // Idle: nowhere to go
    d.mode = RobotMode::Cover;
    d.heading = leg->heading;
    d.goal_distance = leg->leg;
  }
  positions_.assign(planner_.positions().begin(), planner_.positions().end());
  fillCommands(poses);
  return std::span<const RobotCommand>(commands_);
}

void Controller::fillCommands(std::span<const Pose> poses) {
  commands_.resize(poses.size());
  for (std::size_t r = 0; r < poses.size(); ++r) {
    RobotCommand& c = commands_[r];
    c.decision = decisions_[r];
    c.goal = goalPoint(positions_[r], c.decision);
    if (config_.dynamics == DynamicsKind::Integrator) {
      c.step = integratorStep(config_.speed, c.decision);
      c.unicycle = {};
    } else {
      c.step = 0.0;
      c.unicycle = unicycleCommand(config_.unicycle, config_.speed, poses[r].heading, c.decision);
    }
  }
}

}  // namespace dc
