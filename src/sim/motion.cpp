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

Vec2 moveSafely(const Grid<std::uint8_t>& blocking, const GridGeometry& geo, Vec2 from, Vec2 step) {
  if (step.x == 0.0 && step.y == 0.0) return from;
  if (clearStep(blocking, geo, from, from + step)) return from + step;
  // Slide: keep the larger axis component that is clear.
  const Vec2 along_x{step.x, 0.0}, along_y{0.0, step.y};
  const bool x_first = std::abs(step.x) >= std::abs(step.y);
  for (const Vec2 s : {x_first ? along_x : along_y, x_first ? along_y : along_x}) {
    if ((s.x != 0.0 || s.y != 0.0) && clearStep(blocking, geo, from, from + s)) return from + s;
  }
  // Stop short: clearance is monotone along the segment, so bisect on the fraction.
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 30; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (clearStep(blocking, geo, from, from + mid * step)) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return lo > 0.0 ? from + lo * step : from;
}

void applyDynamics(const SimConfig& config, const Grid<std::uint8_t>& blocking,
                   const GridGeometry& geo, const Decision& decision, std::mt19937_64& rng,
                   RobotState& robot) {
  robot.mode = decision.mode;
  if (decision.mode == RobotMode::Idle) return;
  const Vec2 before = robot.position;
  if (config.dynamics == DynamicsKind::Integrator) {
    const double step =
        decision.mode == RobotMode::Explore ? config.speed : std::min(config.speed, decision.goal_distance);
    robot.heading = wrapAngle(decision.heading);
    robot.position = moveSafely(blocking, geo, robot.position, step * unitVector(robot.heading));
  } else {
    const UnicycleParams& u = config.unicycle;
    std::normal_distribution<double> unit_normal(0.0, 1.0);
    const double error = wrapAngle(decision.heading - robot.heading);
    if (std::abs(error) > u.heading_tolerance) {
      const double turn = std::clamp(error, -u.turn_rate, u.turn_rate);
      // Tracking noise makes the turn under- or overshoot (paper V-B).
      robot.heading = wrapAngle(robot.heading + turn + u.heading_noise * unit_normal(rng));
    } else {
      robot.heading = wrapAngle(robot.heading + u.heading_noise * unit_normal(rng));
      const double speed = std::min(config.speed, u.gain * decision.goal_distance);
      Vec2 step = speed * unitVector(robot.heading);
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
