#include "discoverage/core/geodesic.hpp"

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define DC_X86_VECTOR_KERNELS 1
#include <immintrin.h>
#else
#define DC_X86_VECTOR_KERNELS 0
#endif

#include "cached_grid.hpp"
#include "discoverage/core/line_of_sight.hpp"

namespace dc {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kSqrt2 = 1.41421356237309505f;

struct Offset {
  int dx;
  int dy;
  float cost;  // grid units
};
// Orthogonal first, then diagonals; a diagonal at index 4+i passes orthogonals listed in kDiagSides.
constexpr Offset kNeighbours[8] = {{1, 0, 1.0f},     {-1, 0, 1.0f},     {0, 1, 1.0f},
                                   {0, -1, 1.0f},    {1, 1, kSqrt2},    {-1, 1, kSqrt2},
                                   {1, -1, kSqrt2},  {-1, -1, kSqrt2}};

// Internally every distance is in grid units (res = 1) so that bucket indices are exact floors;
// the field is scaled to metres once at the end.
struct Search {
  const Grid<std::uint8_t>& trav;
  int w;
  int h;
  float* dist;
  std::int32_t* owner;
  std::int32_t* parent;

  bool free(int x, int y) const {
    return x >= 0 && y >= 0 && x < w && y < h && trav[y * w + x] != 0;
  }
  // Update rule shared by seeding and relaxation: strictly shorter wins, equal distance goes to the
  // lower source index.
  bool offer(int v, float cand, std::int32_t own, std::int32_t par) {
    if (cand < dist[v] || (cand == dist[v] && own < owner[v])) {
      dist[v] = cand;
      owner[v] = own;
      parent[v] = par;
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

// GeodesicStop's bound once every source has its nearest target distance (any unit).
double stopLimit(std::span<const float> nearest, double factor, double margin) {
  double limit = 0.0;
  for (const float d : nearest) limit = std::max(limit, factor * static_cast<double>(d) + margin);
  return limit;
}

// Octile search on a padded working grid of 64-bit keys, one per cell, with a 1-cell border:
//   key = float bits of the distance [grid units] << 32 | owner << 8 | code,
//   code 1 = seed (parent -1), 2 + k = reached by move kNeighbours[k], kBlocked = 0 for blocked and
//   border cells, kUnreached = all ones.
// Distances are >= 0, so their float bits order like the values and one unsigned comparison of
// keys is the whole update rule: shorter wins, then the lower source index, then (irrelevant to the
// contract) the lower code, so a seed keeps parent -1 against an equal relaxation. A relaxation is
// a branchless min store; blocked neighbours hold the minimum key and never change, and a diagonal
// whose corner is blocked offers the maximum key, so the loop needs no masks or bounds checks.
//
// Bucket queue: edge costs are 1 and sqrt(2) grid units, so a bucket queue with bucket width 1 (the
// minimum edge cost) is exact: when bucket B = [B, B+1) is the lowest non-empty one, every
// tentative distance elsewhere is >= B and any relaxation adds >= 1, so nothing can improve a cell
// in bucket B any more; all of them are final and can be settled in any order. A relaxation from
// bucket B lands in bucket B + 1 (orthogonal) or B + 1 / B + 2 (diagonal), seeds lie below 2.13, so
// at most three buckets are live at once and four circular slots suffice.
// A cell is queued only when its distance moves to a different bucket, so it appears at most once
// per bucket; an entry is stale when the cell has since moved to a lower (already settled) bucket,
// which the pop detects from the key alone (no settled flags). Pushes are branchless: the cell is
// always written at the slot's tail and the tail advances only when the push is real.
namespace octile {

constexpr std::uint64_t kBlocked = 0;
constexpr std::uint64_t kUnreached = ~std::uint64_t{0};
constexpr std::uint64_t kSeedCode = 1;
constexpr std::uint64_t kOwnerMask = 0xFFFFFF00u;
constexpr int kMaxSources = 1 << 24;
// Above this a float distance in grid units no longer grows by 1 per orthogonal step.
constexpr std::int64_t kMaxBucket = (std::int64_t{1} << 24) - 4;

inline std::uint32_t bitsOf(float f) { return std::bit_cast<std::uint32_t>(f); }
inline std::uint64_t keyOf(float d, std::uint64_t owner_and_code) {
  return (std::uint64_t{bitsOf(d)} << 32) | owner_and_code;
}
inline std::uint32_t distanceBits(std::uint64_t key) { return static_cast<std::uint32_t>(key >> 32); }

struct Queue {
  std::vector<std::int32_t>* slots;  // 4 circular slots; size() is the capacity
  std::size_t tails[4];

  std::int32_t* data(std::int64_t bucket) { return slots[bucket & 3].data(); }
  std::size_t& tail(std::int64_t bucket) { return tails[bucket & 3]; }
  // Room for `extra` more writes (real or not) at the tail of `bucket`.
  void reserve(std::int64_t bucket, std::size_t extra) {
    auto& v = slots[bucket & 3];
    const std::size_t need = tails[bucket & 3] + extra;
    if (need > v.size()) v.resize(std::max<std::size_t>(std::max(2 * v.size(), need), 1024));
  }
};

// Padded index of cell (x, y) and back; W = width + 2.
struct Padding {
  std::ptrdiff_t W;
  int w;
  double inv_W;
  std::ptrdiff_t at(int x, int y) const { return (y + 1) * W + (x + 1); }
  // (u + 0.5) / W never lies within 0.5 / W of an integer, far beyond double rounding.
  int unpad(std::ptrdiff_t u) const {
    const auto yp = static_cast<std::ptrdiff_t>((static_cast<double>(u) + 0.5) * inv_W);
    return static_cast<int>(u - w - 1 - 2 * yp);
  }
};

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
    const std::ptrdiff_t cu = pad.at(c.x, c.y);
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
                          static_cast<std::int64_t>(std::bit_cast<float>(distanceBits(keys[v]))) == bucket;
      keys[v] = key;
      if (!queued) {
        q.reserve(bucket, 1);
        q.data(bucket)[q.tail(bucket)++] = static_cast<std::int32_t>(v);
      }
    }
  }
}

// GeodesicStop in grid units over padded indices. A source's nearest target is known exactly once
// the bucket holding it is finished: every cell below the bucket's upper edge is settled then.
struct StopRule {
  const std::uint8_t* flags = nullptr;  // padded target flags; null = never stop
  float* nearest = nullptr;             // per source [grid units], +inf until found
  const int* source_cells = nullptr;    // per source, padded index of its own cell
  std::size_t source_count = 0;
  std::size_t missing = 0;              // sources without a target so far
  double factor = 1.0;
  double margin = 0.0;                                     // [grid units]
  double limit = std::numeric_limits<double>::infinity();  // [grid units], once missing == 0

  // Called with the cells of a finished bucket while some source still lacks a target.
  void scan(const std::uint64_t* keys, const int* order, std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < to; ++i) {
      const int u = order[i];
      if (flags[u] == 0) continue;
      const auto own = static_cast<std::size_t>((keys[u] >> 8) & 0xFFFFFFu);
      if (u == source_cells[own]) continue;
      const float d = std::bit_cast<float>(distanceBits(keys[u]));
      if (nearest[own] == kInf) --missing;
      nearest[own] = std::min(nearest[own], d);
    }
    if (missing == 0) limit = stopLimit({nearest, source_count}, factor, margin);
  }
};

struct SearchResult {
  std::size_t settled = 0;
  std::int64_t stop_bucket = -1;  // first bucket left unsettled; -1 = ran to the end
};

// Field values of one key; `reached_below` = distance bits of the first unsettled bucket (a stopped
// search leaves tentative keys behind) or all ones.
struct Unpacker {
  int step[8];  // unpadded parent offset per move code - 2
  float res;
  std::uint32_t reached_below;

  Unpacker(int w, float resolution, std::uint32_t below)
      : step{1, -1, w, -w, w + 1, w - 1, -w + 1, -w - 1}, res(resolution), reached_below(below) {}
  void write(std::uint64_t k, int q, float* dist, std::int32_t* owner, std::int32_t* parent) const {
    const bool reached = k + 1 > 1 && distanceBits(k) < reached_below;  // not blocked/unreached
    const auto move = static_cast<unsigned>(k & 0xFFu) - 2u;
    dist[q] = reached ? std::bit_cast<float>(distanceBits(k)) * res : kInf;
    owner[q] = reached ? static_cast<std::int32_t>((k >> 8) & 0xFFFFFFu) : -1;
    parent[q] = reached && move < 8u ? q - step[move] : -1;
  }
};

// Field values written as cells settle (their keys are final then), so unreached and unsettled
// cells keep the cleared values.
struct FieldWriter {
  Unpacker unpack;
  float* dist;
  std::int32_t* owner;
  std::int32_t* parent;
  int* order;  // unpadded settle order

  FieldWriter(GeodesicField& f, int* unpadded_order, int w, float resolution)
      : unpack(w, resolution, ~std::uint32_t{0}), dist(f.distance.data()), owner(f.owner.data()),
        parent(f.parent.data()), order(unpadded_order) {}
  void write(std::size_t i, int q, std::uint64_t k) const {
    order[i] = q;
    unpack.write(k, q, dist, owner, parent);
  }
};

// Prefetch distance of the search [cells in settle order]; 24 measured best among 6, 8, 12, 16,
// 20, 24, 32, 48 and 64 (computeGeodesicField at 1024^2 and 2048^2, all three maps of
// bench/geodesic_bench.cpp; 20-45 % faster than 8, which was best when only the middle column
// was prefetched).
constexpr std::size_t kPrefetchAhead = 24;

// Per-bucket constants of the relaxations from bucket `cur`.
struct BucketLimits {
  std::uint32_t cur_bits;  // distance bits of the bucket's lower edge
  // Keys at or above these have their distance in bucket cur + 2 / cur + 3 or later.
  std::uint64_t b2_key;
  std::uint64_t b3_key;
  float two;  // cur + 2: diagonal offers below it land in cur + 1

  static BucketLimits of(std::int64_t cur) {
    return {bitsOf(static_cast<float>(cur)),
            std::uint64_t{bitsOf(static_cast<float>(cur + 2))} << 32,
            std::uint64_t{bitsOf(static_cast<float>(cur + 3))} << 32, static_cast<float>(cur + 2)};
  }
};

// The two queues relaxations push to (buckets cur + 1 and cur + 2) and their tails.
struct Tails {
  std::int32_t* q1;
  std::int32_t* q2;
  std::size_t t1;
  std::size_t t2;
};

// Queue entries a kernel may write beyond a tail (unused ones are overwritten by later pushes).
constexpr std::size_t kQueueSlack = 8;

// What a settled cell with key `ku` offers its neighbours: the orthogonal and diagonal distances
// [grid units], its owner bits, and whether the diagonal offers land in bucket cur + 1.
struct Offers {
  float ortho;
  float diag;
  std::uint64_t owner;
  bool near;
};
inline Offers offersOf(std::uint64_t ku, const BucketLimits& b) {
  const float du = std::bit_cast<float>(distanceBits(ku));
  const float dd = du + kSqrt2;
  return {du + 1.0f, dd, ku & kOwnerMask, dd < b.two};
}

// A real push needs the old distance to lie in a later bucket than the offer's: cur + 1 for
// orthogonal offers, cur + 1 or cur + 2 for diagonal ones. Pushes are branchless: the cell is
// always written at the tail, and the tail advances only when the push is real.
namespace portable {

struct Relax {
  std::uint64_t* keys;
  std::ptrdiff_t W;

  Relax(std::uint64_t* k, std::ptrdiff_t padded_width) : keys(k), W(padded_width) {}
  [[gnu::always_inline]] void cell(std::ptrdiff_t u, std::uint64_t ku, const BucketLimits& b,
                                   Tails& t) const {
    const Offers o = offersOf(ku, b);
    const std::uint64_t kE = keys[u + 1];
    const std::uint64_t kW = keys[u - 1];
    const std::uint64_t kN = keys[u + W];
    const std::uint64_t kS = keys[u - W];
    const std::uint64_t ko = keyOf(o.ortho, o.owner);
    std::int32_t* const q1 = t.q1;
    std::size_t t1 = t.t1;
    auto ortho = [&](std::ptrdiff_t v, std::uint64_t kv, std::uint64_t code) {
      keys[v] = std::min(ko | code, kv);
      q1[t1] = static_cast<std::int32_t>(v);
      t1 += kv >= b.b2_key;  // blocked (key 0) never qualifies
    };
    ortho(u + 1, kE, 2);
    ortho(u - 1, kW, 3);
    ortho(u + W, kN, 4);
    ortho(u - W, kS, 5);

    const bool near = o.near;
    std::int32_t* const qd = near ? q1 : t.q2;
    std::size_t td = near ? t1 : t.t2;
    // A push needs kv > limit; a diagonal whose corner is blocked offers all ones and may not
    // push, so its limit is all ones too.
    const std::uint64_t limit = (near ? b.b2_key : b.b3_key) - 1;
    const std::uint64_t kd = keyOf(o.diag, o.owner);
    const std::uint64_t cE = std::uint64_t{kE == kBlocked};
    const std::uint64_t cW = std::uint64_t{kW == kBlocked};
    const std::uint64_t cN = std::uint64_t{kN == kBlocked};
    const std::uint64_t cS = std::uint64_t{kS == kBlocked};
    auto diag = [&](std::ptrdiff_t v, std::uint64_t closed, std::uint64_t code) {
      const std::uint64_t kv = keys[v];
      keys[v] = std::min((kd | code) | (std::uint64_t{0} - closed), kv);
      qd[td] = static_cast<std::int32_t>(v);
      td += kv > (limit | (std::uint64_t{0} - closed));
    };
    diag(u + W + 1, cE | cN, 6);
    diag(u + W - 1, cW | cN, 7);
    diag(u - W + 1, cE | cS, 8);
    diag(u - W - 1, cW | cS, 9);
    if (near) {
      t.t1 = td;
    } else {
      t.t1 = t1;
      t.t2 = td;
    }
  }
};

#include "octile_search.inl"

}  // namespace portable

#if DC_X86_VECTOR_KERNELS
// The vector kernels work on eight lanes in the portable order: E, W, N, S (bits 0-3), then NE,
// NW, SE, SW (bits 4-7).

// Diagonal lanes whose move cuts a blocked corner, for each mask of blocked orthogonal lanes.
constexpr std::uint8_t kClosedDiagonals[16] = {0x00, 0x50, 0xA0, 0xF0, 0x30, 0x70, 0xB0, 0xF0,
                                               0xC0, 0xD0, 0xE0, 0xF0, 0xF0, 0xF0, 0xF0, 0xF0};

// The lanes whose offers land in bucket cur + 2: the diagonal ones when offersOf says they are not
// near, else none; every other lane's offer lands in cur + 1. A mask, not a branch: `near` is
// close to a coin toss from one cell to the next.
inline unsigned farLanes(bool near) {
  return 0xF0u & (0u - static_cast<unsigned>(!near));
}

// The vector kernels' relaxed keys back to the grid, in their lane order (E, W, N, S, NE, NW, SE,
// SW), one store each: wider stores that straddle cells would defeat store-to-load forwarding into
// the next cell's loads.
inline void storeNeighbourKeys(std::uint64_t* keys, std::ptrdiff_t u, std::ptrdiff_t W,
                               const std::uint64_t* k) {
  keys[u + 1] = k[0];
  keys[u - 1] = k[1];
  keys[u + W] = k[2];
  keys[u - W] = k[3];
  keys[u + W + 1] = k[4];
  keys[u + W - 1] = k[5];
  keys[u - W + 1] = k[6];
  keys[u - W - 1] = k[7];
}

// The same relaxation on one 8-lane vector: the eight neighbour keys in the portable order
// (E, W, N, S, NE, NW, SE, SW) are loaded and stored one by one, but offers, minima, corner rules
// and push decisions take one instruction each for all lanes, and the pushed cells are compressed
// into the queues in lane order, so queues, settle order and field equal the portable kernel's.
// (Gathers and scatters measured slower than the scalar loads and stores here.)
#pragma GCC push_options
#pragma GCC target("avx512f,avx512vl,avx512bw,avx512dq")
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"  // GCC 12 AVX-512 headers
#pragma GCC diagnostic ignored "-Wuninitialized"
namespace avx512 {

struct Relax {
  std::uint64_t* keys;
  std::ptrdiff_t W;
  __m256i offsets;  // neighbour offsets per lane
  __m512i codes;    // move code per lane

  Relax(std::uint64_t* k, std::ptrdiff_t padded_width) : keys(k), W(padded_width) {
    const auto w = static_cast<std::int32_t>(padded_width);
    offsets = _mm256_setr_epi32(1, -1, w, -w, w + 1, w - 1, -w + 1, -w - 1);
    codes = _mm512_setr_epi64(2, 3, 4, 5, 6, 7, 8, 9);
  }
  [[gnu::always_inline]] void cell(std::ptrdiff_t u, std::uint64_t ku, const BucketLimits& b,
                                   Tails& t) const {
    const Offers o = offersOf(ku, b);
    const bool near = o.near;
    auto key = [&](std::ptrdiff_t v) { return static_cast<long long>(keys[v]); };
    const __m512i kv =
        _mm512_setr_epi64(key(u + 1), key(u - 1), key(u + W), key(u - W), key(u + W + 1),
                          key(u + W - 1), key(u - W + 1), key(u - W - 1));
    const __mmask8 closed = kClosedDiagonals[_mm512_testn_epi64_mask(kv, kv) & 15u];
    __m512i offer = _mm512_mask_blend_epi64(
        0xF0, _mm512_set1_epi64(static_cast<long long>(keyOf(o.ortho, o.owner))),
        _mm512_set1_epi64(static_cast<long long>(keyOf(o.diag, o.owner))));
    offer = _mm512_mask_mov_epi64(_mm512_or_si512(offer, codes), closed, _mm512_set1_epi64(-1));
    alignas(64) std::uint64_t relaxed[8];
    _mm512_store_si512(relaxed, _mm512_min_epu64(offer, kv));
    storeNeighbourKeys(keys, u, W, relaxed);
    // Push limits: b2_key - 1 for the orthogonal lanes and near diagonals, b3_key - 1 for far
    // ones; closed lanes never push.
    const unsigned far = farLanes(near);
    const __m512i limit = _mm512_mask_blend_epi64(
        static_cast<__mmask8>(far), _mm512_set1_epi64(static_cast<long long>(b.b2_key - 1)),
        _mm512_set1_epi64(static_cast<long long>(b.b3_key - 1)));
    const unsigned push = _mm512_cmpgt_epu64_mask(kv, limit) & ~closed & 0xFFu;
    const auto m1 = static_cast<__mmask8>(push & ~far);
    const auto m2 = static_cast<__mmask8>(push & far);
    const __m256i cells =
        _mm256_add_epi32(_mm256_set1_epi32(static_cast<std::int32_t>(u)), offsets);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(t.q1 + t.t1),
                        _mm256_maskz_compress_epi32(m1, cells));
    t.t1 += static_cast<std::size_t>(__builtin_popcount(m1));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(t.q2 + t.t2),
                        _mm256_maskz_compress_epi32(m2, cells));
    t.t2 += static_cast<std::size_t>(__builtin_popcount(m2));
  }
};

#include "octile_search.inl"

// unpackAll's row pass, eight cells at a time; returns the cells done (a multiple of 8).
inline int unpackRow(std::uint64_t* row, int count, int base, const Unpacker& u, float* dist,
                     std::int32_t* owner, std::int32_t* parent) {
  const __m256i steps = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(u.step));
  const __m256i lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256i below = _mm256_set1_epi32(static_cast<std::int32_t>(u.reached_below));
  const __m256 res = _mm256_set1_ps(u.res);
  const __m256 inf = _mm256_set1_ps(kInf);
  const __m256i none = _mm256_set1_epi32(-1);
  const __m512i zero = _mm512_setzero_si512();
  const __m512i unreached = _mm512_set1_epi64(-1);
  int x = 0;
  for (; x + 8 <= count; x += 8) {
    const __m512i k = _mm512_loadu_si512(row + x);
    const __m256i bits = _mm512_cvtepi64_epi32(_mm512_srli_epi64(k, 32));
    const __mmask8 traversable = _mm512_cmpneq_epu64_mask(k, zero);
    const __mmask8 live = traversable & _mm512_cmpneq_epu64_mask(k, unreached);
    const auto reached = static_cast<__mmask8>(live & _mm256_cmplt_epu32_mask(bits, below));
    _mm256_storeu_ps(dist + base + x,
                     _mm256_mask_mul_ps(inf, reached, _mm256_castsi256_ps(bits), res));
    const __m256i own = _mm512_cvtepi64_epi32(_mm512_srli_epi64(k, 8));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(owner + base + x),
                        _mm256_mask_and_epi32(none, reached, own, _mm256_set1_epi32(0xFFFFFF)));
    const __m256i move = _mm256_sub_epi32(
        _mm256_and_si256(_mm512_cvtepi64_epi32(k), _mm256_set1_epi32(0xFF)), _mm256_set1_epi32(2));
    const auto has_parent =
        static_cast<__mmask8>(reached & _mm256_cmplt_epu32_mask(move, _mm256_set1_epi32(8)));
    const __m256i q = _mm256_add_epi32(_mm256_set1_epi32(base + x), lanes);
    _mm256_storeu_si256(
        reinterpret_cast<__m256i*>(parent + base + x),
        _mm256_mask_sub_epi32(none, has_parent, q, _mm256_permutevar8x32_epi32(steps, move)));
    _mm512_storeu_si512(row + x, _mm512_mask_mov_epi64(zero, traversable, unreached));
  }
  return x;
}

// Padded to grid indices (Padding::unpad), eight at a time; returns the entries done.
inline std::size_t unpadAll(const Padding& pad, const int* padded, std::size_t count, int* out) {
  const __m512d inv_w = _mm512_set1_pd(pad.inv_W);
  const __m512d half = _mm512_set1_pd(0.5);
  const __m256i row_skip = _mm256_set1_epi32(pad.w + 1);
  std::size_t i = 0;
  for (; i + 8 <= count; i += 8) {
    const __m256i u = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(padded + i));
    const __m512d ud = _mm512_cvtepi32_pd(u);
    const __m256i yp = _mm512_cvttpd_epi32(_mm512_mul_pd(_mm512_add_pd(ud, half), inv_w));
    const __m256i x = _mm256_sub_epi32(_mm256_sub_epi32(u, row_skip), _mm256_add_epi32(yp, yp));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + i), x);
  }
  return i;
}

}  // namespace avx512
#pragma GCC pop_options

// The same relaxation with AVX2, which lacks unsigned 64-bit comparisons and compression: keys are
// compared as signed after flipping their top bit, and the pushed cells are gathered in lane order
// by a permutation from a table of all 256 push masks. Two 4-lane halves: orthogonal (E, W, N, S)
// and diagonal (NE, NW, SE, SW).
#pragma GCC push_options
#pragma GCC target("avx2,popcnt")
namespace avx2 {

struct CompressTable {
  alignas(32) std::int32_t lanes[256][8];
  constexpr CompressTable() : lanes{} {
    for (int m = 0; m < 256; ++m) {
      int n = 0;
      for (int b = 0; b < 8; ++b)
        if ((m >> b) & 1) lanes[m][n++] = b;
    }
  }
};
constexpr CompressTable kCompress{};

// Per mask of blocked orthogonal lanes (E, W, N, S), all ones in the closed diagonal lanes.
struct ClosedTable {
  alignas(32) std::int64_t lanes[16][4];
  constexpr ClosedTable() : lanes{} {
    for (int m = 0; m < 16; ++m)
      for (int d = 0; d < 4; ++d) lanes[m][d] = (kClosedDiagonals[m] >> (4 + d)) & 1 ? -1 : 0;
  }
};
constexpr ClosedTable kClosed{};

struct Relax {
  std::uint64_t* keys;
  std::ptrdiff_t W;
  __m256i offsets;  // neighbour offsets per lane, both halves
  __m256i codes_o;  // move codes of the orthogonal lanes
  __m256i codes_d;  // and of the diagonal ones
  __m256i flip;     // top bit: unsigned order as signed order

  Relax(std::uint64_t* k, std::ptrdiff_t padded_width) : keys(k), W(padded_width) {
    const auto w = static_cast<std::int32_t>(padded_width);
    offsets = _mm256_setr_epi32(1, -1, w, -w, w + 1, w - 1, -w + 1, -w - 1);
    codes_o = _mm256_setr_epi64x(2, 3, 4, 5);
    codes_d = _mm256_setr_epi64x(6, 7, 8, 9);
    flip = _mm256_set1_epi64x(std::numeric_limits<long long>::min());
  }
  // a > b as unsigned 64-bit, all ones per lane where true.
  __m256i greater(__m256i a, __m256i b) const {
    return _mm256_cmpgt_epi64(_mm256_xor_si256(a, flip), _mm256_xor_si256(b, flip));
  }
  [[gnu::always_inline]] void cell(std::ptrdiff_t u, std::uint64_t ku, const BucketLimits& b,
                                   Tails& t) const {
    const Offers o = offersOf(ku, b);
    const bool near = o.near;
    auto key = [&](std::ptrdiff_t v) { return static_cast<long long>(keys[v]); };
    const __m256i ko = _mm256_setr_epi64x(key(u + 1), key(u - 1), key(u + W), key(u - W));
    const __m256i kd =
        _mm256_setr_epi64x(key(u + W + 1), key(u + W - 1), key(u - W + 1), key(u - W - 1));
    const int blocked =
        _mm256_movemask_pd(_mm256_castsi256_pd(_mm256_cmpeq_epi64(ko, _mm256_setzero_si256())));
    const __m256i closed =
        _mm256_load_si256(reinterpret_cast<const __m256i*>(kClosed.lanes[blocked]));
    const __m256i offer_o = _mm256_or_si256(
        _mm256_set1_epi64x(static_cast<long long>(keyOf(o.ortho, o.owner))), codes_o);
    const __m256i offer_d = _mm256_or_si256(
        _mm256_or_si256(_mm256_set1_epi64x(static_cast<long long>(keyOf(o.diag, o.owner))),
                        codes_d),
        closed);
    auto relaxed = [&](__m256i offer, __m256i kv) {
      return _mm256_castpd_si256(_mm256_blendv_pd(_mm256_castsi256_pd(kv),
                                                  _mm256_castsi256_pd(offer),
                                                  _mm256_castsi256_pd(greater(kv, offer))));
    };
    alignas(32) std::uint64_t out[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(out), relaxed(offer_o, ko));
    _mm256_store_si256(reinterpret_cast<__m256i*>(out + 4), relaxed(offer_d, kd));
    storeNeighbourKeys(keys, u, W, out);
    // Push limits as in the AVX-512 kernel; closed lanes never push.
    const __m256i limit_o = _mm256_set1_epi64x(static_cast<long long>(b.b2_key - 1));
    const __m256i limit_d =
        _mm256_set1_epi64x(static_cast<long long>((near ? b.b2_key : b.b3_key) - 1));
    const auto push_o =
        static_cast<unsigned>(_mm256_movemask_pd(_mm256_castsi256_pd(greater(ko, limit_o))));
    const auto push_d = static_cast<unsigned>(
        _mm256_movemask_pd(_mm256_castsi256_pd(_mm256_andnot_si256(closed, greater(kd, limit_d)))));
    const unsigned far = farLanes(near);
    const unsigned push = push_o | (push_d << 4);
    const unsigned m1 = push & ~far;
    const unsigned m2 = push & far;
    const __m256i cells =
        _mm256_add_epi32(_mm256_set1_epi32(static_cast<std::int32_t>(u)), offsets);
    auto compress = [&](unsigned m) {
      return _mm256_permutevar8x32_epi32(
          cells, _mm256_load_si256(reinterpret_cast<const __m256i*>(kCompress.lanes[m])));
    };
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(t.q1 + t.t1), compress(m1));
    t.t1 += static_cast<std::size_t>(__builtin_popcount(m1));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(t.q2 + t.t2), compress(m2));
    t.t2 += static_cast<std::size_t>(__builtin_popcount(m2));
  }
};

#include "octile_search.inl"

}  // namespace avx2
#pragma GCC pop_options
#pragma GCC diagnostic pop
#endif

template <bool kWriteAsSettled, bool kPrefetch>
SearchResult searchWith(SearchKernel kernel, std::uint64_t* keys, Queue& q, const Padding& pad,
                        int* order, const FieldWriter& out, StopRule& stop) {
#if DC_X86_VECTOR_KERNELS
  if (kernel == SearchKernel::Avx512)
    return avx512::search<kWriteAsSettled, kPrefetch>(keys, q, pad, order, out, stop);
  if (kernel == SearchKernel::Avx2)
    return avx2::search<kWriteAsSettled, kPrefetch>(keys, q, pad, order, out, stop);
#endif
  (void)kernel;
  return portable::search<kWriteAsSettled, kPrefetch>(keys, q, pad, order, out, stop);
}

// Every cell from the keys, one sequential pass, which also turns every traversable cell's key
// back into "unreached" for the next call.
void unpackAll(bool vector_unpack, std::uint64_t* keys, const Padding& pad, int h,
               const Unpacker& u, GeodesicField& out) {
  float* dist = out.distance.data();
  std::int32_t* owner = out.owner.data();
  std::int32_t* parent = out.parent.data();
  for (int y = 0; y < h; ++y) {
    std::uint64_t* row = keys + pad.at(0, y);
    const int base = y * pad.w;
    int first = 0;
#if DC_X86_VECTOR_KERNELS
    if (vector_unpack) first = avx512::unpackRow(row, pad.w, base, u, dist, owner, parent);
#endif
    (void)vector_unpack;
    for (int x = first; x < pad.w; ++x) {
      const std::uint64_t k = row[x];
      u.write(k, base + x, dist, owner, parent);
      row[x] = k == kBlocked ? kBlocked : kUnreached;
    }
  }
}

// Makes keys encode `trav` (blocked / unreached) again. The previous call restored every key it
// touched, so only cells whose mask byte changed since then need rewriting; 8 bytes are compared
// at a time because on a running exploration almost nothing changes between calls.
void syncKeys(const Grid<std::uint8_t>& trav, const Padding& pad, GeodesicScratch& s) {
  const int w = trav.width();
  const int h = trav.height();
  const auto n = static_cast<std::size_t>(trav.size());
  const std::size_t padded = static_cast<std::size_t>(w + 2) * static_cast<std::size_t>(h + 2);
  if (s.keys_width != w || s.keys_height != h || s.keys.size() < padded || s.keys_mask.size() != n) {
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

void run(const Grid<std::uint8_t>& traversable, const GridGeometry& geometry,
         std::span<const Vec2> sources, const GeodesicStop& stop, GeodesicField& out,
         GeodesicScratch& scratch) {
  assert(sources.size() < static_cast<std::size_t>(kMaxSources) && "too many sources");
  const int w = geometry.width;
  const int h = geometry.height;
  const Padding pad{w + 2, w, 1.0 / static_cast<double>(w + 2)};
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  syncKeys(traversable, pad, scratch);
  std::uint64_t* keys = scratch.keys.data();

  // Fields on grids that stay in cache, and fields following a small one (likely small again), are
  // written cell by cell as cells settle; every other cell must hold the unreached values first,
  // and after a small field the previous order says which cells those are. Large fields are
  // written by one sequential pass over the keys after the search instead, which beats scattered
  // writes along the wavefront. Both give the same grids.
  const bool sized = out.distance.width() == w && out.distance.height() == h &&
                     out.owner.width() == w && out.owner.height() == h &&
                     out.parent.width() == w && out.parent.height() == h;
  const std::size_t sparse_limit = n / 4;
  const bool was_sparse = sized && out.order.size() < sparse_limit;
  const bool write_as_settled = n <= detail::kCachedGridCells || was_sparse;
  if (!sized) {
    out.distance.reset(w, h, kInf);
    out.owner.reset(w, h, -1);
    out.parent.reset(w, h, -1);
  } else if (was_sparse) {
    for (const int q : out.order) {
      out.distance[q] = kInf;
      out.owner[q] = -1;
      out.parent[q] = -1;
    }
  } else if (write_as_settled) {
    std::fill(out.distance.begin(), out.distance.end(), kInf);
    std::fill(out.owner.begin(), out.owner.end(), -1);
    std::fill(out.parent.begin(), out.parent.end(), -1);
  }

  StopRule rule;
  if (!stop.targets.empty() && !sources.empty()) {
    assert(stop.factor >= 1.0 && stop.margin >= 0.0);
    const std::size_t padded = static_cast<std::size_t>(w + 2) * static_cast<std::size_t>(h + 2);
    if (scratch.target_flags.size() < padded) scratch.target_flags.resize(padded, 0);
    for (const int t : stop.targets) {
      assert(t >= 0 && static_cast<std::size_t>(t) < n);
      scratch.target_flags[static_cast<std::size_t>(pad.at(t % w, t / w))] = 1;
    }
    scratch.nearest_target.assign(sources.size(), kInf);
    scratch.source_cells.resize(sources.size());
    for (std::size_t i = 0; i < sources.size(); ++i) {
      const Cell c = geometry.cellAt(sources[i]);
      scratch.source_cells[i] = static_cast<int>(pad.at(c.x, c.y));
    }
    rule.flags = scratch.target_flags.data();
    rule.nearest = scratch.nearest_target.data();
    rule.source_cells = scratch.source_cells.data();
    rule.source_count = sources.size();
    rule.missing = sources.size();
    rule.factor = stop.factor;
    rule.margin = stop.margin / geometry.resolution;
  }

  Queue q{scratch.buckets, {0, 0, 0, 0}};
  seed(keys, q, pad, geometry, sources);
  if (scratch.settle_order.size() < n) scratch.settle_order.resize(n);
  if (write_as_settled && scratch.unpadded_order.size() < n) scratch.unpadded_order.resize(n);
  int* order = scratch.settle_order.data();
  const auto res = static_cast<float>(geometry.resolution);
  const FieldWriter writer(out, scratch.unpadded_order.data(), w, res);
  // Grids that stay in cache gain nothing from prefetching.
  const bool prefetch = n > detail::kCachedGridCells;
  const SearchKernel kernel = resolveSearchKernel(scratch.kernel);
  // The vector unpack passes need AVX-512.
  const bool vector_unpack = kernel == SearchKernel::Avx512;
  const SearchResult found =
      write_as_settled
          ? (prefetch ? searchWith<true, true>(kernel, keys, q, pad, order, writer, rule)
                      : searchWith<true, false>(kernel, keys, q, pad, order, writer, rule))
          : searchWith<false, true>(kernel, keys, q, pad, order, writer, rule);
  const std::span<const int> settled(order, found.settled);
  out.order.reserve(n);  // once: the order never needs more, and never reallocates again
  if (write_as_settled) {
    // The field is written; the keys go back to "unreached": many touched cells by one sequential
    // refill, which beats restoring them in settle order.
    if (found.settled < sparse_limit) {
      restoreKeys(keys, settled);
    } else {
      fillKeys(traversable, pad, keys);
    }
    if (found.stop_bucket >= 0) {
      for (std::int64_t b = found.stop_bucket; b < found.stop_bucket + 3; ++b)
        restoreKeys(keys, std::span<const int>(q.data(b), q.tail(b)));
    }
    out.order.assign(scratch.unpadded_order.begin(),
                     scratch.unpadded_order.begin() + static_cast<std::ptrdiff_t>(found.settled));
  } else {
    // One pass writes the field and restores every key.
    const std::uint32_t below =
        found.stop_bucket < 0 ? ~std::uint32_t{0} : bitsOf(static_cast<float>(found.stop_bucket));
    unpackAll(vector_unpack, keys, pad, h, Unpacker(w, res, below), out);
    out.order.resize(found.settled);
    std::size_t first = 0;
#if DC_X86_VECTOR_KERNELS
    if (vector_unpack)
      first = avx512::unpadAll(pad, settled.data(), found.settled, out.order.data());
#endif
    for (std::size_t i = first; i < found.settled; ++i) out.order[i] = pad.unpad(settled[i]);
  }
  if (rule.flags != nullptr) {
    for (const int t : stop.targets) scratch.target_flags[static_cast<std::size_t>(pad.at(t % w, t / w))] = 0;
  }
  out.complete = found.stop_bucket < 0;
  out.reach = out.complete ? kInf : static_cast<float>(found.stop_bucket) * res;
}

}  // namespace octile

// Any-angle search (Theta*-style, multi-source): a binary heap because the straight-segment
// candidates have arbitrary lengths.
// Returns the distance [grid units] of the first cell left unsettled by `stop`, or +inf.
float runAnyAngle(Search& s, GeodesicField& out, GeodesicScratch& scratch,
                  const GridGeometry& geometry, std::span<const Vec2> sources,
                  const GeodesicStop& stop) {
  auto& heap = scratch.heap;
  heap.clear();
  auto later = [](const GeodesicScratch::HeapEntry& a, const GeodesicScratch::HeapEntry& b) {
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
        s.parent[e.cell] = -1;
      }
      heap.clear();
      return top.distance;
    }
    settled[u] = 1;
    out.order.push_back(u);
    if (stopping && missing > 0 && scratch.target_flags[static_cast<std::size_t>(u)] != 0) {
      const auto own = static_cast<std::size_t>(s.owner[u]);
      if (u != scratch.source_cells[own] && scratch.nearest_target[own] == kInf) {
        scratch.nearest_target[own] = top.distance;
        if (--missing == 0) limit = stopLimit(scratch.nearest_target, stop.factor, margin);
      }
    }
    const int x = u % w;
    const int y = u / w;
    const std::int32_t own = s.owner[u];
    const std::int32_t pu = s.parent[u];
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
#if DC_X86_VECTOR_KERNELS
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
                          GeodesicScratch& scratch, const GeodesicStop& stop) {
  assert(traversable.width() == geometry.width && traversable.height() == geometry.height);
  const int w = geometry.width;
  const int h = geometry.height;
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  out.mode = mode;
  out.geometry = geometry;
  if (mode == DistanceMode::Octile) {
    octile::run(traversable, geometry, sources, stop, out, scratch);
    return;
  }

  out.distance.reset(w, h, kInf);
  out.owner.reset(w, h, -1);
  out.parent.reset(w, h, -1);
  out.order.clear();
  out.order.reserve(n);
  scratch.settled.assign(n, 0);
  scratch.blocking.reset(w, h, 0);
  for (std::size_t i = 0; i < n; ++i)
    scratch.blocking.data()[i] = traversable.data()[i] != 0 ? 0 : 1;
  scratch.heap.reserve(n);
  if (scratch.target_flags.size() < n) scratch.target_flags.resize(n, 0);
  for (const int t : stop.targets) scratch.target_flags[static_cast<std::size_t>(t)] = 1;
  Search s{traversable, w, h, out.distance.data(), out.owner.data(), out.parent.data()};
  const float unsettled = runAnyAngle(s, out, scratch, geometry, sources, stop);
  for (const int t : stop.targets) scratch.target_flags[static_cast<std::size_t>(t)] = 0;

  // One sequential (vectorisable) pass; infinity stays infinity.
  const float res = static_cast<float>(geometry.resolution);
  float* dist = out.distance.data();
  for (std::size_t i = 0; i < n; ++i) dist[i] *= res;
  out.complete = unsettled == kInf;
  out.reach = unsettled * res;
}

}  // namespace dc
