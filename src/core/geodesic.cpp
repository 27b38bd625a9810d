// Geodesic fields: the public entry points, the any-angle search, and the Octile search's setup
// and result passes around its kernels (octile_kernel.hpp; each kernel has a file of its own,
// compiled for its instruction set). This file is compiled without instruction-set flags: it picks
// the kernel at run time.
#include "discoverage/core/geodesic.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>

#include "cached_grid.hpp"
#include "discoverage/core/line_of_sight.hpp"
#include "octile_kernel.hpp"
#include "octile_search.inl"

// 1 where src/core/CMakeLists.txt builds the AVX-512 and AVX2 kernels.
#ifndef DC_GEODESIC_VECTOR_KERNELS
#define DC_GEODESIC_VECTOR_KERNELS 0
#endif

namespace dc {

struct GeodesicScratchAccess {
  using Buffers = GeodesicScratch::Buffers;
  static Buffers& of(GeodesicScratch& s) { return s.buffers_; }
};
using GeodesicBuffers = GeodesicScratchAccess::Buffers;

namespace {

using detail::octile::kInf;
using detail::octile::kSqrt2;

struct Offset {
  int dx;
  int dy;
  float cost;  // grid units
};
// Orthogonal first, then diagonals; a diagonal move (dx, dy) passes the cells (dx, 0) and (0, dy).
constexpr Offset kNeighbours[8] = {{1, 0, 1.0f},    {-1, 0, 1.0f},   {0, 1, 1.0f},
                                   {0, -1, 1.0f},   {1, 1, kSqrt2},  {-1, 1, kSqrt2},
                                   {1, -1, kSqrt2}, {-1, -1, kSqrt2}};
// The field's parent_move codes name these moves.
constexpr bool sameMoves() {
  for (int k = 0; k < 8; ++k)
    if (kNeighbours[k].dx != GeodesicField::kGridMoves[k][0] ||
        kNeighbours[k].dy != GeodesicField::kGridMoves[k][1])
      return false;
  return true;
}
static_assert(sameMoves());

// Internally every distance is in grid units (res = 1) so that bucket indices are exact floors;
// the field is scaled to metres once at the end.
struct Search {
  const Grid<std::uint8_t>& trav;
  int w;
  int h;
  float* dist;
  std::int16_t* owner;
  std::int32_t* pivot;  // the field's (AnyAngle) parents

  bool free(int x, int y) const {
    return x >= 0 && y >= 0 && x < w && y < h && trav[y * w + x] != 0;
  }
  // Update rule shared by seeding and relaxation: strictly shorter wins, equal distance goes to the
  // lower source index.
  bool offer(int v, float cand, std::int32_t own, std::int32_t par) {
    if (cand < dist[v] || (cand == dist[v] && own < owner[v])) {
      dist[v] = cand;
      owner[v] = static_cast<std::int16_t>(own);
      pivot[v] = par;
      return true;
    }
    return false;
  }
};

template <class Push>
void seedSources(Search& s, const GridGeometry& geometry, std::span<const Vec2> sources,
                 Push&& push) {
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const Vec2 p = geometry.toGridUnits(sources[i]);
    const Cell c = geometry.cellAt(sources[i]);
    assert(geometry.contains(c) && "source outside the grid");
    assert(s.free(c.x, c.y) && "source on a non-traversable cell");
    auto seed = [&](int x, int y) {
      const int v = y * s.w + x;
      const float d = static_cast<float>(std::hypot(x + 0.5 - p.x, y + 0.5 - p.y));
      if (s.offer(v, d, static_cast<std::int32_t>(i), -1)) push(v, d);
    };
    seed(c.x, c.y);
    for (const Offset& o : kNeighbours) {
      const int x = c.x + o.dx;
      const int y = c.y + o.dy;
      if (!s.free(x, y)) continue;
      if (o.dx != 0 && o.dy != 0 && !(s.free(c.x + o.dx, c.y) && s.free(c.x, c.y + o.dy))) continue;
      seed(x, y);
    }
  }
}

// Target flags: one bit per cell.
bool flagged(const std::uint64_t* flags, std::size_t i) { return ((flags[i >> 6] >> (i & 63)) & 1u) != 0; }
void setFlag(std::vector<std::uint64_t>& flags, std::size_t i) { flags[i >> 6] |= std::uint64_t{1} << (i & 63); }
// Clears every flag of the word holding i: the flags set are exactly the targets', all cleared.
void clearFlagWord(std::vector<std::uint64_t>& flags, std::size_t i) { flags[i >> 6] = 0; }
std::size_t flagWords(std::size_t cells) { return (cells + 63) / 64; }

// GeodesicStop's bound once every source has its nearest target distance (any unit).
double stopLimit(std::span<const float> nearest, double factor, double margin) {
  double limit = 0.0;
  for (const float d : nearest) limit = std::max(limit, factor * static_cast<double>(d) + margin);
  return limit;
}

}  // namespace

// The Octile search (octile_kernel.hpp describes the keys and the bucket queue).
namespace detail::octile {

void growQueue(Queue& q, std::int64_t bucket, std::size_t need) {
  std::vector<std::int32_t>& v = q.storage[bucket & 3];
  v.resize(std::max<std::size_t>(std::max(2 * v.size(), need), 1024));
  q.data[bucket & 3] = v.data();
  q.capacity[bucket & 3] = v.size();
}

void finishStopBucket(StopRule& rule, const std::uint64_t* keys, const int* order, std::size_t from,
                      std::size_t to) {
  for (std::size_t i = from; i < to; ++i) {
    const int u = order[i];
    if (!flagged(rule.flags, static_cast<std::size_t>(u))) continue;
    const auto own = static_cast<std::size_t>((keys[u] >> 8) & 0xFFFFFFu);
    if (u == rule.source_cells[own]) continue;
    const float d = floatOf(distanceBits(keys[u]));
    if (rule.nearest[own] == kInf) --rule.missing;
    rule.nearest[own] = std::min(rule.nearest[own], d);
  }
  if (rule.missing == 0)
    rule.limit = stopLimit({rule.nearest, rule.source_count}, rule.factor, rule.margin);
}

namespace {

// The queue on the scratch's four slots, all empty.
Queue emptyQueue(std::vector<std::int32_t> (&slots)[4]) {
  Queue q{slots, {}, {}, {0, 0, 0, 0}};
  for (int i = 0; i < 4; ++i) {
    q.data[i] = slots[i].data();
    q.capacity[i] = slots[i].size();
  }
  return q;
}

void fillKeys(const Grid<std::uint8_t>& trav, const Padding& pad, std::uint64_t* keys) {
  const int w = trav.width();
  const int h = trav.height();
  const std::ptrdiff_t W = pad.W;
  std::fill(keys, keys + W, kBlocked);
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* t = trav.data() + static_cast<std::ptrdiff_t>(y) * w;
    std::uint64_t* row = keys + (y + 1) * W;
    row[0] = kBlocked;
    for (int x = 0; x < w; ++x) row[x + 1] = t[x] != 0 ? kUnreached : kBlocked;
    row[W - 1] = kBlocked;
  }
  std::fill(keys + (h + 1) * W, keys + (h + 2) * W, kBlocked);
}

void seed(std::uint64_t* keys, Queue& q, const Padding& pad, const GridGeometry& geometry,
          std::span<const Vec2> sources) {
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const Vec2 p = geometry.toGridUnits(sources[i]);
    const Cell c = geometry.cellAt(sources[i]);
    assert(geometry.contains(c) && "source outside the grid");
    const std::ptrdiff_t cu = paddedIndex(pad, c.x, c.y);
    assert(keys[cu] != kBlocked && "source on a non-traversable cell");
    const std::uint64_t owner_and_code = (std::uint64_t{i} << 8) | kSeedCode;
    for (int k = -1; k < 8; ++k) {
      const Offset o = k < 0 ? Offset{0, 0, 0.0f} : kNeighbours[k];
      const std::ptrdiff_t v = cu + o.dy * pad.W + o.dx;
      if (keys[v] == kBlocked) continue;
      if (o.dx != 0 && o.dy != 0 &&
          (keys[cu + o.dx] == kBlocked || keys[cu + o.dy * pad.W] == kBlocked))
        continue;
      const int x = c.x + o.dx;
      const int y = c.y + o.dy;
      const float d = static_cast<float>(std::hypot(x + 0.5 - p.x, y + 0.5 - p.y));
      const std::uint64_t key = keyOf(d, owner_and_code);
      if (key >= keys[v]) continue;
      const auto bucket = static_cast<std::int64_t>(d);
      // Queued already when the old distance lies in the same bucket.
      const bool queued = keys[v] != kUnreached &&
                          static_cast<std::int64_t>(floatOf(distanceBits(keys[v]))) == bucket;
      keys[v] = key;
      if (!queued) {
        reserve(q, bucket, 1);
        slotOf(q, bucket)[tailOf(q, bucket)++] = static_cast<std::int32_t>(v);
      }
    }
  }
}

// Makes keys encode `trav` (blocked / unreached) again. The previous call restored every key it
// touched, so only cells whose mask byte changed since then need rewriting; 8 bytes are compared
// at a time because on a running exploration almost nothing changes between calls.
void syncKeys(const Grid<std::uint8_t>& trav, const Padding& pad, GeodesicBuffers& s) {
  const int w = trav.width();
  const int h = trav.height();
  const auto n = static_cast<std::size_t>(trav.size());
  const std::size_t padded = static_cast<std::size_t>(w + 2) * static_cast<std::size_t>(h + 2);
  if (s.keys_width != w || s.keys_height != h || s.keys.size() < padded ||
      s.keys_mask.size() != n) {
    if (s.keys.size() < padded) s.keys.resize(padded);
    fillKeys(trav, pad, s.keys.data());
    s.keys_mask.assign(trav.data(), trav.data() + n);
    s.keys_width = w;
    s.keys_height = h;
    return;
  }
  const std::uint8_t* now = trav.data();
  std::uint8_t* before = s.keys_mask.data();
  std::uint64_t* keys = s.keys.data();
  for (std::size_t i = 0; i < n; i += 8) {
    const std::size_t end = std::min(n, i + 8);
    if (end - i == 8) {
      std::uint64_t a;
      std::uint64_t b;
      std::memcpy(&a, now + i, 8);
      std::memcpy(&b, before + i, 8);
      if (a == b) continue;
    }
    for (std::size_t j = i; j < end; ++j) {
      if (now[j] == before[j]) continue;
      before[j] = now[j];
      const auto q = static_cast<std::ptrdiff_t>(j);
      keys[q + pad.W + 1 + 2 * (q / w)] = now[j] != 0 ? kUnreached : kBlocked;
    }
  }
}

// Cells touched by a search are traversable: their keys go back to "unreached".
void restoreKeys(std::uint64_t* keys, std::span<const int> cells) {
  for (const int u : cells) keys[u] = kUnreached;
}

// Every cell from the keys, one sequential pass, which also turns every traversable cell's key
// back into "unreached" for the next call.
void unpackAll(bool vector_unpack, std::uint64_t* keys, const Padding& pad, int h,
               const Unpacker& u, GeodesicField& out) {
  float* dist = out.distance.data();
  std::int16_t* owner = out.owner.data();
  std::uint8_t* parent_move = out.parent_move.data();
  for (int y = 0; y < h; ++y) {
    std::uint64_t* row = keys + paddedIndex(pad, 0, y);
    const int base = y * pad.w;
    int first = 0;
#if DC_GEODESIC_VECTOR_KERNELS
    if (vector_unpack) first = avx512::unpackRow(row, pad.w, base, u, dist, owner, parent_move);
#endif
    (void)vector_unpack;
    for (int x = first; x < pad.w; ++x) {
      const std::uint64_t k = row[x];
      unpackKey(u, k, base + x, dist, owner, parent_move);
      row[x] = k == kBlocked ? kBlocked : kUnreached;
    }
  }
}

// How run writes the field: as cells settle, with the other cells cleared first, or by one pass
// over the keys after the search.
struct FieldPlan {
  bool write_as_settled;
  SearchMode mode;
  std::size_t sparse_limit;  // fewer settled cells than this: restore their keys one by one
};

// Fields on grids that stay in cache, and fields following a small one (likely small again), are
// written cell by cell as cells settle; every other cell must hold the unreached values first,
// and after a small field the previous order says which cells those are. Large fields are
// written by one sequential pass over the keys after the search instead, which beats scattered
// writes along the wavefront. Both give the same grids.
FieldPlan prepareField(GeodesicField& out, int w, int h) {
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  const bool sized = out.distance.width() == w && out.distance.height() == h &&
                     out.owner.width() == w && out.owner.height() == h &&
                     out.parent_move.width() == w && out.parent_move.height() == h;
  const std::size_t sparse_limit = n / 4;
  const bool was_sparse = sized && out.order.size() < sparse_limit;
  const bool write_as_settled = n <= detail::kCachedGridCells || was_sparse;
  if (!sized) {
    out.distance.reset(w, h, kInf);
    out.owner.reset(w, h, -1);
    out.parent_move.reset(w, h, GeodesicField::kNotReached);
    out.pivot = {};  // an AnyAngle field's
  } else if (was_sparse) {
    for (const int q : out.order) {
      out.distance[q] = kInf;
      out.owner[q] = -1;
      out.parent_move[q] = GeodesicField::kNotReached;
    }
  } else if (write_as_settled) {
    std::fill(out.distance.begin(), out.distance.end(), kInf);
    std::fill(out.owner.begin(), out.owner.end(), -1);
    std::fill(out.parent_move.begin(), out.parent_move.end(), GeodesicField::kNotReached);
  }
  // Grids that stay in cache gain nothing from prefetching.
  const bool prefetch = n > detail::kCachedGridCells;
  const SearchMode mode = !write_as_settled ? SearchMode::KeysOnly
                          : prefetch        ? SearchMode::WriteAsSettledPrefetched
                                            : SearchMode::WriteAsSettled;
  return {write_as_settled, mode, sparse_limit};
}

// The stop rule of `stop` (none when it has no targets), with the target flags set in `scratch`.
StopRule stopRuleFor(const GeodesicStop& stop, const GridGeometry& geometry,
                     std::span<const Vec2> sources, const Padding& pad, GeodesicBuffers& scratch) {
  StopRule rule;
  if (stop.targets.empty() || sources.empty()) return rule;
  assert(stop.factor >= 1.0 && stop.margin >= 0.0);
  const int w = geometry.width;
  const int h = geometry.height;
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  const std::size_t padded = static_cast<std::size_t>(w + 2) * static_cast<std::size_t>(h + 2);
  if (scratch.target_flags.size() < flagWords(padded)) scratch.target_flags.resize(flagWords(padded), 0);
  for (const int t : stop.targets) {
    assert(t >= 0 && static_cast<std::size_t>(t) < n);
    setFlag(scratch.target_flags, static_cast<std::size_t>(paddedIndex(pad, t % w, t / w)));
  }
  scratch.nearest_target.assign(sources.size(), kInf);
  scratch.source_cells.resize(sources.size());
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const Cell c = geometry.cellAt(sources[i]);
    scratch.source_cells[i] = static_cast<int>(paddedIndex(pad, c.x, c.y));
  }
  rule.flags = scratch.target_flags.data();
  rule.nearest = scratch.nearest_target.data();
  rule.source_cells = scratch.source_cells.data();
  rule.source_count = sources.size();
  rule.missing = sources.size();
  rule.factor = stop.factor;
  rule.margin = stop.margin / geometry.resolution;
  return rule;
}

// The target flags stopRuleFor set, cleared for the next call.
void clearTargetFlags(const GeodesicStop& stop, const Padding& pad, GeodesicBuffers& scratch) {
  for (const int t : stop.targets)
    clearFlagWord(scratch.target_flags, static_cast<std::size_t>(paddedIndex(pad, t % pad.w, t / pad.w)));
}

SearchResult searchOn(SearchKernel kernel, SearchMode mode, std::uint64_t* keys, Queue& q,
                      const Padding& pad, int* order, const FieldWriter& out, StopRule& stop) {
#if DC_GEODESIC_VECTOR_KERNELS
  if (kernel == SearchKernel::Avx512) return avx512::search(mode, keys, q, pad, order, out, stop);
  if (kernel == SearchKernel::Avx2) return avx2::search(mode, keys, q, pad, order, out, stop);
#endif
  (void)kernel;
  return portable::search(mode, keys, q, pad, order, out, stop);
}

// After a search that wrote the field: the keys go back to "unreached", many touched cells by one
// sequential refill, which beats restoring them in settle order, and a stopped search's queued
// cells too.
void restoreKeysAfter(const SearchResult& found, std::span<const int> settled, Queue& q,
                      const FieldPlan& plan, const Grid<std::uint8_t>& traversable,
                      const Padding& pad, std::uint64_t* keys) {
  if (found.settled < plan.sparse_limit) {
    restoreKeys(keys, settled);
  } else {
    fillKeys(traversable, pad, keys);
  }
  if (found.stop_bucket >= 0) {
    for (std::int64_t b = found.stop_bucket; b < found.stop_bucket + 3; ++b)
      restoreKeys(keys, std::span<const int>(slotOf(q, b), tailOf(q, b)));
  }
}

// The field's settle order in grid indices, from the search's padded indices in the same buffer:
// the search writes its order into the field's (whose previous contents prepareField has used by
// then), which saves a grid-sized buffer, 4 bytes per cell, for one sequential pass over the
// settled cells.
void unpadOrder(std::span<int> order, bool vector_unpack, const Padding& pad) {
  std::size_t first = 0;
#if DC_GEODESIC_VECTOR_KERNELS
  if (vector_unpack) first = avx512::unpadAll(pad, order.data(), order.size(), order.data());
#endif
  (void)vector_unpack;
  for (std::size_t i = first; i < order.size(); ++i) order[i] = unpad(pad, order[i]);
}

// After a search that left the field in the keys: one pass writes the field and restores every
// key.
void unpackField(const SearchResult& found, bool vector_unpack, std::uint64_t* keys,
                 const Padding& pad, int h, float res, GeodesicField& out) {
  const std::uint32_t below =
      found.stop_bucket < 0 ? ~std::uint32_t{0} : bitsOf(static_cast<float>(found.stop_bucket));
  unpackAll(vector_unpack, keys, pad, h, Unpacker{res, below}, out);
}

void run(const Grid<std::uint8_t>& traversable, const GridGeometry& geometry,
         std::span<const Vec2> sources, const GeodesicStop& stop, GeodesicField& out,
         GeodesicScratch& scratch_handle) {
  static_assert(kMaxGeodesicSources < kMaxSources, "owners must fit the keys' owner bits");
  GeodesicBuffers& scratch = GeodesicScratchAccess::of(scratch_handle);
  const int w = geometry.width;
  const int h = geometry.height;
  const Padding pad{w + 2, w, 1.0 / static_cast<double>(w + 2)};
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  syncKeys(traversable, pad, scratch);
  std::uint64_t* keys = scratch.keys.data();
  const FieldPlan plan = prepareField(out, w, h);
  StopRule rule = stopRuleFor(stop, geometry, sources, pad, scratch);

  Queue q = emptyQueue(scratch.buckets);
  seed(keys, q, pad, geometry, sources);
  out.order.resize(n);  // leaves the cells unwritten (DefaultInitAllocator)
  int* order = out.order.data();
  const auto res = static_cast<float>(geometry.resolution);
  const FieldWriter writer{Unpacker{res, ~std::uint32_t{0}}, out.distance.data(),
                           out.owner.data(), out.parent_move.data()};
  const SearchKernel kernel = resolveSearchKernel(scratch_handle.kernel);
  const SearchResult found = searchOn(kernel, plan.mode, keys, q, pad, order, writer, rule);
  const std::span<const int> settled(order, found.settled);
  // The vector unpack passes need AVX-512.
  const bool vector_unpack = kernel == SearchKernel::Avx512;
  if (plan.write_as_settled) {
    restoreKeysAfter(found, settled, q, plan, traversable, pad, keys);
  } else {
    unpackField(found, vector_unpack, keys, pad, h, res, out);
  }
  out.order.resize(found.settled);
  unpadOrder(out.order, vector_unpack, pad);
  if (rule.flags != nullptr) clearTargetFlags(stop, pad, scratch);
  out.complete = found.stop_bucket < 0;
  out.reach = out.complete ? kInf : static_cast<float>(found.stop_bucket) * res;
}

}  // namespace
}  // namespace detail::octile

namespace {

// Any-angle search (Theta*-style, multi-source): a binary heap because the straight-segment
// candidates have arbitrary lengths.
// Returns the distance [grid units] of the first cell left unsettled by `stop`, or +inf.
float runAnyAngle(Search& s, GeodesicField& out, GeodesicBuffers& scratch,
                  const GridGeometry& geometry, std::span<const Vec2> sources,
                  const GeodesicStop& stop) {
  auto& heap = scratch.heap;
  heap.clear();
  auto later = [](const GeodesicBuffers::HeapEntry& a, const GeodesicBuffers::HeapEntry& b) {
    return a.distance > b.distance || (a.distance == b.distance && a.cell > b.cell);
  };
  auto push = [&](int v, float d) {
    heap.push_back({d, v});
    std::push_heap(heap.begin(), heap.end(), later);
  };
  seedSources(s, geometry, sources, push);

  const Grid<std::uint8_t>& blocking = scratch.blocking;
  std::uint8_t* settled = scratch.settled.data();
  const int w = s.w;
  // Heap order is exact, so the first target popped for a source is its nearest one.
  const bool stopping = !stop.targets.empty() && !sources.empty();
  std::size_t missing = sources.size();
  double limit = std::numeric_limits<double>::infinity();
  if (stopping) {
    scratch.nearest_target.assign(sources.size(), kInf);
    scratch.source_cells.resize(sources.size());
    for (std::size_t i = 0; i < sources.size(); ++i)
      scratch.source_cells[i] = geometry.index(geometry.cellAt(sources[i]));
  }
  const double margin = stop.margin / geometry.resolution;
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), later);
    const auto top = heap.back();
    heap.pop_back();
    const int u = top.cell;
    if (settled[u] || top.distance != s.dist[u]) continue;
    if (static_cast<double>(top.distance) > limit) {
      // Everything still queued is tentative: report it unreached.
      heap.push_back(top);
      for (const auto& e : heap) {
        if (settled[e.cell]) continue;
        s.dist[e.cell] = kInf;
        s.owner[e.cell] = -1;
        s.pivot[e.cell] = -1;
      }
      heap.clear();
      return top.distance;
    }
    settled[u] = 1;
    out.order.push_back(u);
    if (stopping && missing > 0 && flagged(scratch.target_flags.data(), static_cast<std::size_t>(u))) {
      const auto own = static_cast<std::size_t>(s.owner[u]);
      if (u != scratch.source_cells[own] && scratch.nearest_target[own] == kInf) {
        scratch.nearest_target[own] = top.distance;
        if (--missing == 0) limit = stopLimit(scratch.nearest_target, stop.factor, margin);
      }
    }
    const int x = u % w;
    const int y = u / w;
    const std::int32_t own = s.owner[u];
    const std::int32_t pu = s.pivot[u];
    const Vec2 pivot = pu < 0 ? geometry.toGridUnits(sources[static_cast<std::size_t>(own)])
                              : Vec2{pu % w + 0.5, pu / w + 0.5};
    const double d_pivot = pu < 0 ? 0.0 : static_cast<double>(s.dist[pu]);
    for (const Offset& o : kNeighbours) {
      const int vx = x + o.dx;
      const int vy = y + o.dy;
      if (!s.free(vx, vy)) continue;
      if (o.dx != 0 && o.dy != 0 && !(s.free(x + o.dx, y) && s.free(x, y + o.dy))) continue;
      const int v = vy * w + vx;
      if (settled[v]) continue;
      const Vec2 cv{vx + 0.5, vy + 0.5};
      if (segmentClear(blocking, pivot, cv)) {
        const float cand = static_cast<float>(d_pivot + distance(pivot, cv));
        const bool improves = cand < s.dist[v];
        if (s.offer(v, cand, own, pu) && improves) push(v, cand);
      } else {
        const float cand = s.dist[u] + o.cost;
        const bool improves = cand < s.dist[v];
        if (s.offer(v, cand, own, u) && improves) push(v, cand);
      }
    }
  }
  return kInf;
}

}  // namespace

SearchKernel resolveSearchKernel(SearchKernel requested) {
#if DC_GEODESIC_VECTOR_KERNELS
  static const bool avx512 =
      __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
      __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq");
  static const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("popcnt");
  switch (requested) {
    case SearchKernel::Fastest:
      return avx512 ? SearchKernel::Avx512 : avx2 ? SearchKernel::Avx2 : SearchKernel::Portable;
    case SearchKernel::Avx512:
      return avx512 ? SearchKernel::Avx512 : SearchKernel::Portable;
    case SearchKernel::Avx2:
      return avx2 ? SearchKernel::Avx2 : SearchKernel::Portable;
    case SearchKernel::Portable:
      break;
  }
#else
  (void)requested;
#endif
  return SearchKernel::Portable;
}

const char* toString(SearchKernel kernel) {
  switch (kernel) {
    case SearchKernel::Fastest:
      return "fastest";
    case SearchKernel::Avx512:
      return "avx512";
    case SearchKernel::Avx2:
      return "avx2";
    case SearchKernel::Portable:
      break;
  }
  return "portable";
}

void computeGeodesicField(const Grid<std::uint8_t>& traversable, const GridGeometry& geometry,
                          std::span<const Vec2> sources, DistanceMode mode, GeodesicField& out,
                          GeodesicScratch& scratch_handle, const GeodesicStop& stop) {
  assert(traversable.width() == geometry.width && traversable.height() == geometry.height);
  assert(sources.size() <= static_cast<std::size_t>(kMaxGeodesicSources) && "too many sources");
  const int w = geometry.width;
  const int h = geometry.height;
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  out.mode = mode;
  out.geometry = geometry;
  if (mode == DistanceMode::Octile) {
    detail::octile::run(traversable, geometry, sources, stop, out, scratch_handle);
    return;
  }
  GeodesicBuffers& scratch = GeodesicScratchAccess::of(scratch_handle);

  out.distance.reset(w, h, kInf);
  out.owner.reset(w, h, -1);
  out.pivot.reset(w, h, -1);
  out.parent_move = {};  // an Octile field's
  out.order.clear();
  out.order.reserve(n);
  scratch.settled.assign(n, 0);
  scratch.blocking.reset(w, h, 0);
  for (std::size_t i = 0; i < n; ++i)
    scratch.blocking.data()[i] = traversable.data()[i] != 0 ? 0 : 1;
  scratch.heap.reserve(n);
  if (scratch.target_flags.size() < flagWords(n)) scratch.target_flags.resize(flagWords(n), 0);
  for (const int t : stop.targets) setFlag(scratch.target_flags, static_cast<std::size_t>(t));
  Search s{traversable, w, h, out.distance.data(), out.owner.data(), out.pivot.data()};
  const float unsettled = runAnyAngle(s, out, scratch, geometry, sources, stop);
  for (const int t : stop.targets) clearFlagWord(scratch.target_flags, static_cast<std::size_t>(t));

  // One sequential (vectorisable) pass; infinity stays infinity.
  const float res = static_cast<float>(geometry.resolution);
  float* dist = out.distance.data();
  for (std::size_t i = 0; i < n; ++i) dist[i] *= res;
  out.complete = unsettled == kInf;
  out.reach = unsettled * res;
}

std::size_t memoryBytes(const GeodesicField& field) {
  return field.distance.capacityBytes() + field.owner.capacityBytes() +
         field.parent_move.capacityBytes() + field.pivot.capacityBytes() +
         capacityBytes(field.order);
}

std::size_t estimateFieldBytes(const GridGeometry& geometry, DistanceMode mode) {
  const auto n = static_cast<std::size_t>(geometry.cellCount());
  const std::size_t parent = mode == DistanceMode::AnyAngle ? sizeof(std::int32_t) : sizeof(std::uint8_t);
  return n * (sizeof(float) + sizeof(std::int16_t) + parent + sizeof(int));
}

std::size_t GeodesicScratch::memoryBytes() const {
  const Buffers& b = buffers_;
  std::size_t bytes = capacityBytes(b.settled) + capacityBytes(b.keys) +
                      capacityBytes(b.keys_mask) +
                      capacityBytes(b.target_flags) +
                      capacityBytes(b.nearest_target) + capacityBytes(b.source_cells) +
                      capacityBytes(b.heap) + b.blocking.capacityBytes();
  for (const auto& bucket : b.buckets) bytes += capacityBytes(bucket);
  return bytes;
}

std::size_t GeodesicScratch::estimateMemoryBytes(const GridGeometry& geometry, DistanceMode mode) {
  const auto w = static_cast<std::size_t>(geometry.width);
  const auto h = static_cast<std::size_t>(geometry.height);
  const std::size_t n = w * h;
  const std::size_t padded = (w + 2) * (h + 2);
  if (mode == DistanceMode::AnyAngle) {
    // settled flags, blocking mask, target flags (a bit per cell), and a heap reserved for
    // every cell
    return 2 * n + flagWords(n) * sizeof(std::uint64_t) + n * sizeof(Buffers::HeapEntry);
  }
  const std::size_t bucket = std::max<std::size_t>(16 * (w + h), 1024);
  // keys, target flags (a bit per cell), the mask copy
  return padded * sizeof(std::uint64_t) + flagWords(padded) * sizeof(std::uint64_t) + n +
         4 * bucket * sizeof(std::int32_t);
}

}  // namespace dc
