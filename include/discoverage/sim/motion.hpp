#pragma once
// Robot dynamics with collision safety: a step never enters a blocked cell (obstacle, unknown,
// inflated) nor leaves the map.

#include <cstdint>
#include <random>

#include "discoverage/core/grid.hpp"
#include "discoverage/explore/strategy.hpp"
#include "discoverage/sim/config.hpp"

namespace dc {

/// Moves from `from` by `step` [m] as far as the blocking mask allows: the full step when the
/// straight segment is clear (conservative line of sight, include/discoverage/core/line_of_sight.hpp)
/// and ends on a free cell; otherwise whichever gets farthest in the commanded direction of: stopping
/// at the farthest clear point of the step, or sliding along the x or y axis (each as far as clear).
/// `from` must lie on a free cell; the result always does, and from it the robot can move again.
Vec2 moveSafely(const Grid<std::uint8_t>& blocking, const GridGeometry& geometry, Vec2 from,
                Vec2 step);

struct RobotState {
  Vec2 position;          ///< [m]
  double heading = 0.0;   ///< [rad]
  double path_length = 0.0;  ///< travelled distance [m]
  RobotMode mode = RobotMode::Idle;
};

/// Applies one iteration of the configured dynamics to `robot` for `decision`.
/// Integrator (eq. 7): Explore moves v along the heading; Cover moves min(v, goal distance).
/// Unicycle: turns toward the heading by at most turn_rate; when within the tolerance it drives
/// with speed min(v, gain * goal distance); optional Gaussian noise from `rng`.
void applyDynamics(const SimConfig& config, const Grid<std::uint8_t>& blocking,
                   const GridGeometry& geometry, const Decision& decision, std::mt19937_64& rng,
                   RobotState& robot);

}  // namespace dc
