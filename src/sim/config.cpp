#include "discoverage/sim/config.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace dc {

Status validateConfig(const SimConfig& c) {
  std::ostringstream e;
  if (c.starts.empty() && c.robot_count <= 0)
    e << "robots: need at least one robot (got " << c.robot_count << ")";
  else if (!(c.sensor_range > 0.0 && std::isfinite(c.sensor_range)))
    e << "range: sensing range must be a positive number of metres (got " << c.sensor_range << ")";
  else if (!(c.speed > 0.0 && std::isfinite(c.speed)))
    e << "speed: must be a positive number of metres per iteration (got " << c.speed << ")";
  else if (c.speed > c.sensor_range)
    e << "speed: must not exceed the sensing range (" << c.speed << " m per iteration > range " << c.sensor_range
      << " m): the robot would pass cells it never senses";
  else if (!(c.robot_radius >= 0.0 && std::isfinite(c.robot_radius)))
    e << "robot_radius: must be >= 0 m (got " << c.robot_radius << ")";
  else if (!(c.min_frontier_size >= 0.0 && std::isfinite(c.min_frontier_size)))
    e << "min_frontier_size: must be >= 0 m (got " << c.min_frontier_size << ")";
  else if (c.max_iterations < 0)
    e << "max_iterations: must be >= 0 (got " << c.max_iterations << ")";
  else if (c.stall_iterations < 0)
    e << "stall_iterations: must be >= 0 (got " << c.stall_iterations << ")";
  else if (c.coverage_iterations < 0)
    e << "coverage_iterations: must be >= 0 (got " << c.coverage_iterations << ")";
  else if (!c.start_headings.empty() && c.start_headings.size() != c.starts.size())
    e << "start headings: " << c.start_headings.size() << " given for " << c.starts.size()
      << " start positions";
  else if (!(c.unicycle.turn_rate > 0.0 && std::isfinite(c.unicycle.turn_rate)))
    e << "unicycle.turn_rate: must be > 0 rad/iteration (got " << c.unicycle.turn_rate << ")";
  else if (!(c.unicycle.heading_tolerance >= 0.0 && std::isfinite(c.unicycle.heading_tolerance)))
    e << "unicycle.heading_tolerance: must be >= 0 rad";
  else if (!(c.unicycle.gain > 0.0 && std::isfinite(c.unicycle.gain)))
    e << "unicycle.gain: must be > 0";
  else if (!(c.unicycle.heading_noise >= 0.0 && std::isfinite(c.unicycle.heading_noise)) ||
           !(c.unicycle.position_noise >= 0.0 && std::isfinite(c.unicycle.position_noise)))
    e << "unicycle noise: standard deviations must be finite and >= 0";
  if (e.str().empty()) return {};
  return Error{"configuration", e.str()};
}

ControllerConfig controllerConfig(const SimConfig& c) {
  ControllerConfig k;
  k.strategy = c.strategy;
  k.strategy_parameters = c.strategy_parameters;
  k.sensor_range = c.sensor_range;
  k.speed = c.speed;
  k.robot_radius = c.robot_radius;
  k.distance_mode = c.distance_mode;
  k.dynamics = c.dynamics;
  k.unicycle = c.unicycle;
  k.min_frontier_size = c.min_frontier_size;
  return k;
}

int effectiveStallLimit(const SimConfig& c, double w, double h) {
  if (c.stall_iterations > 0) return c.stall_iterations;
  // In floating point first: a tiny speed on a large map needs more iterations than an int holds.
  const double crossing = std::ceil(2.0 * (w + h) / c.speed);
  return crossing >= 1e9 ? 1'000'000'000 : std::max(200, static_cast<int>(crossing));
}

}  // namespace dc
