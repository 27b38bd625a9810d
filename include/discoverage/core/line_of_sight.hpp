#pragma once
// Grid line of sight, shared by the sensor and the geodesic direction field.
//
// Definition (conservative and symmetric): point b is visible from point a when the closed
// segment [a, b] does not touch the CLOSED square of any blocking cell other than the cells that
// contain a and b themselves. Touching counts, so a segment passing exactly through a grid vertex
// between two diagonal blocking cells is blocked (no squeezing through diagonal gaps), and a
// segment running exactly along the edge of a blocking cell is blocked. The test depends only on
// the segment, never on its direction, hence visible(a, b) == visible(b, a).
// The segment must stay inside the grid: a segment leaving the grid is blocked.

#include <cstdint>

#include "discoverage/core/grid.hpp"

namespace dc {

/// True when the segment from a to b, both in grid units (see GridGeometry::toGridUnits), touches
/// no cell with blocking[cell] != 0 other than the cells containing a and b.
/// Cost: O(number of cells the segment crosses).
bool segmentClear(const Grid<std::uint8_t>& blocking, Vec2 a, Vec2 b);

/// Same test from world points [m].
inline bool segmentClear(const Grid<std::uint8_t>& blocking, const GridGeometry& geometry,
                         Vec2 a_world, Vec2 b_world) {
  return segmentClear(blocking, geometry.toGridUnits(a_world), geometry.toGridUnits(b_world));
}

}  // namespace dc
