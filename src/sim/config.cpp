#include "discoverage/sim/config.hpp"

#include <algorithm>
#include <cassert>
#include <random>
#include <cmath>
#include <sstream>

namespace dc {

Status validateConfig(const SimConfig& c) {
  std::ostringstream e;
  if (c.starts.empty() && c.robot_count <= 0)
    e << "robots: need at least one robot (got " << c.robot_count << ")";
  else if (teamSize(c) > kMaxGeodesicSources)
    e << "robots: at most " << kMaxGeodesicSources << " robots (got " << teamSize(c)
      << "): the partition stores robot indices in 16 bits";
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
    e << "max_iterations: must be >= 0 (0 = auto; got " << c.max_iterations << ")";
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
  else if (std::isnan(c.comm.range) || c.comm.range < 0.0)
    e << "comm.range: must be >= 0 m or inf (got " << c.comm.range << ")";
  else if (c.comm.latency < 0)
    e << "comm.latency: must be >= 0 iterations (got " << c.comm.latency << ")";
  else if (!(c.comm.loss >= 0.0 && c.comm.loss <= 1.0))
    e << "comm.loss: must be a probability in [0, 1] (got " << c.comm.loss << ")";
  else if (c.comm.bandwidth < 0)
    e << "comm.bandwidth: must be >= 0 cells per iteration (0 = unlimited; got " << c.comm.bandwidth << ")";
  else if (c.comm.forget_after < 0)
    e << "comm.forget_after: must be >= 0 iterations (0 = auto; got " << c.comm.forget_after << ")";
  else if (c.decision_periods.size() > 1 &&
           c.decision_periods.size() != static_cast<std::size_t>(teamSize(c)))
    e << "robots.period: " << c.decision_periods.size() << " periods given for " << teamSize(c)
      << " robots (give one, or one per robot)";
  else if (std::any_of(c.decision_periods.begin(), c.decision_periods.end(), [](int p) { return p < 1; }))
    e << "robots.period: every period must be >= 1 iteration";
  if (e.str().empty()) return {};
  return Error{"configuration", e.str()};
}

std::vector<int> decisionPeriods(const SimConfig& c, int robots) {
  if (c.decision_periods.empty()) return std::vector<int>(static_cast<std::size_t>(robots), 1);
  if (c.decision_periods.size() == 1) return std::vector<int>(static_cast<std::size_t>(robots), c.decision_periods[0]);
  assert(static_cast<int>(c.decision_periods.size()) == robots);
  return c.decision_periods;
}

std::vector<int> decisionPhases(const SimConfig& c, int robots) {
  const std::vector<int> periods = decisionPeriods(c, robots);
  std::vector<int> phases(periods.size(), 0);
  if (!c.random_phase) return phases;
  std::mt19937_64 rng(phaseGeneratorSeed(c.seed));
  for (std::size_t r = 0; r < periods.size(); ++r)
    phases[r] = static_cast<int>(rng() % static_cast<std::uint64_t>(periods[r]));
  return phases;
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

int effectiveIterationCap(const SimConfig& c, double explorable_m2) {
  assert(explorable_m2 >= 0.0);
  if (c.max_iterations > 0) return c.max_iterations;
  const double per_iteration = 2.0 * c.speed * c.sensor_range * static_cast<double>(teamSize(c));
  const double cap = std::ceil(kAutoCapOptimumMultiple * explorable_m2 / per_iteration);
  return cap >= 1e9 ? 1'000'000'000 : std::max(kAutoCapMinimum, static_cast<int>(cap));
}

}  // namespace dc
