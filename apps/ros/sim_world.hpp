#pragma once
// The project's simulated world for discoverage_sim_node, behind a C++17-clean interface like
// explore_adapter.hpp: a ground-truth map from a map file, robots that move by commanded unicycle
// velocities (collision-safe, dc::moveSafely) and the team's shared belief built by the engine's
// sensor model (dc::sense). No decisions are made here: a separate explore node decides. Frames
// and units: docs/conventions.md (map frame, metres, radians; the belief in ROS int8 values).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "explore_adapter.hpp"  // GridInfo, Pose2D

namespace dc_ros {

struct WorldConfig {
  std::string map_path;        ///< a map file discoverage reads (.txt, .yaml + image, .pgm, .png)
  std::vector<Pose2D> starts;  ///< [m, m, rad], one per robot, each on a free cell
  double sensor_range = 2.0;   ///< [m] > 0
  /// Robots move only through cells the team knows to be free (plus the cells they stand on), as
  /// the robots of `discoverage run` do (dc::Simulation moves on the planner's blocking mask);
  /// false: through everything the truth leaves free.
  bool known_space_motion = false;
};

/// One robot's motion for one step: turn in place by `turn` [rad], then drive `forward` [m].
struct Motion {
  double forward = 0.0;
  double turn = 0.0;
};

/// What one step toward a navigation goal did (the sim node's move_base stand-in).
enum class GoalProgress : std::uint8_t { Moving, Arrived, Unreachable };

/// A changed window of the belief, row-major from (x0, y0) (map_msgs/OccupancyGridUpdate).
struct BeliefWindow {
  int x0 = 0, y0 = 0, width = 0, height = 0;
  std::vector<std::int8_t> cells;
};

class SimWorld {
 public:
  /// Null with `error` set when the map cannot be read or a start is not on a free cell.
  static std::unique_ptr<SimWorld> make(const WorldConfig& config, std::string& error);
  ~SimWorld();
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  GridInfo grid() const;
  /// The team's belief, -1 unknown, 0 free, 100 obstacle, row-major from cell (0, 0).
  const std::vector<std::int8_t>& belief() const;
  int robotCount() const;
  Pose2D pose(int robot) const;
  /// Turns robot `robot` by `turn` [rad], then drives it `forward` [m] along its new heading as
  /// far as the truth allows (it never enters an obstacle); returns false when the move was cut.
  bool move(int robot, double forward, double turn);
  /// One step of the whole team, motions[i] for robot i (size robotCount()): every robot moves
  /// on the same mask, taken before anyone moved (known_space_motion: the belief's traversable
  /// cells plus every robot's cell, as in one iteration of dc::Simulation). Returns how many
  /// moves were cut.
  int moveAll(const std::vector<Motion>& motions);
  /// Moves robot `robot` one step of at most `speed` [m] along the geodesic path through known
  /// free space to (x, y) [m] (dc::routeLeg on the belief's traversable cells plus every robot's
  /// cell), heading along the path; Arrived (without moving) within `tolerance` [m], Unreachable
  /// (without moving) when no known free path leads there.
  GoalProgress stepToward(int robot, double x, double y, double speed, double tolerance);
  /// Every robot senses; the window of the belief that changed (empty: width 0).
  BeliefWindow sense();
  /// Known free cells reachable from the starts / all free cells reachable from them.
  double exploredFraction() const;

 private:
  struct Impl;
  explicit SimWorld(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace dc_ros
