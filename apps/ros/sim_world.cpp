// The C++20 side of the simulated world: the engine's map loader, sensor model and collision-safe
// motion, wired together; the loader's exception is caught here, at the app boundary.
#include "sim_world.hpp"

#include <cmath>
#include <sstream>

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

bool SimWorld::move(int robot, double forward, double turn) {
  Pose2D& p = impl_->poses.at(static_cast<std::size_t>(robot));
  p.yaw = dc::wrapAngle(p.yaw + turn);
  const dc::Vec2 step = forward * dc::unitVector(p.yaw);
  const dc::Vec2 to = dc::moveSafely(impl_->blocking, impl_->truth.geometry, {p.x, p.y}, step);
  const bool full =
      std::abs(to.x - (p.x + step.x)) < 1e-12 && std::abs(to.y - (p.y + step.y)) < 1e-12;
  p.x = to.x;
  p.y = to.y;
  return full;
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
