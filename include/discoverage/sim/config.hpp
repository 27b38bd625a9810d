#pragma once
// Everything that defines a simulated run apart from the map: robots, dynamics, sensing,
// strategy and limits. Plain values; validated by validateConfig().

#include <cstdint>
#include <string>
#include <vector>

#include "discoverage/control/controller.hpp"
#include "discoverage/control/motion_command.hpp"
#include "discoverage/core/geodesic.hpp"
#include "discoverage/core/result.hpp"
#include "discoverage/explore/registry.hpp"
#include "discoverage/sim/communication.hpp"

namespace dc {

struct SimConfig {
  int robot_count = 1;            ///< used when `starts` is empty (random seeded starts)
  std::vector<Vec2> starts;       ///< start positions [m]; empty = random
  std::vector<double> start_headings;  ///< [rad]; empty = all 0
  DynamicsKind dynamics = DynamicsKind::Integrator;
  UnicycleParams unicycle;
  double sensor_range = 2.0;  ///< r [m], > 0
  double speed = 0.1;         ///< v [m/iteration], > 0 and <= sensor_range (longer steps skip unsensed cells)
  double robot_radius = 0.0;  ///< [m] >= 0; obstacles are inflated by it for planning and motion
  DistanceMode distance_mode = DistanceMode::Octile;
  /// [m] >= 0: frontier clusters smaller than this are ignored for planning
  /// (PlannerSettings::min_frontier_size, explore_lite's meaning); 0 = keep all
  double min_frontier_size = 0.0;
  std::string strategy = "discoverage";
  ParameterOverrides strategy_parameters;
  std::uint64_t seed = 1;
  /// Iteration cap [iterations]: the run ends as max_iterations after this many; 0 = auto
  /// (effectiveIterationCap: large enough for maps of any size).
  int max_iterations = 0;
  int stall_iterations = 0;    ///< stop when explored area has not grown this long; 0 = auto
  int coverage_iterations = 0; ///< after exploration completes, keep covering this many iterations
  CommConfig comm;             ///< communication between the robots (sim/communication.hpp)
  /// Each robot decides every `period` iterations [iterations] (>= 1) and moves on its last
  /// decision in between: empty = every iteration, one value = every robot, else one per robot.
  std::vector<int> decision_periods;
  /// Offsets robot r's decisions by a phase drawn from [0, period_r) (seeded by
  /// phaseGeneratorSeed(seed)); false: every robot decides at iterations 0, period, 2·period, ...
  bool random_phase = false;
};

/// The decision period [iterations] of each of `robots` robots (decision_periods expanded).
std::vector<int> decisionPeriods(const SimConfig& config, int robots);
/// Each robot's phase offset [iterations] in [0, period): 0, or drawn when random_phase.
std::vector<int> decisionPhases(const SimConfig& config, int robots);

/// Checks ranges; the error (Error::where "configuration") names the setting and the value.
Status validateConfig(const SimConfig& config);

/// The number of robots a configuration runs: one per given start, else `robot_count`.
inline long long teamSize(const SimConfig& config) {
  return config.starts.empty() ? config.robot_count : static_cast<long long>(config.starts.size());
}

/// The planner settings of a simulation of `config` (its planner, and under limited communication
/// every robot's own): speed, range, geodesic mode and min_frontier_size.
inline PlannerSettings plannerSettings(const SimConfig& config) {
  return {.speed = config.speed,
          .sensor_range = config.sensor_range,
          .distance_mode = config.distance_mode,
          .min_frontier_size = config.min_frontier_size};
}

/// The controller settings that decide as a simulation of `config` does (strategy, range, speed,
/// radius, geodesic mode, dynamics, unicycle rule and min_frontier_size; the ROS occupancy
/// thresholds are defaults).
ControllerConfig controllerConfig(const SimConfig& config);

/// The stall limit actually used: `stall_iterations`, or when 0 twice the iterations needed to
/// cross the map's width plus height at `speed`, at least 200 and at most 1e9.
int effectiveStallLimit(const SimConfig& config, double map_width_m, double map_height_m);

/// The iteration cap of a run whose explorable area is `explorable_m2` [m²] (>= 0): when
/// `max_iterations` is 0, kAutoCapOptimumMultiple times the iterations in which the team could
/// explore that area at the optimum bound (paper V-A, 2·v·r per robot and iteration), and at
/// least kAutoCapMinimum; else `max_iterations`. At most 1e9. The survey of the shared maps needed
/// up to 14 times that bound (docs/model.md, "Termination"), so auto stops only runs that are stuck
/// without the stall limit noticing, not slow ones.
int effectiveIterationCap(const SimConfig& config, double explorable_m2);
inline constexpr int kAutoCapMinimum = 20000;
inline constexpr double kAutoCapOptimumMultiple = 50.0;

}  // namespace dc
