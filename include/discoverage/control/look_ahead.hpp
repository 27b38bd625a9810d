#pragma once
// The look-ahead goal a navigation stack can drive to. A decision's goal point (goalPoint():
// `goal_distance` along the chosen heading) is a direction and a distance scale, not a place: for
// DisCoverage it lies at the adaptive sigma along the heading and may be behind a wall or in
// unknown space, which a navigation stack rejects or aborts. This pulls it back along the same
// ray to the last point a robot can drive to in a straight line through known free space.
// Units: metres (world frame, docs/conventions.md).

#include <cstdint>

#include "discoverage/core/grid.hpp"

namespace dc {

/// The farthest point of the segment from `position` [m] toward `goal` [m] such that the straight
/// segment from `position` to it is clear of `blocking` (line of sight, core/line_of_sight.hpp)
/// and it lies on a non-blocking cell of the grid: `goal` itself when that whole segment is clear,
/// `position` when no part of it is. Pass TeamPlanner::blocking() (everything but known free cells
/// and the robots' own cells, obstacles inflated) to stay in known free space. Found by bisection
/// to 2^-30 of the segment; cost O(30 · cells the segment crosses).
Vec2 clearLookAhead(const Grid<std::uint8_t>& blocking, const GridGeometry& geometry, Vec2 position,
                    Vec2 goal);

}  // namespace dc
