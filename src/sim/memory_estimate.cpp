#include "discoverage/sim/memory_estimate.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "discoverage/control/team_planner.hpp"
#include "discoverage/core/belief_map.hpp"
#include "discoverage/sim/simulation.hpp"

namespace dc {
namespace {

// Capacity of a vector grown by push_back to `size` elements (libstdc++ and libc++ double it).
std::uint64_t grownCapacity(std::uint64_t size) { return size == 0 ? 0 : std::bit_ceil(size); }

}  // namespace

MemoryEstimate estimateRunMemory(const GridGeometry& geometry, const SimConfig& config,
                                 const Strategy& strategy, double explorable_bound_m2) {
  const auto n = static_cast<std::uint64_t>(geometry.cellCount());
  const int robots = static_cast<int>(teamSize(config));
  const auto team = static_cast<std::uint64_t>(std::max(robots, 1));
  // A round changes at most what the robots' sensing disks cover.
  const double reach = config.sensor_range / geometry.resolution + 1.0;
  const double disk = std::min(static_cast<double>(n), 4.0 * reach * reach);
  const auto changes = static_cast<std::size_t>(std::min(static_cast<double>(n), disk * static_cast<double>(team)));
  const double explorable = explorable_bound_m2 >= 0.0 ? explorable_bound_m2
                                                     : static_cast<double>(n) * geometry.cellArea();
  const auto rounds = static_cast<std::uint64_t>(effectiveIterationCap(config, explorable)) + 1;
  MemoryEstimate e;
  e.terms.push_back({"ground truth and the explorable cells", n + (n + 63) / 64 * sizeof(std::uint64_t)});
  e.terms.push_back({"belief map", BeliefMap::estimateMemoryBytes(geometry, changes)});
  e.terms.push_back({"team planner (masks, fields, scratch)",
                     TeamPlanner::estimateMemoryBytes(geometry, robots, config.distance_mode)});
  e.terms.push_back({"strategy", strategy.estimateMemoryBytes(geometry, robots, config.distance_mode)});
  if (config.comm.model == CommModel::Limited)
    e.terms.push_back({"robots' own maps, logs, messages and planners",
                       TeamKnowledge::estimateMemoryBytes(geometry, robots, config.comm,
                                                          static_cast<std::size_t>(disk),
                                                          config.distance_mode)});
  e.terms.push_back({"history", grownCapacity(rounds) * sizeof(IterationMetrics) +
                                    grownCapacity(rounds * team) * sizeof(RobotState)});
  return e;
}

std::size_t Simulation::memoryBytes() const {
  return truth_.cells.capacityBytes() + explorable_.capacityBytes() + belief_.memoryBytes() +
         planner_.memoryBytes() + strategy_->memoryBytes() + capacityBytes(history_) +
         capacityBytes(trajectory_) + capacityBytes(robots_) + capacityBytes(decisions_) +
         (knowledge_ ? knowledge_->memoryBytes() : 0);
}

}  // namespace dc
