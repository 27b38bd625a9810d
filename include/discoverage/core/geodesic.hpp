#pragma once
// Multi-source geodesic distance fields over an occupancy grid, and the geodesic Voronoi partition
// they induce (paper, Sec. IV-B: V^g_i = {q | d_g(p_i, q) <= d_g(p_j, q) for all j}).
//
// Graph: the traversable cells, 8-connected; an orthogonal step costs res, a diagonal step
// sqrt(2)*res and is allowed only when both orthogonal cells it passes are traversable (no corner
// cutting, docs/conventions.md). Distances are measured between cell centres, except that each
// source is a continuous point: the cell containing it and its traversable neighbours are seeded
// with the true Euclidean distance from the source point to their centres.
//
// Accuracy against the true (continuous, Euclidean) geodesic distance between the source point
// and a cell centre, measured by tests/core/geodesic_test.cpp (ModeErrorsAgainstAnalyticDistances)
// on 60x60 cells at res 0.1 m, an empty room and an L-shaped room (one reflex corner):
//  * Octile:   never below the truth; at most sqrt(4 - 2 sqrt 2) = 1.0824 times it plus a constant
//              from the Euclidean seed hop (observed <= 0.07 res). Observed max relative error:
//              +11.4 % next to the source, +8.1 % (room) / +8.2 % (L) beyond 2 m.
//  * AnyAngle: never below the truth; observed max error: empty room 0 (float rounding), L-shaped
//              room +0.63 %. Like Theta*, it can miss the direct segment to a cell that is visible
//              from the source only through a gap its grid neighbours do not see; such a cell gets
//              a slightly longer pivot path (the direction field still marks it visible).
//
// Cost: Octile O(cells) (bucket queue, branch-free relaxation; about 3-4x a plain 4-neighbour BFS
// over the same cells, bench/geodesic_bench.cpp BM_GoalRatio). AnyAngle O(cells * line-of-sight
// length), much slower on large open maps; it exists for accuracy, Octile for speed.

#include <cstdint>
#include <span>
#include <vector>

#include "discoverage/core/grid.hpp"

namespace dc {

/// How distances between cells are measured.
enum class DistanceMode : std::uint8_t {
  Octile,    ///< 8-connected grid distances (exact Dijkstra on the 8-neighbour graph); overestimates Euclidean by up to ~8.2%
  AnyAngle,  ///< any-angle (Theta*-style parent-of-parent line-of-sight relaxation): near-Euclidean
};

/// Result of a multi-source geodesic computation over the traversable cells.
struct GeodesicField {
  Grid<float> distance;      ///< geodesic distance [m] from the nearest source; +infinity where unreachable
  Grid<std::int32_t> owner;  ///< index of the nearest source (geodesic Voronoi partition); -1 where unreachable
  /// Previous cell index on the shortest path; -1 for cells reached directly from their source point
  /// (and for unreachable cells: check `owner`). Octile: always an 8-neighbour. AnyAngle: the previous
  /// vertex of the any-angle path (a pivot cell, visible from the cell, possibly far away).
  Grid<std::int32_t> parent;
  /// Reached cells in the order they were settled. Every cell appears after its parent.
  /// AnyAngle: distances are non-decreasing. Octile: non-decreasing up to one bucket width, i.e.
  /// distance[order[i]] < distance[order[j]] + res for i < j (cells inside a bucket are unsorted).
  std::vector<int> order;
  DistanceMode mode = DistanceMode::Octile;  ///< the mode that produced the field
  GridGeometry geometry;                     ///< the geometry it was computed on
};

/// Reusable buffers for computeGeodesicField. Keep one per thread and pass it to every call.
struct GeodesicScratch {
  std::vector<std::uint8_t> settled;  ///< AnyAngle: settled flags
  /// Octile: per cell of the grid padded by a blocked 1-cell border, distance | owner | parent move
  std::vector<std::uint64_t> keys;
  std::vector<std::int32_t> buckets[4];  ///< Octile: circular bucket queue, bucket width = 1 grid unit (res)
  struct HeapEntry {
    float distance;
    int cell;
  };
  std::vector<HeapEntry> heap;     ///< AnyAngle: binary heap
  Grid<std::uint8_t> blocking;     ///< AnyAngle: 1 where not traversable (line-of-sight mask)
};

/// Multi-source geodesic field from continuous world positions `sources` [m] over the cells with
/// traversable[i] != 0 (a grid of geometry's size).
///
/// Each source seeds the cell containing it and its (up to 8) traversable neighbours with the true
/// Euclidean distance from the source point to their centres (a diagonal neighbour only when both
/// orthogonal cells between are traversable); these seeds get parent -1. Then the 8-connected graph
/// is searched with costs res and sqrt(2)*res (no corner cutting). In AnyAngle mode a neighbour v of
/// u is additionally offered the straight segment from u's pivot (parent[u], or the source point
/// when parent[u] == -1) whenever that segment is clear (segmentClear on the inverted traversable
/// mask, built inside `scratch`); v then inherits the pivot as its parent.
///
/// Ties: a cell equidistant (in float arithmetic) from several sources goes to the lowest source
/// index; the rule is applied at every relaxation, so it propagates along the shortest-path tree.
/// Octile: distances are computed in float grid units (seed hops rounded to float, then + 1 or
/// + sqrt(2) per step in float) and scaled to metres once, so distance and owner are exactly the
/// lexicographic (distance, source index) minimum over all paths in that arithmetic, independent
/// of the processing order. Among several parents giving the same distance and owner, a seed keeps
/// parent -1 and otherwise a fixed direction order decides (deterministic, otherwise unspecified).
///
/// Contract (asserted): traversable has geometry's size; every source lies inside the grid on a
/// traversable cell; Octile: fewer than 2^24 sources and geodesic distances below 2^24 - 4 cells
/// (float grid units stop resolving a step beyond that). An empty `sources` yields an
/// all-unreachable field.
/// No heap allocation once `out` and `scratch` have grown to the map size.
void computeGeodesicField(const Grid<std::uint8_t>& traversable, const GridGeometry& geometry,
                          std::span<const Vec2> sources, DistanceMode mode, GeodesicField& out,
                          GeodesicScratch& scratch);

}  // namespace dc
