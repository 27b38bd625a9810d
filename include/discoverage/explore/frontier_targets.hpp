#pragma once
// The frontier cells of one robot as a strategy weighs them: geodesic distance, star-transformed
// point and first-segment heading of each, and the decision that steers toward one of them. For
// strategies written outside C++ (the Python module) and for inspecting a step; the built-in
// MinDist steers with steerToward().

#include <span>
#include <vector>

#include "discoverage/core/direction_field.hpp"
#include "discoverage/core/geodesic.hpp"
#include "discoverage/explore/strategy.hpp"

namespace dc {

/// One reachable frontier cell q of a robot at p, in the robot's geodesic Voronoi cell.
struct FrontierTarget {
  int cell = -1;          ///< cell index q (row-major, row 0 at the bottom)
  double distance = 0.0;  ///< geodesic distance d_g(p, q) [m] (field.distance[q])
  Vec2 transformed;       ///< T_p(q) = p + d_g(p, q) e(p, q) [m] (starTransform)
  /// Direction of the first path segment e(p, q) [rad]; NaN when e(p, q) = (0, 0) (the first
  /// corner's centre is p itself), where steerToward() gives no decision.
  double heading = 0.0;
};

/// The targets of the robot at `position` [m] over `cells` (its frontier cells, e.g.
/// FrontierPartition::of(robot), every one reached by `field`), in the order of `cells`, leaving
/// out the cell the robot stands in (TeamView::isOwnCell). `field` and `directions` were computed
/// from the sources the partition came from. Clears `out` first; no allocation once it has grown.
void frontierTargets(const GridGeometry& geometry, Vec2 position, const GeodesicField& field,
                     const DirectionField& directions, std::span<const int> cells,
                     std::vector<FrontierTarget>& out);
/// The same for robot `robot` of a strategy's view (view.frontiers.of(robot)).
void frontierTargets(const TeamView& view, int robot, std::vector<FrontierTarget>& out);

/// The decision in `mode` that steers from `p` [m] toward the centre of cell `corner`, the first
/// corner of a geodesic path: heading toward it, goal distance to it [m] and stop_at_goal (an
/// integrator robot stops at that corner rather than overshoot it and leave the path). False,
/// `out` untouched, when that centre is p itself or `corner` is -1 (no path).
bool steerToCorner(const GridGeometry& geometry, Vec2 p, int corner, RobotMode mode, Decision& out);

/// The exploring decision that sends robot `robot` toward frontier cell `q` (reached by the
/// view's field): heading along e(p, q), goal distance to the centre of the path's first corner
/// [m] and stop_at_goal (an integrator robot stops at that corner rather than overshoot it), as
/// MinDist decides for its nearest cell. False, `out` untouched, when e(p, q) = (0, 0).
bool steerToward(const TeamView& view, int robot, int q, Decision& out);

}  // namespace dc
