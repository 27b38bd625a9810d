#pragma once
// What a decision asks of a robot's drive: the integrator step of the paper's eq. 7 and the
// bang-bang unicycle rule of its e-puck experiment (V-B). The simulator applies these commands to
// simulated robots (include/discoverage/sim/motion.hpp); the controller hands them to real ones
// (include/discoverage/control/controller.hpp). Units: metres, radians, iterations.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "discoverage/core/enum_names.hpp"
#include "discoverage/core/geometry.hpp"
#include "discoverage/explore/strategy.hpp"

namespace dc {

enum class DynamicsKind : std::uint8_t {
  Integrator,  ///< p(k+1) = p(k) + v (cos d, sin d) (paper eq. 7)
  Unicycle,    ///< bang-bang: turn in place, then drive straight (paper V-B)
};
inline constexpr EnumNames<DynamicsKind, 2> kDynamicsKindNames{
    {{{DynamicsKind::Integrator, "integrator"}, {DynamicsKind::Unicycle, "unicycle"}}}};
inline std::string_view toString(DynamicsKind d) { return kDynamicsKindNames.name(d); }
inline std::optional<DynamicsKind> parseDynamicsKind(std::string_view text) {
  return kDynamicsKindNames.parse(text);
}

/// Bang-bang unicycle control of the e-puck experiment (paper V-B).
struct UnicycleParams {
  double turn_rate = 0.5;          ///< maximum turn per iteration [rad/iteration], > 0
  double heading_tolerance = 0.2;  ///< drive only when |heading error| <= this [rad]
  double gain = 0.5;               ///< speed = min(v, gain * goal distance) [1/iteration]
  double heading_noise = 0.0;      ///< simulation only: std. dev. of heading noise per iteration [rad]
  double position_noise = 0.0;     ///< simulation only: std. dev. of position noise per axis [m]
};

/// Travel of an integrator robot this iteration [m]: v while exploring (min(v, goal distance)
/// when the decision says stop_at_goal), min(v, goal distance) while covering (so it stops at its
/// centroid), 0 when idle. `speed` v [m/iteration] > 0.
inline double integratorStep(double speed, const Decision& decision) {
  switch (decision.mode) {
    case RobotMode::Explore:
      return decision.stop_at_goal ? std::min(speed, decision.goal_distance) : speed;
    case RobotMode::Cover: return std::min(speed, decision.goal_distance);
    case RobotMode::Idle: return 0.0;
  }
  return 0.0;
}

/// One iteration of the bang-bang rule: either a turn in place or a straight drive.
struct UnicycleCommand {
  bool turning = false;  ///< true: turn by `turn`, do not drive; false: drive `forward`
  double forward = 0.0;  ///< v [m/iteration], >= 0
  double turn = 0.0;     ///< omega [rad/iteration], |turn| <= turn_rate
};

/// The bang-bang rule for a robot heading `heading` [rad]: when the heading error exceeds the
/// tolerance it turns toward the commanded heading by at most turn_rate, else it drives with speed
/// min(v, gain * goal distance). Idle robots get the zero command.
inline UnicycleCommand unicycleCommand(const UnicycleParams& u, double speed, double heading,
                                       const Decision& decision) {
  if (decision.mode == RobotMode::Idle) return {};
  const double error = wrapAngle(decision.heading - heading);
  if (std::abs(error) > u.heading_tolerance)
    return {true, 0.0, std::clamp(error, -u.turn_rate, u.turn_rate)};
  return {false, std::min(speed, u.gain * decision.goal_distance), 0.0};
}

}  // namespace dc
