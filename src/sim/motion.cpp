#include "discoverage/sim/motion.hpp"

#include <algorithm>
#include <cmath>

#include "discoverage/core/line_of_sight.hpp"

namespace dc {
namespace {

bool clearStep(const Grid<std::uint8_t>& blocking, const GridGeometry& geo, Vec2 a, Vec2 b) {
  const Cell cb = geo.cellAt(b);
  if (!geo.contains(cb) || blocking.at(cb)) return false;
  return segmentClear(blocking, geo, a, b);
}

}  // namespace

// Largest fraction f in [0, 1] of `step` with a clear move. Clearance is monotone along a
// segment (a sub-segment touches a subset of the squares), so bisection finds it.
double clearFraction(const Grid<std::uint8_t>& blocking, const GridGeometry& geo, Vec2 from, Vec2 step) {
  if (clearStep(blocking, geo, from, from + step)) return 1.0;
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (clearStep(blocking, geo, from, from + mid * step)) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return lo;
}

Vec2 moveSafely(const Grid<std::uint8_t>& blocking, const GridGeometry& geo, Vec2 from, Vec2 step) {
  const double length = norm(step);
  if (length == 0.0) return from;
  if (clearStep(blocking, geo, from, from + step)) return from + step;
  // Candidates: stop short along the step, or slide along either axis. The one that gets
  // farthest in the commanded direction wins (ties: the straight move), so a robot pressed
  // against a wall slides along it and a robot heading into a dead end still closes in.
  const double f = clearFraction(blocking, geo, from, step);
  Vec2 best = from + f * step;
  double best_progress = f * length;
  for (const Vec2 axis : {Vec2{step.x, 0.0}, Vec2{0.0, step.y}}) {
    const double axis_length = norm(axis);
    if (axis_length <= 1e-9 * length) continue;
    const double g = clearFraction(blocking, geo, from, axis);
    const double progress = g * axis_length * axis_length / length;
    if (progress > best_progress) {
      best_progress = progress;
      best = from + g * axis;
    }
  }
  return best_progress > 0.0 ? best : from;
}

void applyDynamics(const SimConfig& config, const Grid<std::uint8_t>& blocking,
                   const GridGeometry& geo, const Decision& decision, std::mt19937_64& rng,
                   RobotState& robot) {
  robot.mode = decision.mode;
  if (decision.mode == RobotMode::Idle) return;
  const Vec2 before = robot.position;
  if (config.dynamics == DynamicsKind::Integrator) {
    robot.heading = wrapAngle(decision.heading);
    const Vec2 unit = unitVector(robot.heading);
    double length = integratorStep(config.speed, decision);
    // A blocked full step would stop short or slide along an axis past the goal point, which in
    // front of a slot flips the robot between the two sides of its entrance. Stopping at a goal
    // point that is nearer (for MinDist the path's first corner, visible by construction) follows
    // the path instead.
    if (decision.mode == RobotMode::Explore && decision.goal_distance > 0.0 &&
        decision.goal_distance < length &&
        !clearStep(blocking, geo, robot.position, robot.position + length * unit))
      length = decision.goal_distance;
    robot.position = moveSafely(blocking, geo, robot.position, length * unit);
  } else {
    const UnicycleParams& u = config.unicycle;
    std::normal_distribution<double> unit_normal(0.0, 1.0);
    const UnicycleCommand command = unicycleCommand(u, config.speed, robot.heading, decision);
    if (command.turning) {
      // Tracking noise makes the turn under- or overshoot (paper V-B).
      robot.heading = wrapAngle(robot.heading + command.turn + u.heading_noise * unit_normal(rng));
    } else {
      robot.heading = wrapAngle(robot.heading + u.heading_noise * unit_normal(rng));
      Vec2 step = command.forward * unitVector(robot.heading);
      if (u.position_noise > 0.0) {
        const double nx = unit_normal(rng), ny = unit_normal(rng);
        step += Vec2{u.position_noise * nx, u.position_noise * ny};
      }
      robot.position = moveSafely(blocking, geo, robot.position, step);
    }
  }
  robot.path_length += distance(before, robot.position);
}

}  // namespace dc
