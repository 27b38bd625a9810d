#pragma once
// The robot-in-the-loop controller: the team's decisions for real robots, without a ground truth.
//
// Feed it the team's occupancy grid in the ROS convention (nav_msgs/OccupancyGrid: int8 cells,
// row-major from the lower-left cell (0, 0), row 0 at the bottom, -1 unknown, 0..100 occupancy
// probability in percent) and the robots' poses; it answers with every robot's command, as the
// paper's e-puck experiment did from tracker poses (V-B). It decides through the same TeamPlanner
// as the simulator, so the simulation's belief and poses give the simulation's decisions, bit for
// bit. Fields and masks stay warm between calls: a changed window of the map costs only that
// window plus the field computation.
//
//   auto made = dc::Controller::make(dc::ControllerConfig{});   // DisCoverage, integrator
//   dc::Controller& c = made.value();
//   c.setMap({geometry, cells});                  // whole grid, at start or after a reset
//   for (;;) {
//     c.updateMap({x0, y0, w, h, window});        // what SLAM changed since the last call
//     auto commands = c.decide(poses);            // one RobotCommand per pose
//     ...
//   }
//
// Frames: poses and goal points are in the map frame of the grid (origin = world position of the
// lower-left corner of cell (0, 0), x right, y up, unrotated; docs/conventions.md). Units: metres,
// radians, iterations (one decide() call is one iteration of the paper's discrete-time loop).

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "discoverage/control/motion_command.hpp"
#include "discoverage/control/route.hpp"
#include "discoverage/control/team_planner.hpp"
#include "discoverage/core/belief_map.hpp"
#include "discoverage/core/result.hpp"
#include "discoverage/explore/registry.hpp"

namespace dc {

/// How occupancy values map to knowledge: value <= free_max is free, value >= occupied_min is an
/// obstacle, everything between and every negative value is unknown. The defaults are those of
/// ROS map_server (free below 0.196, occupied above 0.65).
struct OccupancyThresholds {
  int free_max = 19;      ///< [%], 0..100, < occupied_min
  int occupied_min = 65;  ///< [%], 0..100
};

struct ControllerConfig {
  std::string strategy = "discoverage";  ///< registry name (include/discoverage/explore/registry.hpp)
  ParameterOverrides strategy_parameters;
  double sensor_range = 2.0;  ///< r [m], > 0: the range the strategies assume the robots sense
  double speed = 0.1;         ///< v [m/iteration], > 0
  double robot_radius = 0.0;  ///< [m] >= 0: known obstacles are inflated by it
  DistanceMode distance_mode = DistanceMode::Octile;
  DynamicsKind dynamics = DynamicsKind::Integrator;  ///< which command fields to fill
  UnicycleParams unicycle;  ///< the bang-bang rule (its noise values are not used here)
  OccupancyThresholds thresholds;
  /// [m] >= 0, finite: frontier clusters smaller than this (cells × resolution of an 8-connected
  /// cluster, splitFrontierClusters()) are ignored, as explore_lite's min_frontier_size: no robot
  /// targets them or counts them as work, and exploration is complete when only such clusters
  /// remain. 0 (the default) keeps every frontier cell.
  double min_frontier_size = 0.0;
};

/// A whole occupancy grid; `cells` has geometry.cellCount() values, row-major from cell (0, 0).
struct OccupancyGridView {
  GridGeometry geometry;
  std::span<const std::int8_t> cells;
};

/// A changed window of the grid set by setMap(): cells (x0 .. x0+width-1, y0 .. y0+height-1),
/// row-major from (x0, y0) (nav_msgs-compatible map_msgs/OccupancyGridUpdate).
struct OccupancyGridPatch {
  int x0 = 0;
  int y0 = 0;
  int width = 0;
  int height = 0;
  std::span<const std::int8_t> cells;
};

/// A robot pose in the map frame.
struct Pose {
  Vec2 position;         ///< [m]
  double heading = 0.0;  ///< [rad]; the previous commanded heading for integrator robots
};

/// One robot's command for this iteration.
struct RobotCommand {
  Decision decision;  ///< mode, desired heading [rad] and goal distance [m] from the strategy
  Vec2 goal;          ///< goalPoint(position, decision) [m]
  /// Integrator: travel this iteration along decision.heading [m] (integratorStep()).
  double step = 0.0;
  /// Unicycle: the bang-bang command from the pose's heading (unicycleCommand()); zero for
  /// integrator robots.
  UnicycleCommand unicycle;
};

class Controller {
 public:
  /// Checks `config` and builds its strategy from the registry. Error::where is "configuration"
  /// or "strategy".
  static Result<Controller> make(const ControllerConfig& config);
  /// The same with a strategy object of your own (non-null); config.strategy and
  /// config.strategy_parameters are not read.
  static Result<Controller> make(const ControllerConfig& config, std::unique_ptr<Strategy> strategy);

  /// Replaces the whole map. Cells that only became known are added incrementally; a new geometry,
  /// or a known cell that changed (free <-> obstacle, or back to unknown, as after a SLAM loop
  /// closure), rebuilds the belief from scratch. Errors ("map": wrong cell count, a value outside
  /// -1..100, a bad geometry) leave the controller as it was.
  Status setMap(const OccupancyGridView& map);
  /// Overwrites a window of the map set by setMap() (same rules). Errors ("map": no map yet, the
  /// window outside the grid, wrong cell count, bad values) leave the controller as it was.
  Status updateMap(const OccupancyGridPatch& patch);

  /// Blacklisted regions, as exploration packages blacklist goals a navigation stack failed to
  /// reach: every cell whose centre lies within `radius` [m] of one of `centres` [m, map frame]
  /// and whose map value is not known (unknown, or between the thresholds) counts as an obstacle,
  /// so no frontier lies there any more and no strategy sends a robot there; known cells keep
  /// their knowledge, and a blacklisted cell the map learns later is known again. Replaces the
  /// previous blacklist (empty: none) and, with a map, rebuilds the belief; it is kept across
  /// setMap() calls, also with a new geometry. Errors ("blacklist": radius not > 0 or not finite,
  /// a non-finite centre) change nothing.
  Status setBlacklist(std::span<const Vec2> centres, double radius);
  std::span<const Vec2> blacklist() const { return blacklist_; }

  /// The command of every robot at `poses` (one per robot, in the same order; the team size may
  /// change between calls). Errors ("map": no map yet; "poses": none, a non-finite value, a
  /// position outside the grid) change nothing. The span is valid until the next call.
  Result<std::span<const RobotCommand>> decide(std::span<const Pose> poses);

  /// Commands that drive the robots at `poses` to `goals` [m, map frame] (goals[r] for robot r)
  /// instead of exploring, e.g. back to their starts once exploration is complete: robot r
  /// follows the geodesic path to its goal through the known traversable cells of the last
  /// decide() (routeLeg(), the masks TeamPlanner kept), as a Cover decision whose heading is the
  /// path's first leg and whose goal distance is that leg, so the dynamics slow down toward
  /// corners and stop at the goal. Idle within `arrive_tolerance` [m] >= 0 of the goal, or when
  /// the goal is off the grid or unreachable. Call it after decide() with the same poses.
  /// Errors ("goals": no decide() yet, sizes that differ from the last decide(), a non-finite
  /// goal or tolerance) change nothing. The span is valid until the next call.
  Result<std::span<const RobotCommand>> commandsToward(std::span<const Pose> poses,
                                                       std::span<const Vec2> goals,
                                                       double arrive_tolerance);

  /// True when the last decide() found no reachable frontier cell in any robot's Voronoi cell
  /// (cells of ignored clusters, config().min_frontier_size, do not count): exploration is
  /// complete and the robots are covering (or idle).
  bool explorationComplete() const { return exploration_complete_; }

  const ControllerConfig& config() const { return config_; }
  const Strategy& strategy() const { return *strategy_; }
  bool hasMap() const { return has_map_; }
  /// The belief built from the map (Free, Obstacle, Unknown per the thresholds).
  const BeliefMap& belief() const { return belief_; }
  /// The fields of the last decide() (complete only when the strategy asked for all of it or some
  /// robot was not exploring).
  const TeamPlanner& planner() const { return planner_; }

 private:
  Controller(ControllerConfig config, std::unique_ptr<Strategy> strategy);
  Knowledge classify(std::int8_t value) const;
  /// classify() of cell `index`, with unknown blacklisted cells as obstacles.
  Knowledge classifyAt(int index) const;
  /// Marks blacklisted_ for the current geometry.
  void markBlacklist();
  Status checkValues(std::span<const std::int8_t> cells) const;
  /// Brings the belief up to `occupancy_`: incrementally when only unknown cells became known in
  /// the box, else from scratch.
  void syncBelief(int x0, int y0, int width, int height);
  void rebuildBelief();
  /// commands_ from decisions_ for `poses` (the dynamics' command fields).
  void fillCommands(std::span<const Pose> poses);

  ControllerConfig config_;
  std::unique_ptr<Strategy> strategy_;
  GridGeometry geometry_;
  std::vector<std::int8_t> occupancy_;  // the latest map, row-major
  BeliefMap belief_;
  bool has_map_ = false;
  std::vector<Vec2> blacklist_;
  double blacklist_radius_ = 0.0;
  std::vector<std::uint8_t> blacklisted_;  // per cell; empty when the blacklist is
  TeamPlanner planner_;
  std::vector<Vec2> positions_;
  std::vector<double> headings_;
  std::vector<Decision> decisions_;
  std::vector<RobotCommand> commands_;
  RouteScratch route_scratch_;
  bool exploration_complete_ = false;
};

}  // namespace dc
