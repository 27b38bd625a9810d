// The C++20 side of the simulated world: the engine's map loader, sensor model and collision-safe
// motion, wired together; the loader's exception is caught here, at the app boundary.
#include "sim_world.hpp"

#include <cmath>
#include <sstream>

#include "discoverage/control/route.hpp"
#include "discoverage/core/belief_map.hpp"
#include "discoverage/core/sensor.hpp"
#include "discoverage/io/errors.hpp"
#include "discoverage/io/map_loader.hpp"
#include "discoverage/sim/motion.hpp"
#include "discoverage/sim/simulation.hpp"

namespace dc_ros {

struct SimWorld::Impl {
  dc::TruthMap truth;
  dc::Grid<std::uint8_t> blocking;
  dc::Grid<std::uint8_t> motion_blocking;  // the mask of the current moveAll()
  dc::Grid<std::uint8_t> known_traversable;  // stepToward(): known free + the robots' cells
  dc::RouteScratch route;
  /// motion_blocking (and known_traversable) from the belief and the current poses.
  void knownSpaceMasks();
  bool known_space_motion = false;
  dc::Grid<std::uint8_t> reachable;
  int reachable_count = 0;
  dc::BeliefMap belief;
  dc::SensorScratch scratch;
  std::vector<std::int8_t> occupancy;
  std::vector<Pose2D> poses;
  double range = 2.0;
};

SimWorld::SimWorld(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SimWorld::~SimWorld() = default;

std::unique_ptr<SimWorld> SimWorld::make(const WorldConfig& config, std::string& error) {
  auto impl = std::make_unique<Impl>();
  try {
    impl->truth = dc::io::loadMap(config.map_path);
  } catch (const dc::io::InputError& e) {
    error = e.what();
    return nullptr;
  }
  if (!(config.sensor_range > 0.0)) {
    error = "sensor_range must be > 0 m";
    return nullptr;
  }
  if (config.starts.empty()) {
    error = "no robot starts";
    return nullptr;
  }
  const dc::GridGeometry& g = impl->truth.geometry;
  std::vector<dc::Vec2> starts;
  for (std::size_t i = 0; i < config.starts.size(); ++i) {
    const dc::Vec2 p{config.starts[i].x, config.starts[i].y};
    const dc::Vec2 u = g.toGridUnits(p);
    if (!(u.x >= 0.0 && u.x < g.width && u.y >= 0.0 && u.y < g.height) ||
        impl->truth.cells[g.index(g.cellAt(p))] != dc::Truth::Free) {
      std::ostringstream e;
      e << "start " << i << " (" << p.x << ", " << p.y << ") is not on a free cell of "
        << config.map_path;
      error = e.str();
      return nullptr;
    }
    starts.push_back(p);
  }
  impl->blocking = dc::blockingMask(impl->truth);
  impl->reachable = dc::reachableFreeCells(impl->truth, starts);
  for (std::uint8_t r : impl->reachable) impl->reachable_count += r;
  impl->belief = dc::BeliefMap(g);
  impl->occupancy.assign(static_cast<std::size_t>(g.cellCount()), -1);
  impl->poses = config.starts;
  impl->range = config.sensor_range;
  impl->known_space_motion = config.known_space_motion;
  return std::unique_ptr<SimWorld>(new SimWorld(std::move(impl)));
}

GridInfo SimWorld::grid() const {
  const dc::GridGeometry& g = impl_->truth.geometry;
  return {g.width, g.height, g.resolution, g.origin.x, g.origin.y};
}

const std::vector<std::int8_t>& SimWorld::belief() const {
  return impl_->occupancy;
}
int SimWorld::robotCount() const {
  return static_cast<int>(impl_->poses.size());
}
Pose2D SimWorld::pose(int robot) const {
  return impl_->poses.at(static_cast<std::size_t>(robot));
}

namespace {

bool moveOn(const dc::Grid<std::uint8_t>& blocking, const dc::GridGeometry& g, Pose2D& p,
            double forward, double turn) {
  p.yaw = dc::wrapAngle(p.yaw + turn);
  const dc::Vec2 step = forward * dc::unitVector(p.yaw);
  const dc::Vec2 to = dc::moveSafely(blocking, g, {p.x, p.y}, step);
  const bool full =
      std::abs(to.x - (p.x + step.x)) < 1e-12 && std::abs(to.y - (p.y + step.y)) < 1e-12;
  p.x = to.x;
  p.y = to.y;
  return full;
}

}  // namespace

bool SimWorld::move(int robot, double forward, double turn) {
  return moveOn(impl_->blocking, impl_->truth.geometry,
                impl_->poses.at(static_cast<std::size_t>(robot)), forward, turn);
}

void SimWorld::Impl::knownSpaceMasks() {
  // The masks dc::TeamPlanner hands dc::Simulation's motion: the belief's traversable cells plus
  // each robot's own cell, from the poses before this step.
  const dc::GridGeometry& g = truth.geometry;
  known_traversable = belief.traversable();
  for (const Pose2D& p : poses) known_traversable[g.index(g.cellAt({p.x, p.y}))] = 1;
  motion_blocking.reset(g.width, g.height);
  for (int i = 0; i < known_traversable.size(); ++i)
    motion_blocking[i] = known_traversable[i] ? 0 : 1;
}

int SimWorld::moveAll(const std::vector<Motion>& motions) {
  Impl& m = *impl_;
  const dc::GridGeometry& g = m.truth.geometry;
  const dc::Grid<std::uint8_t>* mask = &m.blocking;
  if (m.known_space_motion) {
    m.knownSpaceMasks();
    mask = &m.motion_blocking;
  }
  int cut = 0;
  for (std::size_t i = 0; i < m.poses.size() && i < motions.size(); ++i)
    cut += !moveOn(*mask, g, m.poses[i], motions[i].forward, motions[i].turn);
  return cut;
}

GoalProgress SimWorld::stepToward(int robot, double x, double y, double speed,
                                  double tolerance) {
  Impl& m = *impl_;
  Pose2D& p = m.poses.at(static_cast<std::size_t>(robot));
  const dc::Vec2 from{p.x, p.y}, goal{x, y};
  if (dc::distance(from, goal) <= tolerance) return GoalProgress::Arrived;
  m.knownSpaceMasks();
  const std::optional<dc::RouteLeg> leg =
      dc::routeLeg(m.known_traversable, m.motion_blocking, m.truth.geometry, from, goal,
                   dc::DistanceMode::Octile, m.route);
  if (!leg) return GoalProgress::Unreachable;
  p.yaw = dc::wrapAngle(leg->heading);
  const dc::Vec2 to = dc::moveSafely(m.motion_blocking, m.truth.geometry, from,
                                     std::min(speed, leg->leg) * dc::unitVector(p.yaw));
  p.x = to.x;
  p.y = to.y;
  return GoalProgress::Moving;
}

BeliefWindow SimWorld::sense() {
  impl_->belief.clearChanges();
  for (const Pose2D& p : impl_->poses)
    dc::sense(impl_->truth, impl_->blocking, {p.x, p.y}, impl_->range, impl_->belief,
              impl_->scratch);
  BeliefWindow w;
  const std::vector<int>& changed = impl_->belief.changedCells();
  if (changed.empty()) return w;
  const dc::GridGeometry& g = impl_->truth.geometry;
  int x0 = g.width, y0 = g.height, x1 = -1, y1 = -1;
  for (int i : changed) {
    const dc::Cell c = g.cellOf(i);
    x0 = std::min(x0, c.x);
    y0 = std::min(y0, c.y);
    x1 = std::max(x1, c.x);
    y1 = std::max(y1, c.y);
    const dc::Knowledge k = impl_->belief.at(i);
    impl_->occupancy[static_cast<std::size_t>(i)] =
        k == dc::Knowledge::Free ? 0 : (k == dc::Knowledge::Obstacle ? 100 : -1);
  }
  w = {x0, y0, x1 - x0 + 1, y1 - y0 + 1, {}};
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      w.cells.push_back(impl_->occupancy[static_cast<std::size_t>(g.index({x, y}))]);
  return w;
}

double SimWorld::exploredFraction() const {
  if (impl_->reachable_count == 0) return 1.0;
  int known = 0;
  for (int i = 0; i < impl_->truth.geometry.cellCount(); ++i)
    known += impl_->reachable[i] != 0 && impl_->belief.at(i) == dc::Knowledge::Free;
  return static_cast<double>(known) / impl_->reachable_count;
}

}  // namespace dc_ros
