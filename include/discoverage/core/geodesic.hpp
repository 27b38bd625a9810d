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
// Cost: Octile O(cells) (bucket queue, branch-free relaxation; at 1024^2 over the three maps of
// bench/geodesic_bench.cpp, 0.9-1.6x a plain 4-neighbour BFS over the same cells with the
// AVX-512 kernel, 1.4-2.0x with the AVX2 one and 1.7-3.1x with the portable one: BM_DijkstraKernel
// against BM_Bfs, docs/performance.md). AnyAngle O(cells * line-of-sight length), much slower on
// large open maps; it exists for accuracy, Octile for speed.

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "discoverage/core/enum_names.hpp"
#include "discoverage/core/grid.hpp"

namespace dc {

/// How distances between cells are measured.
enum class DistanceMode : std::uint8_t {
  Octile,    ///< 8-connected grid distances (exact Dijkstra on the 8-neighbour graph); overestimates Euclidean by up to ~8.2%
  AnyAngle,  ///< any-angle (Theta*-style parent-of-parent line-of-sight relaxation): near-Euclidean
};
inline constexpr EnumNames<DistanceMode, 2> kDistanceModeNames{
    {{{DistanceMode::Octile, "octile"}, {DistanceMode::AnyAngle, "any-angle"}}}};
inline std::string_view toString(DistanceMode m) { return kDistanceModeNames.name(m); }
inline std::optional<DistanceMode> parseDistanceMode(std::string_view text) {
  return kDistanceModeNames.parse(text);
}

/// Most sources one geodesic computation tells apart: owners are stored as 16-bit indices
/// (2 bytes per cell instead of 4), so a team has at most this many robots.
inline constexpr int kMaxGeodesicSources = 32767;

/// Result of a multi-source geodesic computation over the traversable cells.
struct GeodesicField {
  Grid<float> distance;  ///< geodesic distance [m] from the nearest source; +infinity where unreachable
  /// Index of the nearest source (geodesic Voronoi partition), below kMaxGeodesicSources; -1 where
  /// unreachable.
  Grid<std::int16_t> owner;
  /// Octile: how each cell was reached, one byte per cell (4 bytes fewer than a cell index):
  /// kReachedFromSource for cells seeded from their source point, kReachedByMove + k for a step
  /// kGridMoves[k] from the parent, kNotReached elsewhere. AnyAngle: empty (see `pivot`).
  /// Read it through parent().
  Grid<std::uint8_t> parent_move;
  /// AnyAngle: the previous vertex of the any-angle path (a pivot cell, visible from the cell,
  /// possibly far away), -1 for seeds and unreached cells. Octile: empty.
  Grid<std::int32_t> pivot;
  /// Reached cells in the order they were settled. Every cell appears after its parent.
  /// AnyAngle: distances are non-decreasing. Octile: non-decreasing up to one bucket width, i.e.
  /// distance[order[i]] < distance[order[j]] + res for i < j (cells inside a bucket are unsorted).
  /// Its storage, reserved for every cell, is also the Octile search's working order (the
  /// allocator leaves the part beyond size() unwritten, so a small field touches little of it).
  std::vector<int, DefaultInitAllocator<int>> order;
  DistanceMode mode = DistanceMode::Octile;  ///< the mode that produced the field
  GridGeometry geometry;                     ///< the geometry it was computed on
  /// False when a GeodesicStop ended the search early: then only the cells at distance < `reach`
  /// are guaranteed reached, and reachable cells beyond it may be reported unreachable.
  bool complete = true;
  /// [m] every reachable cell at a geodesic distance below this is reached; +infinity when complete.
  float reach = std::numeric_limits<float>::infinity();

  /// parent_move codes.
  static constexpr std::uint8_t kNotReached = 0;
  static constexpr std::uint8_t kReachedFromSource = 1;
  static constexpr std::uint8_t kReachedByMove = 2;
  /// The 8 grid moves (dx, dy) [cells] of the Octile graph, orthogonal first; a diagonal (dx, dy)
  /// passes the cells (dx, 0) and (0, dy).
  static constexpr int kGridMoves[8][2] = {{1, 0}, {-1, 0}, {0, 1},  {0, -1},
                                           {1, 1}, {-1, 1}, {1, -1}, {-1, -1}};

  /// Previous cell index on the shortest path to cell q; -1 for cells reached directly from their
  /// source point (and for unreachable cells: check `owner`). Octile: always an 8-neighbour.
  /// AnyAngle: the previous vertex of the any-angle path.
  int parent(int q) const {
    if (mode == DistanceMode::AnyAngle) return pivot[q];
    const int code = parent_move[q];
    if (code < kReachedByMove) return -1;
    const int* d = kGridMoves[code - kReachedByMove];
    return q - d[0] - d[1] * geometry.width;
  }
};

/// Bytes of heap storage a field holds (capacities of its grids and its order).
std::size_t memoryBytes(const GeodesicField& field);
/// What memoryBytes() of a field computed on `geometry` in `mode` comes to: its grids and its
/// order, which reserves room for every cell [bytes].
std::size_t estimateFieldBytes(const GridGeometry& geometry, DistanceMode mode = DistanceMode::Octile);

/// Optional early end of a search (bounded computation), for users that only need the field out to
/// a multiple of the distance to the nearest target of each source, e.g. a strategy whose frontier
/// weights exp(-d^2 / 2 sigma^2) are negligible beyond a few sigma.
///
/// For source i let d_i [m] be the distance of the nearest target cell that source i owns, not
/// counting the cell containing source i. Once every source has such a d_i, the search ends as soon
/// as every cell at distance <= max_i (factor * d_i + margin) is settled; the cells left in the queue
/// are reported unreached. When some source owns no such target, the search runs to the end and the
/// field is complete: a source without targets gets no bound (its user may need its whole region).
/// An empty `targets` never stops the search.
struct GeodesicStop {
  std::span<const int> targets;  ///< target cell indices (e.g. frontier cells), no duplicates needed
  double factor = 1.0;           ///< [-] multiple of the nearest-target distance, >= 1
  double margin = 0.0;           ///< [m] added to the bound, >= 0
};

/// Octile search kernels. All give identical fields and settle orders, bit for bit. Fastest is
/// the best the CPU has (checked at run time): Avx512 needs AVX-512 F, VL, BW and DQ (its passes
/// that unpack the search result are vectorised too), Avx2 needs AVX2 and POPCNT, Portable runs
/// anywhere.
enum class SearchKernel : std::uint8_t { Fastest, Avx512, Avx2, Portable };

/// The kernel a request runs on this CPU: Fastest becomes the best available one, and a vector
/// kernel the CPU lacks becomes Portable.
SearchKernel resolveSearchKernel(SearchKernel requested);

/// "fastest", "avx512", "avx2" or "portable".
const char* toString(SearchKernel kernel);

/// Reusable buffers for computeGeodesicField (opaque: between calls they encode the last mask
/// searched, which the next call relies on). Keep one per thread and pass it to every call.
struct GeodesicScratch {
  /// Octile: which search kernel runs (see resolveSearchKernel); the others are for tests and
  /// benchmarks that compare kernels
  SearchKernel kernel = SearchKernel::Fastest;

  /// Bytes of heap storage the buffers hold now (capacities).
  std::size_t memoryBytes() const;
  /// What memoryBytes() comes to after searches in `mode` on `geometry` [bytes]: the per-cell
  /// buffers, plus the bucket queue of an Octile search, counted for wavefronts of up to
  /// 16 (width + height) cells per bucket (a free square searched from its middle has about
  /// 4 (width + height)).
  static std::size_t estimateMemoryBytes(const GridGeometry& geometry, DistanceMode mode);

 private:
  friend struct GeodesicScratchAccess;  // src/core/geodesic.cpp
  struct Buffers {
    std::vector<std::uint8_t> settled;  // AnyAngle: settled flags
    // Octile: per cell of the grid padded by a blocked 1-cell border: distance | owner | parent
    // move
    std::vector<std::uint64_t> keys;
    // Octile: circular bucket queue, bucket width = 1 grid unit (res)
    std::vector<std::int32_t> buckets[4];
    // Octile: the traversable mask `keys` currently encodes (between calls every key is the blocked
    // or unreached key of this mask, so a call only rewrites the cells whose traversability changed
    // and the cells the previous search touched)
    std::vector<std::uint8_t> keys_mask;
    int keys_width = 0;   // Octile: grid size `keys` was built for
    int keys_height = 0;
    // GeodesicStop targets, one bit per cell (bit i & 63 of word i >> 6), padded layout (Octile)
    // or plain
    std::vector<std::uint64_t> target_flags;
    std::vector<float> nearest_target;       // GeodesicStop: per source, nearest target so far
    std::vector<int> source_cells;           // GeodesicStop: per source, the cell containing it
    struct HeapEntry {
      float distance;
      int cell;
    };
    std::vector<HeapEntry> heap;  // AnyAngle: binary heap
    Grid<std::uint8_t> blocking;  // AnyAngle: 1 where not traversable (line-of-sight mask)
  };
  Buffers buffers_;
};

/// Multi-source geodesic field from continuous world positions `sources` [m] over the cells with
/// traversable[i] != 0 (a grid of geometry's size).
///
/// Each source seeds the cell containing it and its (up to 8) traversable neighbours with the true
/// Euclidean distance from the source point to their centres (a diagonal neighbour only when both
/// orthogonal cells between are traversable); these seeds get parent -1 (kReachedFromSource). Then the 8-connected graph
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
/// traversable cell; at most kMaxGeodesicSources sources; Octile: geodesic distances below 2^24 - 4 cells
/// (float grid units stop resolving a step beyond that). An empty `sources` yields an
/// all-unreachable field.
/// `stop` may end the search early (see GeodesicStop); the field then has complete == false and
/// every cell it reports reached has exactly the distance, owner and parent of the complete search.
///
/// `out` must be default-constructed or the result of an earlier call (its `order` tells which
/// cells hold values to clear; after a field that reached under a quarter of the grid, Octile then
/// costs O(cells reached now and before) plus one fast pass comparing the mask with the previous
/// call's, instead of O(grid)). Octile writes the field as cells settle on grids of up to 2^16
/// cells and after such small fields, otherwise by one sequential pass after the search.
/// No heap allocation once `out` and `scratch` have grown to the map size.
void computeGeodesicField(const Grid<std::uint8_t>& traversable, const GridGeometry& geometry,
                          std::span<const Vec2> sources, DistanceMode mode, GeodesicField& out,
                          GeodesicScratch& scratch, const GeodesicStop& stop = {});

}  // namespace dc
