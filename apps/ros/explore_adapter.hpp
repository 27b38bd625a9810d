#pragma once
// The ROS node's window on the engine: a C++17-clean interface with standard types only.
//
// ROS 1 message headers do not compile as C++20 and the engine is C++20, so the node
// (discoverage_explore_node, C++17) never includes an engine header. It hands this adapter the
// numbers of its messages (an int8 occupancy grid with resolution and origin, poses from tf) and
// gets every robot's command back; the adapter (explore_adapter.cpp, C++20) forwards to
// dc::Controller (include/discoverage/control/controller.hpp), nothing more.
//
// Frames and units as in docs/conventions.md: the map frame of the grid (x right, y up, cell
// (0, 0) at the lower left, rows from the bottom = nav_msgs/OccupancyGrid order), metres,
// radians. One decide() call is one iteration of the paper's loop: speeds are per iteration here;
// the node converts them from per second with its planner period.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace dc_ros {

/// Everything the engine needs to decide; mirrors dc::ControllerConfig.
struct AdapterConfig {
  std::string strategy = "discoverage";  ///< registry name (discoverage, mindist, coordinated, ...)
  std::vector<std::pair<std::string, double>> strategy_parameters;  ///< name, value overrides
  double sensor_range = 2.0;  ///< r [m] > 0: the range the strategy assumes the robots sense
  double speed = 0.1;         ///< v [m/iteration] > 0
  double robot_radius = 0.0;  ///< [m] >= 0: known obstacles are inflated by it
  bool any_angle = false;     ///< any-angle geodesic distances instead of octile ones
  bool unicycle = true;       ///< fill the bang-bang unicycle command (else the integrator step)
  double turn_rate = 0.5;     ///< [rad/iteration] > 0, bang-bang maximum turn
  double heading_tolerance = 0.2;  ///< [rad] >= 0, drive only when the heading error is below
  double gain = 0.5;               ///< [1/iteration] > 0, speed = min(v, gain * goal distance)
  int free_max = 19;               ///< [%] occupancy <= this is free
  int occupied_min = 65;           ///< [%] occupancy >= this is an obstacle; between: unknown
  double blacklist_radius = 0.5;   ///< [m] > 0, unknown cells this near a blacklisted point
  /// [m] >= 0: frontier clusters (8-connected) of fewer than this / resolution cells are ignored
  /// (explore_lite's min_frontier_size); 0 keeps all.
  double min_frontier_size = 0.0;
};

/// The metadata of a nav_msgs/OccupancyGrid (its origin must be unrotated).
struct GridInfo {
  int width = 0;            ///< cells
  int height = 0;           ///< cells
  double resolution = 0.0;  ///< [m/cell]
  double origin_x = 0.0;    ///< [m] world position of the lower-left corner of cell (0, 0)
  double origin_y = 0.0;    ///< [m]
};

/// A robot pose in the map frame.
struct Pose2D {
  double x = 0.0;    ///< [m]
  double y = 0.0;    ///< [m]
  double yaw = 0.0;  ///< [rad]
};

enum class Mode : std::uint8_t { Explore, Cover, Idle };
/// "explore", "cover" or "idle".
const char* modeName(Mode mode);

/// One robot's command for this iteration (dc::RobotCommand in plain numbers).
struct Command {
  Mode mode = Mode::Idle;
  double heading = 0.0;        ///< desired heading [rad]
  double goal_distance = 0.0;  ///< [m] to the intermediate goal along `heading`
  double goal_x = 0.0;         ///< [m] intermediate goal point (look-ahead goal)
  double goal_y = 0.0;         ///< [m]
  /// [m] the goal pulled back along its ray to the last point reachable in a straight line
  /// through known free space (dc::clearLookAhead): what a navigation stack is sent.
  double clear_goal_x = 0.0;
  double clear_goal_y = 0.0;
  double step = 0.0;     ///< integrator: travel this iteration [m]
  bool turning = false;  ///< unicycle: turn in place by `turn` (else drive `forward`)
  double forward = 0.0;  ///< unicycle: [m/iteration] >= 0
  double turn = 0.0;     ///< unicycle: [rad/iteration]
};

class ExploreAdapter {
 public:
  /// Null with `error` set when the configuration or the strategy is invalid.
  static std::unique_ptr<ExploreAdapter> make(const AdapterConfig& config, std::string& error);
  ~ExploreAdapter();
  ExploreAdapter(const ExploreAdapter&) = delete;
  ExploreAdapter& operator=(const ExploreAdapter&) = delete;

  /// The whole grid (`count` == width * height values, -1 or 0..100). False with `error` set
  /// (the adapter unchanged) when it is malformed.
  bool setMap(const GridInfo& info, const std::int8_t* cells, std::size_t count,
              std::string& error);
  /// A changed window (map_msgs/OccupancyGridUpdate): cells (x0..x0+width-1, y0..y0+height-1),
  /// row-major from (x0, y0).
  bool updateMap(int x0, int y0, int width, int height, const std::int8_t* cells, std::size_t count,
                 std::string& error);
  bool hasMap() const;
  GridInfo grid() const;

  /// One command per pose, same order. False with `error` set when there is no map or a pose is
  /// off the grid.
  bool decide(const std::vector<Pose2D>& poses, std::vector<Command>& commands, std::string& error);
  /// After decide() with the same poses: commands that drive robot i along its geodesic path
  /// through known free space to goals[i] ([m], e.g. its start: return_to_init), Idle within
  /// `arrive_tolerance` [m] of it or when it is unreachable (dc::Controller::commandsToward).
  bool commandsToward(const std::vector<Pose2D>& poses,
                      const std::vector<std::pair<double, double>>& goals, double arrive_tolerance,
                      std::vector<Command>& commands, std::string& error);
  /// True when the last decide() found no reachable, non-blacklisted frontier for any robot
  /// (clusters smaller than min_frontier_size do not count).
  bool explorationComplete() const;

  /// Centres [m] of robot `robot`'s reachable frontier cells of the last decide() (without the
  /// ignored small clusters).
  std::vector<std::pair<double, double>> frontierCells(int robot) const;
  /// Per cell of the grid, row-major from (0, 0): the robot whose geodesic Voronoi cell it lies in
  /// at the last decide(), or -1 (unreachable or not reached by a bounded search).
  std::vector<std::int32_t> owners() const;

  /// Blacklists the region around (x, y) [m]: its unknown cells within blacklist_radius count as
  /// obstacles, so no robot is sent there again (dc::Controller::setBlacklist). False (nothing
  /// changed) for a non-finite point.
  bool addToBlacklist(double x, double y);
  void clearBlacklist();
  std::vector<std::pair<double, double>> blacklist() const;

  /// The strategy and its resolved parameters, as "name (p1 = v1, ...)".
  std::string describeStrategy() const;
  /// Registered strategy names, comma separated.
  static std::string strategyNames();

 private:
  struct Impl;
  explicit ExploreAdapter(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace dc_ros
