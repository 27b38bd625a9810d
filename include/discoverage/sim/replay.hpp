#pragma once
// Rebuilding a run's state from its recorded trajectory: sensing is deterministic and knowledge
// is monotone (the first observation of a cell wins, and every observation of a cell agrees with
// the truth), so sensing again at every recorded position reproduces the belief map exactly,
// whatever the order; the shared fields then follow from the positions as in Simulation.

#include <memory>
#include <span>
#include <vector>

#include "discoverage/core/belief_map.hpp"
#include "discoverage/core/cell_state.hpp"
#include "discoverage/core/direction_field.hpp"
#include "discoverage/core/frontier_partition.hpp"
#include "discoverage/core/geodesic.hpp"
#include "discoverage/explore/strategy.hpp"
#include "discoverage/sim/config.hpp"
#include "discoverage/sim/motion.hpp"
#include "discoverage/sim/team_knowledge.hpp"

namespace dc {

/// The team's belief after iteration `last_iteration` (-1 = the last recorded one), rebuilt by
/// sensing with `sensor_range` [m] from every recorded position up to it, with obstacle inflation
/// `robot_radius` [m] as in the run. `trajectory` in Simulation::trajectory() layout
/// (robot r at iteration k is [k * robot_count + r]); contract: size a multiple of robot_count > 0.
BeliefMap replayBelief(const TruthMap& truth, double sensor_range, double robot_radius,
                       std::span<const RobotState> trajectory, int robot_count, int last_iteration = -1);

/// The state a strategy saw at one recorded iteration: the replayed belief and the fields
/// Simulation computes from the robots' positions (over the belief's traversable cells plus each
/// robot's own cell).
struct ReplayedState {
  int iteration = 0;
  BeliefMap belief;
  Grid<std::uint8_t> traversable;  ///< what the fields were computed on (belief + robot cells)
  Grid<std::uint8_t> blocking;     ///< its inverse, the line-of-sight mask
  GeodesicField field;
  DirectionField directions;
  FrontierPartition frontiers;
  std::vector<Vec2> positions;   ///< [m]
  std::vector<double> headings;  ///< [rad]
  double speed = 0.0;            ///< [m/iteration]
  double sensor_range = 0.0;     ///< [m]

  /// The view a strategy gets of this state (references into *this).
  TeamView view() const {
    return TeamView{belief.geometry(), belief, traversable, blocking, field, directions, frontiers,
                    positions, headings, speed, sensor_range};
  }
};

/// Replays `trajectory` up to `iteration` (-1 or past the end = the last recorded one) with the
/// sensing, inflation and geodesic mode of `config`. Positions must lie on free truth cells, as
/// they do in any recorded run (asserted by the field computation).
ReplayedState replayState(const TruthMap& truth, const SimConfig& config,
                          std::span<const RobotState> trajectory, int robot_count, int iteration = -1);

/// Under CommModel::Limited, what every robot knew after iteration `iteration` (-1 or past the
/// end = the last recorded one): each robot's own map, what it last heard of the others and the
/// links of that iteration, as TeamKnowledge held them in the run. Links, deliveries, losses and
/// sensing depend only on the recorded poses, the truth and the seed, not on the decisions, so
/// calling TeamKnowledge::exchange with the recorded poses of every iteration up to `iteration`
/// reproduces them exactly (the planners are left unused). `config` as recorded (its comm model
/// must be Limited, asserted); `trajectory` as for replayState. Cost: the run's exchanges, without
/// its planning.
std::unique_ptr<TeamKnowledge> replayKnowledge(const TruthMap& truth, const SimConfig& config,
                                               std::span<const RobotState> trajectory, int robot_count,
                                               int iteration = -1);

}  // namespace dc
