#include "discoverage/explore/frontier_targets.hpp"

#include <cassert>
#include <limits>

namespace dc {

void frontierTargets(const GridGeometry& geometry, Vec2 position, const GeodesicField& field,
                     const DirectionField& directions, std::span<const int> cells,
                     std::vector<FrontierTarget>& out) {
  out.clear();
  const Cell own = geometry.cellAt(position);
  const int own_index = geometry.contains(own) ? geometry.index(own) : -1;
  for (const int q : cells) {
    if (q == own_index) continue;  // as TeamView::isOwnCell: no strategy targets its own cell
    assert(field.owner[q] >= 0);
    const Vec2 e = firstSegmentDirection(geometry, position, directions, q);
    const double heading =
        squaredNorm(e) == 0.0 ? std::numeric_limits<double>::quiet_NaN() : angleOf(e);
    out.push_back({q, static_cast<double>(field.distance[q]),
                   starTransform(geometry, position, field, directions, q), heading});
  }
}

void frontierTargets(const TeamView& view, int robot, std::vector<FrontierTarget>& out) {
  frontierTargets(view.geometry, view.positions[static_cast<std::size_t>(robot)], view.field,
                  view.directions, view.frontiers.of(robot), out);
}

bool steerToCorner(const GridGeometry& geometry, Vec2 p, int corner, RobotMode mode,
                   Decision& out) {
  if (corner < 0) return false;
  const Vec2 e = directionToCorner(geometry, p, corner);
  if (squaredNorm(e) == 0.0) return false;
  // The first corner is a place to reach: stepping past it leaves the path (stop_at_goal).
  out = {mode, angleOf(e), distance(p, geometry.cellCentre(corner)), true};
  return true;
}

bool steerToward(const TeamView& view, int robot, int q, Decision& out) {
  return steerToCorner(view.geometry, view.positions[static_cast<std::size_t>(robot)],
                       view.directions.first_corner[q], RobotMode::Explore, out);
}

}  // namespace dc
