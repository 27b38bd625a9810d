#pragma once
// First-segment directions of geodesic paths and the star-shaped transformation of the paper
// (Sec. IV-A, Definition 3): T_p(q) = p + d_g(p, q) * e(p, q), where e(p, q) is the unit vector along
// the first segment of the geodesic path from p to q.
//
// For every reached cell q the direction field stores the first corner c of the taut path from q's
// owner source p (see geodesic.hpp) to q, so that e(p, q) = unit(centre(c) - p):
//  * q visible from p (segmentClear(blocking, p, centre(q))): c = q.
//  * otherwise c = first corner of parent(q). The shortest-path tree path leaves p's visibility
//    region across a shadow edge, which is a ray from p through an obstacle corner; the last visible
//    cell on the tree path lies next to that ray, so its direction from p matches the direction of
//    the true first corner up to the discretisation, about res / |c - p| [rad]. In AnyAngle mode the
//    parent is the pivot of the any-angle path, so c is the first pivot after the source: a true
//    corner cell.
//
// Visibility is decided per source with an exact sweep over slope intervals (8 octants from the
// continuous source point against the closed obstacle squares), O(cells swept) in total; cells whose
// ray is within 1e-9 (slope) of a shadow edge or of the diagonal, and the source's own cell, are
// decided by segmentClear instead, so the result equals segmentClear exactly (tested) except for
// the ownership pruning described at DirectionOptions.

#include <cstdint>
#include <span>
#include <vector>

#include "discoverage/core/geodesic.hpp"
#include "discoverage/core/grid.hpp"

namespace dc {

/// For every cell q reached by a GeodesicField: the first corner of the taut geodesic path from
/// q's owner source p to q.
struct DirectionField {
  /// Cell index c: e(p, q) = unit(centre(c) - p); -1 where unreachable. c == q when q is visible
  /// from p (and for seed cells, which are adjacent to p).
  Grid<std::int32_t> first_corner;
  /// 1 where the reached cell is visible from its owner source (the sweep's result), else 0.
  Grid<std::uint8_t> visible;
  /// The cells holding values, which the next call clears one by one: the reached cells of the
  /// field this was computed from (its `order`) when they are under a quarter of the grid, else
  /// empty, with `many_reached` set (the next call clears the grids by fills).
  std::vector<int> reached;
  bool many_reached = false;  ///< the last field reached a quarter of the grid or more
};

/// Bytes of heap storage a direction field holds (capacities).
std::size_t memoryBytes(const DirectionField& field);
/// What memoryBytes() of a direction field computed on `geometry` comes to [bytes]: its two
/// grids and its list of reached cells, which reserves room for a quarter of the grid.
std::size_t estimateDirectionFieldBytes(const GridGeometry& geometry);

/// Tuning of computeDirectionField.
struct DirectionOptions {
  /// A source's visibility sweep stops following a wedge of rays after this many consecutive
  /// columns without a cell that source owns. Octile Voronoi regions are star-shaped with respect to
  /// their source in open space (the octile metric is a norm), so the pruning loses nothing there;
  /// near obstacles a cell of source i hidden from it by a strip of cells owned by another source
  /// wider than the margin is reported not visible (it then takes its parent's first corner, a
  /// nearby direction). Use a huge value to sweep every visible cell.
  int ownership_margin = 3;
};

/// Reusable buffers for computeDirectionField (opaque): keep one per thread and pass it to every
/// call; no allocation once they have grown to the largest grid used.
class DirectionScratch {
 public:
  /// Whether the last call swept the octants whose columns run across rows on transposed grids
  /// (large grids), for tests.
  bool sweptTransposed() const { return buffers_.swept_transposed; }
  /// Bytes of heap storage the buffers hold now (capacities).
  std::size_t memoryBytes() const;
  /// What memoryBytes() comes to on `geometry` [bytes]: the transposed codes and visibility of
  /// grids over 2^16 cells, plus parent chains of up to 4 (width + height) cells.
  static std::size_t estimateMemoryBytes(const GridGeometry& geometry);

 private:
  friend struct DirectionScratchAccess;  // src/core/direction_field.cpp
  struct Buffers {
    struct Interval {
      double lo;       // lowest visible slope (open end)
      double hi;       // highest visible slope (open end)
      int last_owned;  // last column that held a cell owned by the swept source
    };
    std::vector<Interval> current;
    std::vector<Interval> next;
    std::vector<std::int32_t> chain;  // parent chain being resolved to its first corner
    // Transposed blocking and ownership codes and visibility, for the sweep's octants whose
    // columns run across rows, on large grids.
    Grid<std::uint8_t> codes_t;
    Grid<std::uint8_t> visible_t;
    bool swept_transposed = false;  // in the last call
  };
  Buffers buffers_;
};

/// Computes first corners for every cell reached by `field` (computed on the same geometry from the
/// same `sources` [m]). `blocking` is the line-of-sight mask (1 = blocks; normally the inverse of
/// the traversable mask given to computeGeodesicField; reached cells must not block). `out` must be
/// default-constructed or the result of an earlier call.
///
/// Cost: O(cells swept) plus the segmentClear fallbacks at exact shadow-edge ties, plus resolving
/// first corners: when the field reaches under a quarter of the grid (a bounded search, or an early
/// exploration) or the grid has at most 2^16 cells, they are resolved in the field's settle order,
/// which lists parents before children, O(cells reached now and before); also when the sweep
/// examined under three quarters of the reached cells (so at least a quarter are hidden);
/// otherwise by one sequential pass over the grid for the visible cells, then by parent chains for
/// the hidden ones (each cell once). All give the same result. A bounded field
/// (GeodesicField::complete false) works like any other: cells beyond its reach count as owned by
/// no source, also for the ownership pruning. No heap allocation once `out` and `scratch` have
/// grown.
void computeDirectionField(const Grid<std::uint8_t>& blocking, const GridGeometry& geometry,
                           std::span<const Vec2> sources, const GeodesicField& field,
                           DirectionField& out, DirectionScratch& scratch,
                           const DirectionOptions& options = {});

/// First corner of one cell q, as computeDirectionField would give it, without computing the
/// direction field: walking q's parent chain toward the source, the first cell visible from p [m]
/// (segmentClear on `blocking`, from p in grid units to the cell's centre) or seeded from p. For a
/// `field` of the one source p (on a field of several sources the direction field's ownership
/// pruning can differ; see DirectionOptions). -1 when q is unreached. Cost: one segmentClear per
/// cell walked, each O(cells the segment crosses): for a few cells far cheaper than the field.
int firstCornerOf(const Grid<std::uint8_t>& blocking, const GridGeometry& geometry, Vec2 p,
                  const GeodesicField& field, int q_index);

/// Unit vector [-] from p [m] toward the centre of cell `corner`; (0, 0) when that centre is p.
Vec2 directionToCorner(const GridGeometry& geometry, Vec2 p, int corner);

/// e(p, q): unit vector [-] from p [m] toward the centre of q's first corner (toward q when q is
/// visible); (0, 0) when that centre coincides with p, or when q is unreachable.
Vec2 firstSegmentDirection(const GridGeometry& geometry, Vec2 p, const DirectionField& directions,
                           int q_index);

/// Star-shaped transformation (paper Def. 3): T_p(q) = p + d_g(p, q) * e(p, q) [m], where p [m] is
/// q's owner source and d_g = field.distance[q].
/// When q is its own first corner (visible from p) this returns centre(q) exactly, in both modes:
/// the paper's property that visible points are unchanged (in Octile mode d_g of a visible cell
/// overestimates |centre(q) - p| by up to 8.3 %, which is not applied). For hidden q,
/// |T_p(q) - p| = d_g(p, q). Contract (asserted): q is reached.
Vec2 starTransform(const GridGeometry& geometry, Vec2 p, const GeodesicField& field,
                   const DirectionField& directions, int q_index);

}  // namespace dc
