#include "discoverage/control/route.hpp"

#include <cassert>

#include "discoverage/core/line_of_sight.hpp"

namespace dc {

std::optional<RouteLeg> routeLeg(const Grid<std::uint8_t>& traversable,
                                 const Grid<std::uint8_t>& blocking, const GridGeometry& geometry,
                                 Vec2 from, Vec2 to, DistanceMode mode, RouteScratch& scratch) {
  assert(geometry.contains(geometry.cellAt(from)) &&
         traversable[geometry.index(geometry.cellAt(from))] != 0);
  const Vec2 u = geometry.toGridUnits(to);
  if (!(u.x >= 0.0 && u.x < geometry.width && u.y >= 0.0 && u.y < geometry.height))
    return std::nullopt;
  const int target = geometry.index(geometry.cellAt(to));
  if (traversable[target] != 0 && segmentClear(blocking, geometry, from, to)) {
    const double d = distance(from, to);
    return RouteLeg{d > 0.0 ? angleOf(to - from) : 0.0, d, d};
  }
  const Vec2 sources[] = {from};
  computeGeodesicField(traversable, geometry, sources, mode, scratch.field, scratch.geodesic);
  if (scratch.field.owner[target] < 0) return std::nullopt;
  computeDirectionField(blocking, geometry, sources, scratch.field, scratch.directions,
                        scratch.direction);
  const int corner = scratch.directions.first_corner[target];
  const Vec2 c = geometry.cellCentre(corner >= 0 ? corner : target);
  const Vec2 e = firstSegmentDirection(geometry, from, scratch.directions, target);
  // e is (0, 0) only when the corner's centre is `from` itself: head for the place then.
  const double heading = e.x != 0.0 || e.y != 0.0 ? angleOf(e) : angleOf(to - from);
  return RouteLeg{heading, distance(from, c), static_cast<double>(scratch.field.distance[target])};
}

}  // namespace dc
