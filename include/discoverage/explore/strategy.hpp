#pragma once
// The one small interface behind which every exploration strategy sits.
//
// Each iteration the simulator computes the shared fields (geodesic distances and Voronoi
// partition from all robot positions, first-segment directions, frontier cells per robot) and asks
// the strategy for one Decision per robot. Strategies are pure functions of that view plus their
// own tunables: no I/O, no randomness, no hidden ground truth (they only see the belief map).

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "discoverage/core/enum_names.hpp"
#include "discoverage/core/belief_map.hpp"
#include "discoverage/core/direction_field.hpp"
#include "discoverage/core/frontier_partition.hpp"
#include "discoverage/core/geodesic.hpp"

namespace dc {

/// Optional timing of parts of Strategy::decide() [s], accumulated (+=) by the strategies that have
/// such parts when TeamView::times is set (a profiler); the caller zeroes it.
struct DecideTimes {
  double objective_s = 0.0;  ///< building the objective (DisCoverage: star transform + weights)
  double fallback_s = 0.0;   ///< the coverage fallback (include/discoverage/explore/coverage_fallback.hpp)
};

/// What every strategy may look at in one iteration. All references stay valid for the call.
struct TeamView {
  const GridGeometry& geometry;
  const BeliefMap& belief;
  /// The mask the fields were computed on (1 = traversable): the belief's known traversable cells
  /// plus every robot's own cell. Strategies that compute further geodesic fields use this one.
  const Grid<std::uint8_t>& traversable;
  const Grid<std::uint8_t>& blocking;  ///< its inverse (1 = blocks), the line-of-sight mask
  const GeodesicField& field;          ///< multi-source field from all robot positions
  const DirectionField& directions;    ///< first path segments of `field`
  const FrontierPartition& frontiers;  ///< reachable frontier cells of each robot's Voronoi cell
  std::span<const Vec2> positions;     ///< robot positions [m]
  std::span<const double> headings;    ///< previous commanded headings [rad]
  double speed = 0.0;                  ///< nominal travel per iteration v [m/iteration]
  double sensor_range = 0.0;           ///< sensing radius r [m] of every robot (> 0 in a run)
  DecideTimes* times = nullptr;        ///< optional timing; null = no clock is read

  int robotCount() const { return static_cast<int>(positions.size()); }
  /// True when frontier cell q is the cell robot i stands in. Strategies leave such cells out as
  /// targets: sensing from inside the cell has already revealed what it can, and steering toward
  /// the robot's own cell centre only makes it circle that point.
  bool isOwnCell(int robot, int q) const {
    return geometry.index(geometry.cellAt(positions[static_cast<std::size_t>(robot)])) == q;
  }
};

enum class RobotMode : std::uint8_t {
  Explore,  ///< heading toward frontiers
  /// No frontier in its cell ("unemployed"): the geodesic Voronoi coverage fallback, or on the
  /// way to another robot's frontier (include/discoverage/explore/frontier_seek.hpp).
  Cover,
  Idle,     ///< nothing to do: at its coverage centroid, or nothing reachable
};
inline constexpr EnumNames<RobotMode, 3> kRobotModeNames{
    {{{RobotMode::Explore, "explore"}, {RobotMode::Cover, "cover"}, {RobotMode::Idle, "idle"}}}};
inline std::string_view toString(RobotMode m) { return kRobotModeNames.name(m); }
inline std::optional<RobotMode> parseRobotMode(std::string_view text) {
  return kRobotModeNames.parse(text);
}

/// One robot's command for this iteration.
struct Decision {
  RobotMode mode = RobotMode::Idle;
  double heading = 0.0;        ///< desired direction of travel [rad], world frame
  /// Distance [m] to the intermediate goal point along `heading`. The integrator moves the full
  /// speed v when exploring (stopping at the goal point instead when the full step is blocked and
  /// the goal is nearer, see include/discoverage/sim/motion.hpp) and min(v, goal_distance) when
  /// covering; the unicycle always drives min(v, gain * goal_distance), so an exploring decision
  /// must set it (> 0) or a unicycle robot stands still. 0 means stay.
  double goal_distance = 0.0;
  /// The goal point is a place to reach, not a direction: the integrator moves min(v,
  /// goal_distance) also when exploring. Set by the strategies that steer along a geodesic path
  /// (MinDist, coordinated: the goal is the path's first corner, and stepping past it leaves the
  /// path) and by TeamPlanner's oscillation recovery (include/discoverage/control/team_planner.hpp).
  bool stop_at_goal = false;
};

/// The intermediate goal point [m] of a decision taken at `position` [m]: `goal_distance` along
/// `heading` (the position itself for a zero distance).
inline Vec2 goalPoint(Vec2 position, const Decision& decision) {
  return position + decision.goal_distance * unitVector(decision.heading);
}

/// A named tunable of a strategy, declared once so that the command line, scenario files and
/// summaries can list, validate and echo it.
struct ParameterSpec {
  std::string_view name;
  double default_value;
  double min_value;
  double max_value;
  std::string_view unit;  ///< e.g. "rad", "m", "-" (dimensionless), "bool"
  std::string_view doc;
  /// A word that stands for 0 where 0 selects an automatic value ("auto" for DisCoverage's
  /// adaptive sigma): files and flags accept it, listings show it. Empty when 0 is just 0.
  std::string_view zero_word = {};
};

/// Values of a strategy's tunables, in the order of its ParameterSpec list.
using ParameterValues = std::vector<double>;

/// How much of the shared geodesic field a strategy reads (bounded computation, see GeodesicStop in
/// include/discoverage/core/geodesic.hpp).
struct FieldDemand {
  /// 0: the complete field. Otherwise the simulator may end the search once, for every robot i,
  /// its nearest frontier cell (not the cell it stands in) at distance d_i and every cell within
  /// factor * d_i + margin + margin_ranges * r (r the sensing radius, TeamView::sensor_range) are
  /// settled; cells beyond are then unreached (no owner) in the view.
  double factor = 0.0;         ///< [-], 0 or >= 1
  double margin = 0.0;         ///< [m], >= 0
  double margin_ranges = 0.0;  ///< [sensing radii], >= 0

  /// The whole margin [m] for sensing radius `sensor_range` [m]: margin + margin_ranges * r.
  double marginFor(double sensor_range) const { return margin + margin_ranges * sensor_range; }
};

class Strategy {
 public:
  virtual ~Strategy() = default;
  /// The part of the shared field decide() reads; by default all of it. A strategy asking for less
  /// must decide as it would on the complete field, exactly or within a tolerance it documents.
  /// Whenever some robot is not exploring (coverage fallback, idle) after a decision on a bounded
  /// field, or boundedFieldSufficed() is false, the simulator recomputes the complete field and
  /// asks again. `robot_count` is the number of robots (field sources) the field is computed for:
  /// the whole team, or under limited communication the robots a robot's own planner knows of.
  virtual FieldDemand fieldDemand(const GridGeometry& geometry, int robot_count) const {
    (void)geometry;
    (void)robot_count;
    return {};
  }
  /// Asked after decide() on a bounded field (TeamView::field.complete false): false when that
  /// field did not decide some robot as the complete one would, and the decisions of that call
  /// are then unspecified. The simulator then recomputes the complete field and asks again. A
  /// strategy whose FieldDemand always suffices keeps the default.
  virtual bool boundedFieldSufficed() const { return true; }
  /// Registry name, e.g. "discoverage".
  virtual std::string_view name() const = 0;
  /// The tunables this strategy declares, in a fixed order (empty: none). The simulation reports
  /// them with parameterValues() in summary.json, so a run names what really decided it.
  virtual std::span<const ParameterSpec> parameters() const { return {}; }
  /// The values this object uses, in the order of parameters() (same size).
  virtual ParameterValues parameterValues() const { return {}; }
  /// Fills decisions[i] for every robot i (decisions.size() == view.robotCount()).
  virtual void decide(const TeamView& view, std::span<Decision> decisions) = 0;
  /// Bytes of heap storage held for decide() beyond the shared view (grids and fields of its
  /// own); by default 0, for strategies whose buffers grow only with the team and frontier size.
  virtual std::size_t memoryBytes() const { return 0; }
  /// What memoryBytes() comes to for `robot_count` robots on `geometry` with distances in `mode`,
  /// before any decide() [bytes]; a strategy with per-cell buffers of its own must override both.
  virtual std::size_t estimateMemoryBytes(const GridGeometry& geometry, int robot_count,
                                          DistanceMode mode) const {
    (void)geometry;
    (void)robot_count;
    (void)mode;
    return 0;
  }
};

}  // namespace dc
