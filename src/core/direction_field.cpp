#include "discoverage/core/direction_field.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "cached_grid.hpp"
#include "discoverage/core/line_of_sight.hpp"
#include "sweep_cells.hpp"

namespace dc {

struct DirectionScratchAccess {
  using Buffers = DirectionScratch::Buffers;
  static Buffers& of(DirectionScratch& s) { return s.buffers_; }
};
using DirectionBuffers = DirectionScratchAccess::Buffers;

namespace {

// Slopes closer than this to a shadow edge are ties that floating-point slopes cannot decide
// reliably; segmentClear decides them. Distinct rational slopes on maps up to 2^15 cells differ by
// far more than this, and double rounding of a slope is far below it.
constexpr double kTieEps = 1e-9;
// The first wedge is widened slightly beyond [0, 1] so that cells on the octant's edges (slope 0 or
// 1) are not mistaken for shadow-edge ties.
constexpr double kWedgeMargin = 1e-6;
constexpr double kInfD = std::numeric_limits<double>::infinity();
// Hidden cells resolve along the settle order once they are at least 1 / kSettleWalkShare of the
// reached cells (bench/geodesic_bench.cpp BM_DirectionField at 1024^2: 10.5 -> 4.1 ms on the maze,
// where 99.99 % of the reached cells are hidden; that benchmark's random blocks are 98 % hidden
// with 1 source and 73 % with 16, so they take the walk too). A few hidden cells are cheaper to
// reach by their parent chains. The sweep examines every visible cell, so when it examined less
// than the other part of the reached cells, at least that share is hidden.
constexpr std::size_t kSettleWalkShare = 4;
// The octants that sweep across rows run on transposed grids once the other octants examined at
// least 1 / kTransposeShare of the grid's cells.
constexpr std::size_t kTransposeShare = 10;

// One octant in a frame (u, v) relative to the source point: u >= 0 is the depth along the primary
// axis, v the offset along the secondary axis, and the octant holds the cells whose centre slope
// v/u lies in [0, 1]. Column j (cells a0 + sa*j along the primary axis) spans u in
// [j - fu, j + 1 - fu]; row k spans v in [k - fv, k + 1 - fv].
struct Octant {
  int sa;
  int sb;
  bool swap;  // primary axis is y
};

// What one sweep reads (`cells`, sweep_cells.hpp) and writes (`vis`), in a frame of w x h cells.
// With `transposed` the frame is the transpose of the real grids: its cell (x, y) is the grid's
// cell (y, x), and the source point is swapped too. Ties are decided by segmentClear on the real
// `blocking` grid either way.
template <class Cells>
struct SweepContext {
  Cells cells;
  std::uint8_t* vis;
  int w;
  int h;
  bool transposed;
  const Grid<std::uint8_t>& blocking;
  DirectionBuffers& scratch;
  int margin;
};

// The frame of one octant's sweep from the point p [grid units of the sweep's frame] (Octant).
struct OctantFrame {
  double fu;  // column j spans u in [j - fu, j + 1 - fu]
  double fv;  // row k spans v in [k - fv, k + 1 - fv]
  int a0;     // the point's column along the primary axis
  int a_len;  // the grid's extent along the primary axis
  // Cell (j, k) of the octant frame is flat index origin + j * step_a + k * step_b; row k lies in
  // the grid for k in [k_in_lo, k_in_hi].
  std::ptrdiff_t step_a;
  std::ptrdiff_t step_b;
  std::ptrdiff_t origin;
  int k_in_lo;
  int k_in_hi;
  // Rows of a column follow each other in memory: the fast path takes whole runs.
  bool contiguous;
};

OctantFrame octantFrame(Vec2 p, Octant oct, int w, int h) {
  const int cx0 = static_cast<int>(std::floor(p.x));
  const int cy0 = static_cast<int>(std::floor(p.y));
  const double fx = p.x - cx0;
  const double fy = p.y - cy0;
  const int b0 = oct.swap ? cx0 : cy0;
  const int b_len = oct.swap ? w : h;
  const double fa = oct.swap ? fy : fx;
  const double fb = oct.swap ? fx : fy;
  return {oct.sa > 0 ? fa : 1.0 - fa,
          oct.sb > 0 ? fb : 1.0 - fb,
          oct.swap ? cy0 : cx0,
          oct.swap ? h : w,
          oct.sa * (oct.swap ? std::ptrdiff_t{w} : 1),
          oct.sb * (oct.swap ? 1 : std::ptrdiff_t{w}),
          static_cast<std::ptrdiff_t>(cy0) * w + cx0,
          oct.sb > 0 ? -b0 : b0 - b_len + 1,
          oct.sb > 0 ? b_len - 1 - b0 : b0,
          oct.swap};
}

// Column j of an octant's sweep.
struct SweepColumn {
  int j;
  double u0;  // the depths u the column spans beyond the source point
  double u1;
  double uc;  // the depth of its centres
  double inv_uc;
  // Rays entering the column at the source itself: the partial-column argument of clearRows
  // needs u0 > 0.
  bool near_source;
  std::ptrdiff_t index;  // flat index of its row 0
};

SweepColumn sweepColumn(const OctantFrame& f, int j) {
  const double u0 = std::max(0.0, j - f.fu);
  const double uc = j + 0.5 - f.fu;
  return {j, u0, j + 1.0 - f.fu, uc, 1.0 / uc, u0 <= 0.0, f.origin + j * f.step_a};
}

// Rows k in [first, last].
struct RowRange {
  int first;
  int last;
};

// Rows of column `col` whose centre slope lies clear of both edges of the wedge (lo, hi), of the
// octant's edges and of slope 1 (by twice the tie margin, far beyond rounding): an unblocked one is
// visible without the slope tests of markIfVisible. Empty when the column needs the exact tests
// throughout.
[[gnu::always_inline]] inline RowRange clearRows(const OctantFrame& f, const SweepColumn& col,
                                                 double lo, double hi) {
  RowRange rows{1, 0};
  const double s_lo = std::max(lo, 0.0) + 2.0 * kTieEps;
  const double s_hi = std::min(hi, 1.0) - 2.0 * kTieEps;
  if (!col.near_source && col.uc > 0.0 && s_lo < s_hi) {
    rows.first = std::max(f.k_in_lo, static_cast<int>(std::ceil(s_lo * col.uc + f.fv - 0.5)));
    rows.last = std::min(f.k_in_hi, static_cast<int>(std::floor(s_hi * col.uc + f.fv - 0.5)));
  }
  return rows;
}

// Slopes s in [lo, hi].
struct SlopeRange {
  double lo;
  double hi;
};

// The slopes s whose ray s*u, u in [u0, u1] of column `col`, meets the closed square of row k:
// what that row casts into shadow when it blocks.
[[gnu::always_inline]] inline SlopeRange shadowOf(const OctantFrame& f, const SweepColumn& col,
                                                  int k) {
  const double sq_lo = k - f.fv;
  const double sq_hi = k + 1.0 - f.fv;
  if (sq_lo > 0.0) return {sq_lo / col.u1, col.u0 > 0.0 ? sq_hi / col.u0 : kInfD};
  if (sq_hi < 0.0) return {col.u0 > 0.0 ? sq_lo / col.u0 : -kInfD, sq_hi / col.u1};
  if (col.u0 > 0.0) return {sq_lo / col.u0, sq_hi / col.u0};
  return {-kInfD, kInfD};  // touches the source point: excluded up front, kept for safety
}

// An unblocked cell owned by the swept source, `idx` in row k of column `col`, outside the rows
// clearRows vouches for: visible when the ray from p to its centre lies in the wedge (lo, hi),
// decided by segmentClear when it is too close to an edge of the wedge to tell.
template <class Cells>
[[gnu::always_inline]] inline void markIfVisible(const SweepContext<Cells>& ctx, std::uint8_t* vis,
                                                 Vec2 p, const OctantFrame& f,
                                                 const SweepColumn& col, int k, std::ptrdiff_t idx,
                                                 double lo, double hi) {
  if (col.uc <= 0.0 || vis[idx]) return;
  // Exact octant membership (slope in [0, 1]) without rounding; the slope itself only meets the
  // wedge with the kTieEps margin, where a product is as good as a quotient.
  const double num = k + 0.5 - f.fv;
  if (num < 0.0 || num > col.uc) return;  // another octant's cell
  const double sc = num * col.inv_uc;
  if (sc <= lo - kTieEps || sc >= hi + kTieEps) return;
  // Within the column the ray to the centre stays inside the cell's own row when the slope is
  // below 1, so only the wedge left by earlier columns matters; at slope 1 the ray passes through a
  // grid vertex and touches this column's next row as well.
  const bool tie =
      col.near_source || sc <= lo + kTieEps || sc >= hi - kTieEps || std::abs(sc - 1.0) < kTieEps;
  if (!tie) {
    vis[idx] = 1;
    return;
  }
  const int w = ctx.w;
  const Vec2 c{static_cast<double>(idx % w) + 0.5, static_cast<double>(idx / w) + 0.5};
  const bool clear = ctx.transposed ? segmentClear(ctx.blocking, Vec2{p.y, p.x}, Vec2{c.y, c.x})
                                    : segmentClear(ctx.blocking, p, c);
  vis[idx] = clear ? 1 : 0;
}

// One wedge `iv` of light from p through column `col`: marks the visible cells the swept source
// owns, and appends to `next` the wedges its blocked rows leave for the next column. Returns the
// cells it examined. `cells` and `vis` are the sweep's local copies of ctx's.
template <class Cells>
[[gnu::always_inline]] inline std::size_t sweepWedge(
    const SweepContext<Cells>& ctx, const Cells& cells, std::uint8_t* vis, Vec2 p,
    std::int32_t source, const OctantFrame& f, const SweepColumn& col,
    DirectionBuffers::Interval iv, std::vector<DirectionBuffers::Interval>& next) {
  const int j = col.j;
  const double lo = iv.lo;
  const double hi = iv.hi;
  const double vmin = lo < 0.0 ? lo * col.u1 : lo * col.u0;
  const double vmax = hi > 0.0 ? hi * col.u1 : hi * col.u0;
  // Rows whose closed square meets the closed v-range of the wedge in this column.
  const int kmin = static_cast<int>(std::ceil(vmin + f.fv - 1.0));
  const int kmax = static_cast<int>(std::floor(vmax + f.fv));
  const std::size_t first_child = next.size();
  const RowRange fast = clearRows(f, col, lo, hi);
  double open_lo = lo;
  int last_owned = iv.last_owned;
  for (int k = kmin; k <= kmax; ++k) {
    const std::ptrdiff_t idx = col.index + k * f.step_b;
    if (k >= fast.first && k <= fast.last && !cells.blocks(idx)) {
      // Cluttered stretches go cell by cell: a run call per cell would cost more.
      if (f.contiguous && fast.last - k >= 7 && cells.groupClear(idx, f.step_b)) {
        bool owned = false;
        const Cells run = cells;  // the call takes this one's address
        k += run.markOwnedRun(vis, idx, f.step_b, fast.last - k + 1, source, owned) - 1;
        if (owned) last_owned = j;
      } else if (cells.owned(idx, source)) {
        last_owned = j;
        vis[idx] = 1;
      }
      continue;
    }
    const bool inside = k >= f.k_in_lo && k <= f.k_in_hi;
    const bool is_source_cell = j == 0 && k == 0;  // never blocks (segmentClear's end cell)
    const bool blocks = !is_source_cell && (!inside || cells.blocks(idx));
    if (!blocks) {
      if (!cells.owned(idx, source)) continue;
      last_owned = j;
      markIfVisible(ctx, vis, p, f, col, k, idx, lo, hi);
      continue;
    }
    const SlopeRange shadow = shadowOf(f, col, k);
    const double piece_hi = std::min(shadow.lo, hi);
    if (piece_hi > open_lo) next.push_back({open_lo, piece_hi, 0});
    // No early exit when open_lo >= hi: later rows of this column may still hold visible centres
    // (their rays stop inside the column).
    open_lo = std::max(open_lo, shadow.hi);
  }
  if (open_lo < hi) next.push_back({open_lo, hi, 0});
  for (std::size_t i = first_child; i < next.size(); ++i) next[i].last_owned = last_owned;
  return static_cast<std::size_t>(std::max(0, kmax - kmin + 1));
}

// Sweeps one octant of `source` at p [grid units of ctx's frame]; returns the cells it examined.
template <class Cells>
std::size_t sweepOctant(SweepContext<Cells>& ctx, Vec2 p, std::int32_t source, Octant oct) {
  // Local copies whose addresses never escape: stores through the uint8 visibility grid could
  // alias anything else, and would make the compiler reload the grid pointers after each one.
  const Cells cells = ctx.cells;
  std::uint8_t* const vis = ctx.vis;
  const int margin = ctx.margin;
  const OctantFrame f = octantFrame(p, oct, ctx.w, ctx.h);
  auto& current = ctx.scratch.current;
  auto& next = ctx.scratch.next;
  std::size_t examined = 0;
  current.clear();
  current.push_back({-kWedgeMargin, 1.0 + kWedgeMargin, 0});
  for (int j = 0; !current.empty(); ++j) {
    const int a = f.a0 + oct.sa * j;
    if (a < 0 || a >= f.a_len) break;  // rays leave the grid: blocked
    const SweepColumn col = sweepColumn(f, j);
    if (col.u1 <= 0.0) continue;  // the column lies behind the source (only column 0 when fu == 1)
    next.clear();
    for (std::size_t n = 0; n < current.size(); ++n) {
      const auto iv = current[n];
      if (j - iv.last_owned > margin) continue;
      examined += sweepWedge(ctx, cells, vis, p, source, f, col, iv, next);
    }
    current.swap(next);
  }
  return examined;
}

// The cell containing point p [grid units].
Cell cellContaining(Vec2 p) {
  return {static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y))};
}

// Prefetch distance of the settle-order walk [cells in settle order]: its reads follow one
// wavefront per source around the grid, beyond the cache on large grids. 64 measured best among
// 16, 32 and 64 (BM_DirectionField at 1024^2, random blocks with 16 sources).
constexpr std::size_t kWalkPrefetch = 64;

// Parents of an Octile field, from its move codes: one byte per cell to read instead of four.
struct MoveParents {
  const std::uint8_t* move;
  std::int32_t step[GeodesicField::kReachedByMove + 8];  // offset back to the parent, by code

  explicit MoveParents(const GeodesicField& field) : move(field.parent_move.data()), step{} {
    for (int k = 0; k < 8; ++k)
      step[GeodesicField::kReachedByMove + k] =
          GeodesicField::kGridMoves[k][0] + GeodesicField::kGridMoves[k][1] * field.geometry.width;
  }
  std::int32_t operator[](int q) const {
    const int code = move[q];
    assert(code < GeodesicField::kReachedByMove + 8);
    return code < GeodesicField::kReachedByMove ? -1 : q - step[code];
  }
  void prefetch(int q) const { __builtin_prefetch(move + q); }
};

// Parents of an AnyAngle field: its pivots.
struct PivotParents {
  const std::int32_t* pivot;
  std::int32_t operator[](int q) const { return pivot[q]; }
  void prefetch(int q) const { __builtin_prefetch(pivot + q); }
};

// First corners from visibility and parents, for fields with few hidden cells (many are resolved
// by resolveInSettleOrder instead): visible cells and seeds are their own first corner, every
// other reached cell inherits its parent's. One sequential pass settles the first group and finds
// the rest (none in open rooms), which is reached by its parent chains, each walked up to a
// resolved cell and written back, so every cell is resolved once.
template <class Parents>
void resolveByChains(const GeodesicField& field, const Parents& parent,
                     const Grid<std::uint8_t>& visible, Grid<std::int32_t>& first_corner,
                     std::vector<std::int32_t>& chain) {
  constexpr std::int32_t kPending = -2;
  const int n = first_corner.size();
  const std::int16_t* owner = field.owner.data();
  const std::uint8_t* vis = visible.data();
  std::int32_t* fc = first_corner.data();
  std::size_t pending = 0;
  // Only reached cells are visible, and only seeds and unreached cells have no parent.
  auto settle = [&](int q) {
    fc[q] = vis[q] != 0 ? q : (parent[q] >= 0 ? kPending : (owner[q] < 0 ? -1 : q));
    pending += fc[q] == kPending;
  };
  int q = 0;
#if defined(__SSE2__)
  // Stretches of visible cells (an open room is one) are their own first corners, 16 at a time,
  // without reading their parents and owners.
  constexpr std::uint64_t kAllVisible = 0x0101010101010101u;
  for (; q + 16 <= n; q += 16) {
    std::uint64_t lo;
    std::uint64_t hi;
    std::memcpy(&lo, vis + q, 8);
    std::memcpy(&hi, vis + q + 8, 8);
    if (lo != kAllVisible || hi != kAllVisible) {
      for (int i = q; i < q + 16; ++i) settle(i);
      continue;
    }
    __m128i index = _mm_add_epi32(_mm_set1_epi32(q), _mm_setr_epi32(0, 1, 2, 3));
    for (int i = 0; i < 16; i += 4) {
      _mm_storeu_si128(reinterpret_cast<__m128i*>(fc + q + i), index);
      index = _mm_add_epi32(index, _mm_set1_epi32(4));
    }
  }
#endif
  for (; q < n; ++q) settle(q);
  if (pending == 0) return;
  for (q = 0; q < n; ++q) {
    if (fc[q] != kPending) continue;
    chain.clear();
    std::int32_t c = q;
    while (fc[c] == kPending) {
      chain.push_back(c);
      c = parent[c];
    }
    const std::int32_t corner = fc[c];
    for (std::int32_t v : chain) fc[v] = corner;
  }
}

// The same result in the field's settle order, where every parent comes before its children.
template <class Parents>
void resolveInSettleOrder(const GeodesicField& field, const Parents& parent,
                          const Grid<std::uint8_t>& visible, Grid<std::int32_t>& first_corner,
                          bool prefetch) {
  const std::uint8_t* vis = visible.data();
  std::int32_t* fc = first_corner.data();
  const int* order = field.order.data();
  const std::size_t count = field.order.size();
  auto resolve = [&](int q) {
    const std::int32_t p = parent[q];
    fc[q] = vis[q] != 0 || p < 0 ? q : fc[p];
  };
  if (!prefetch) {  // a separate loop: a branch in the one below slows grids in cache
    for (const int q : field.order) resolve(q);
    return;
  }
  for (std::size_t i = 0; i < count; ++i) {
    const int ahead = order[std::min(i + kWalkPrefetch, count - 1)];
    __builtin_prefetch(fc + ahead, 1);
    parent.prefetch(ahead);
    __builtin_prefetch(vis + ahead);
    resolve(order[i]);
  }
}

}  // namespace

void computeDirectionField(const Grid<std::uint8_t>& blocking, const GridGeometry& geometry,
                           std::span<const Vec2> sources, const GeodesicField& field,
                           DirectionField& out, DirectionScratch& scratch_handle,
                           const DirectionOptions& options) {
  DirectionBuffers& scratch = DirectionScratchAccess::of(scratch_handle);
  assert(blocking.width() == geometry.width && blocking.height() == geometry.height);
  assert(field.owner.width() == geometry.width && field.owner.height() == geometry.height);
  const int w = geometry.width;
  const int h = geometry.height;
  // Both grids must be -1 / 0 outside the reached cells. Few cells from the last call are cleared
  // one by one, many by a fill.
  const std::size_t cells = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  const std::size_t sparse_limit = cells / 4;
  const bool sized = out.first_corner.width() == w && out.first_corner.height() == h &&
                     out.visible.width() == w && out.visible.height() == h;
  // First corners left by a dense call; resolving by the first sequential pass writes every one
  // anyway, so they are filled only when the settle order resolves the field.
  bool stale_corners = false;
  if (!sized) {
    out.first_corner.reset(w, h, -1);
    out.visible.reset(w, h, 0);
  } else if (!out.many_reached) {
    for (const int q : out.reached) {
      out.first_corner[q] = -1;
      out.visible[q] = 0;
    }
  } else {
    stale_corners = true;
    std::fill(out.visible.begin(), out.visible.end(), std::uint8_t{0});
  }

  // Octants whose primary axis is y walk rows in memory order; the others (primary axis x) walk
  // columns across rows. Once the first group shows that the sources see much of a large map, the
  // others run on transposed byte codes, which cost about as much as a tenth of the grid swept
  // across rows (bench/geodesic_bench.cpp BM_DirectionField at 1024^2).
  const int margin = options.ownership_margin;
  SweepContext<detail::DirectCells> direct{{blocking.data(), field.owner.data()},
                                           out.visible.data(),
                                           w,
                                           h,
                                           false,
                                           blocking,
                                           scratch,
                                           margin};
  constexpr Octant kAlongRows[4] = {{1, 1, true}, {1, -1, true}, {-1, 1, true}, {-1, -1, true}};
  constexpr Octant kAcrossRows[4] = {
      {1, 1, false}, {1, -1, false}, {-1, 1, false}, {-1, -1, false}};
  // A source on a grid line next to a blocking cell (or the map edge) sees nothing: every segment
  // from it touches that square (conventions: touching blocks).
  auto seesNothing = [&](Vec2 p) {
    const Cell own = cellContaining(p);
    const bool on_x = p.x == own.x;
    const bool on_y = p.y == own.y;
    auto blocks = [&](int x, int y) { return !blocking.contains(x, y) || blocking.at(x, y) != 0; };
    return (on_x && blocks(own.x - 1, own.y)) || (on_y && blocks(own.x, own.y - 1)) ||
           (on_x && on_y && blocks(own.x - 1, own.y - 1));
  };
  // Sweeps `octants` of every source that sees something; returns the cells examined. On the
  // transposes the source point is swapped too, and the frame's rows are the grid's columns: an
  // octant across the grid's rows runs along the frame's, so it is one of kAlongRows there.
  auto sweepSources = [&](auto& ctx, const Octant(&octants)[4]) {
    std::size_t count = 0;
    for (std::size_t s = 0; s < sources.size(); ++s) {
      const Vec2 p = geometry.toGridUnits(sources[s]);
      if (seesNothing(p)) continue;
      for (const Octant& oct : octants)
        count += sweepOctant(ctx, ctx.transposed ? Vec2{p.y, p.x} : p,
                             static_cast<std::int32_t>(s), oct);
    }
    return count;
  };
  // The sources' own cells: a centre may sit at u = 0 in every octant, where the sweep has no
  // slope for it.
  for (std::size_t s = 0; s < sources.size(); ++s) {
    const Vec2 p = geometry.toGridUnits(sources[s]);
    if (seesNothing(p)) continue;
    const Cell own = cellContaining(p);
    const int own_index = geometry.index(own);
    if (field.owner[own_index] == static_cast<int>(s))
      out.visible[own_index] = segmentClear(blocking, p, Vec2{own.x + 0.5, own.y + 0.5}) ? 1 : 0;
  }
  std::size_t examined = sweepSources(direct, kAlongRows);
  const bool transpose = cells > detail::kCachedGridCells &&
                         sources.size() <= detail::TransposedCodes::kMaxSources &&
                         examined * kTransposeShare >= cells;
  scratch.swept_transposed = transpose;
  if (transpose) {
    detail::transposeCodes(blocking, field.owner, scratch.codes_t);
    scratch.visible_t.reset(h, w, 0);
    SweepContext<detail::TransposedCodes> transposed{
        {scratch.codes_t.data()}, scratch.visible_t.data(), h, w, true, blocking, scratch, margin};
    examined += sweepSources(transposed, kAlongRows);
    detail::mergeTransposed(scratch.visible_t, out.visible);
  } else {
    examined += sweepSources(direct, kAcrossRows);
  }

  // The settle order reads parents at scattered places, cheap while the grid stays in cache, when
  // few cells are reached or when many are hidden anyway; sequential passes win on other fields.
  const bool settle_order =
      field.order.size() < sparse_limit || cells <= detail::kCachedGridCells ||
      examined * kSettleWalkShare < (kSettleWalkShare - 1) * field.order.size();
  auto resolve = [&](const auto& parents) {
    if (settle_order) {
      if (stale_corners) std::fill(out.first_corner.begin(), out.first_corner.end(), -1);
      resolveInSettleOrder(field, parents, out.visible, out.first_corner,
                           cells > detail::kCachedGridCells);
    } else {
      resolveByChains(field, parents, out.visible, out.first_corner, scratch.chain);
    }
  };
  if (field.mode == DistanceMode::AnyAngle) {
    resolve(PivotParents{field.pivot.data()});
  } else {
    resolve(MoveParents(field));
  }
  // The next call clears few reached cells one by one, and many by fills.
  out.many_reached = field.order.size() >= sparse_limit;
  if (out.many_reached) {
    out.reached.clear();
  } else {
    out.reached.reserve(sparse_limit);  // assign() would allocate the exact size each time
    out.reached.assign(field.order.begin(), field.order.end());
  }
}

int firstCornerOf(const Grid<std::uint8_t>& blocking, const GridGeometry& geometry, Vec2 p,
                  const GeodesicField& field, int q_index) {
  if (field.owner[q_index] < 0) return -1;
  const Vec2 source = geometry.toGridUnits(p);
  const BlockingView view(blocking);
  const int w = geometry.width;
  int c = q_index;
  while (true) {
    const int parent = field.parent(c);
    if (parent < 0) return c;  // a seed is its own first corner
    const Vec2 centre{static_cast<double>(c % w) + 0.5, static_cast<double>(c / w) + 0.5};
    if (segmentClear(view, source, centre)) return c;
    c = parent;
  }
}

Vec2 directionToCorner(const GridGeometry& geometry, Vec2 p, int corner) {
  const Vec2 v = geometry.cellCentre(corner) - p;
  const double n = norm(v);
  if (n == 0.0) return {0.0, 0.0};
  return {v.x / n, v.y / n};
}

Vec2 firstSegmentDirection(const GridGeometry& geometry, Vec2 p, const DirectionField& directions,
                           int q_index) {
  const std::int32_t c = directions.first_corner[q_index];
  if (c < 0) return {0.0, 0.0};
  return directionToCorner(geometry, p, c);
}

Vec2 starTransform(const GridGeometry& geometry, Vec2 p, const GeodesicField& field,
                   const DirectionField& directions, int q_index) {
  assert(field.owner[q_index] >= 0 && "starTransform of an unreachable cell");
  if (directions.first_corner[q_index] == q_index) return geometry.cellCentre(q_index);
  const double d = static_cast<double>(field.distance[q_index]);
  return p + d * firstSegmentDirection(geometry, p, directions, q_index);
}

std::size_t memoryBytes(const DirectionField& field) {
  return field.first_corner.capacityBytes() + field.visible.capacityBytes() +
         capacityBytes(field.reached);
}

std::size_t estimateDirectionFieldBytes(const GridGeometry& geometry) {
  const auto n = static_cast<std::size_t>(geometry.cellCount());
  return n * (sizeof(std::int32_t) + 1) + (n / 4) * sizeof(int);
}

std::size_t DirectionScratch::memoryBytes() const {
  const Buffers& b = buffers_;
  return capacityBytes(b.current) + capacityBytes(b.next) + capacityBytes(b.chain) +
         b.codes_t.capacityBytes() + b.visible_t.capacityBytes();
}

std::size_t DirectionScratch::estimateMemoryBytes(const GridGeometry& geometry) {
  const auto n = static_cast<std::size_t>(geometry.cellCount());
  const auto side = static_cast<std::size_t>(geometry.width) + static_cast<std::size_t>(geometry.height);
  const std::size_t transposed = n > detail::kCachedGridCells ? 2 * n : 0;
  return transposed + 4 * side * sizeof(std::int32_t) + 2 * side * sizeof(Buffers::Interval);
}

}  // namespace dc
