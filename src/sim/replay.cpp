#include "discoverage/sim/replay.hpp"

#include <algorithm>
#include <cassert>

#include "discoverage/core/sensor.hpp"

namespace dc {

BeliefMap replayBelief(const TruthMap& truth, double sensor_range, double robot_radius,
                       std::span<const RobotState> trajectory, int robot_count, int last_iteration) {
  assert(robot_count > 0 && trajectory.size() % static_cast<std::size_t>(robot_count) == 0);
  const std::size_t n = static_cast<std::size_t>(robot_count);
  const std::size_t iterations = trajectory.size() / n;
  const std::size_t end = last_iteration < 0 ? iterations
                                             : std::min(iterations, static_cast<std::size_t>(last_iteration) + 1);
  BeliefMap belief(truth.geometry, robot_radius);
  SensorScratch scratch;
  for (std::size_t k = 0; k < end * n; ++k) {
    sense(truth, truth.cells, trajectory[k].position, sensor_range, belief, scratch);
    // The change report is not needed; clearing keeps its memory bounded.
    belief.clearChanges();
  }
  return belief;
}

ReplayedState replayState(const TruthMap& truth, const SimConfig& config,
                          std::span<const RobotState> trajectory, int robot_count, int iteration) {
  assert(robot_count > 0 && !trajectory.empty());
  const int iterations = static_cast<int>(trajectory.size() / static_cast<std::size_t>(robot_count));
  ReplayedState s;
  s.iteration = iteration < 0 || iteration >= iterations ? iterations - 1 : iteration;
  s.belief = replayBelief(truth, config.sensor_range, config.robot_radius, trajectory, robot_count, s.iteration);
  s.speed = config.speed;
  s.sensor_range = config.sensor_range;
  for (int r = 0; r < robot_count; ++r) {
    const RobotState& st = trajectory[static_cast<std::size_t>(s.iteration) * robot_count + r];
    s.positions.push_back(st.position);
    s.headings.push_back(st.heading);
  }
  const GridGeometry& geo = truth.geometry;
  Grid<std::uint8_t>& traversable = s.traversable;
  traversable = s.belief.traversable();
  // Same rule as Simulation: a robot's own cell is always usable as a source.
  for (Vec2 p : s.positions) traversable.at(geo.cellAt(p)) = 1;
  Grid<std::uint8_t>& blocking = s.blocking;
  blocking.reset(geo.width, geo.height);
  for (int i = 0; i < blocking.size(); ++i) blocking[i] = traversable[i] ? 0 : 1;
  GeodesicScratch geodesic_scratch;
  computeGeodesicField(traversable, geo, s.positions, config.distance_mode, s.field, geodesic_scratch);
  DirectionScratch direction_scratch;
  computeDirectionField(blocking, geo, s.positions, s.field, s.directions, direction_scratch);
  partitionFrontiers(s.belief.frontierCells(), s.field.owner, robot_count, s.frontiers);
  return s;
}

std::unique_ptr<TeamKnowledge> replayKnowledge(const TruthMap& truth, const SimConfig& config,
                                               std::span<const RobotState> trajectory, int robot_count,
                                               int iteration) {
  assert(config.comm.model == CommModel::Limited);
  assert(robot_count > 0 && !trajectory.empty() && trajectory.size() % static_cast<std::size_t>(robot_count) == 0);
  const auto n = static_cast<std::size_t>(robot_count);
  const int iterations = static_cast<int>(trajectory.size() / n);
  const int last = iteration < 0 || iteration >= iterations ? iterations - 1 : iteration;
  // The settings Simulation gives its planner: they fix forgetAfter().
  auto knowledge = std::make_unique<TeamKnowledge>(truth.geometry, config.robot_radius, config.comm, robot_count,
                                                   config.seed, plannerSettings(config));
  SensorScratch scratch;
  for (int k = 0; k <= last; ++k)
    knowledge->exchange(truth, truth.cells, trajectory.subspan(static_cast<std::size_t>(k) * n, n), config.sensor_range,
                        k, scratch);
  return knowledge;
}

}  // namespace dc
