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
};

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
