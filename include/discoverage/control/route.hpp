#pragma once
// The first leg of the geodesic path from a robot to a place that is not a frontier — back to its
// start, or to a navigation goal — along the same taut geodesic paths the strategies steer by
// (core/geodesic.hpp, core/direction_field.hpp). Units: metres, radians (docs/conventions.md).

#include <cstdint>
#include <optional>

#include "discoverage/core/direction_field.hpp"
#include "discoverage/core/geodesic.hpp"
#include "discoverage/core/grid.hpp"

namespace dc {

/// Where the geodesic path from a robot to a place goes first.
struct RouteLeg {
  double heading = 0.0;  ///< [rad] direction of the path's first segment
  double leg = 0.0;      ///< [m] length of that segment: to the first corner, or to the place
  double length = 0.0;   ///< [m] length of the whole path (geodesic distance)
};

/// Reusable buffers of routeLeg(): keep one per caller; no allocation once they have grown to the
/// largest grid used.
struct RouteScratch {
  GeodesicField field;
  GeodesicScratch geodesic;
  DirectionField directions;
  DirectionScratch direction;
};

/// The first leg of the geodesic path from `from` [m] to `to` [m] through the cells with
/// traversable != 0 (`blocking`, its inverse, is the line-of-sight mask; TeamPlanner keeps both).
/// When the straight segment is clear and `to` lies on a traversable cell, the leg is that segment
/// (leg == length, 0 when the points coincide, heading then 0). Otherwise the path runs through
/// the geodesic field from `from`: heading toward the first corner of the taut path to the cell of
/// `to` (DirectionField), leg to that corner's centre, length = the field's distance to that cell
/// [m]. nullopt when `to` lies off the grid or on a cell not reachable from `from`.
/// `from` must lie on a traversable cell (asserted). Cost: O(1 + cells the segment crosses) when
/// clear, else one single-source geodesic field and direction field over the grid.
std::optional<RouteLeg> routeLeg(const Grid<std::uint8_t>& traversable,
                                 const Grid<std::uint8_t>& blocking, const GridGeometry& geometry,
                                 Vec2 from, Vec2 to, DistanceMode mode, RouteScratch& scratch);

}  // namespace dc
