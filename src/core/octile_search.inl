// Internal to the Octile geodesic search: the code geodesic.cpp and every search kernel share, the
// bucket loop above all. Each of those files includes this once, and gets a copy of its own in an
// anonymous namespace, compiled for its own instruction set (octile_kernel.hpp says why nothing
// here may have external linkage, and why standard library functions give way to builtins).
#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>

#include "octile_kernel.hpp"

namespace dc::detail::octile {
namespace {

inline std::uint32_t bitsOf(float f) { return __builtin_bit_cast(std::uint32_t, f); }
inline float floatOf(std::uint32_t bits) { return __builtin_bit_cast(float, bits); }
inline std::uint64_t keyOf(float d, std::uint64_t owner_and_code) {
  return (std::uint64_t{bitsOf(d)} << 32) | owner_and_code;
}
inline std::uint32_t distanceBits(std::uint64_t key) { return static_cast<std::uint32_t>(key >> 32); }

inline std::int32_t* slotOf(Queue& q, std::int64_t bucket) { return q.data[bucket & 3]; }
inline std::size_t& tailOf(Queue& q, std::int64_t bucket) { return q.tails[bucket & 3]; }
// Room for `extra` more writes (real or not) at the tail of `bucket`.
inline void reserve(Queue& q, std::int64_t bucket, std::size_t extra) {
  const std::size_t need = q.tails[bucket & 3] + extra;
  if (need > q.capacity[bucket & 3]) growQueue(q, bucket, need);
}

inline std::ptrdiff_t paddedIndex(const Padding& pad, int x, int y) {
  return (y + 1) * pad.W + (x + 1);
}
// (u + 0.5) / W never lies within 0.5 / W of an integer, far beyond double rounding.
inline int unpad(const Padding& pad, std::ptrdiff_t u) {
  const auto yp = static_cast<std::ptrdiff_t>((static_cast<double>(u) + 0.5) * pad.inv_W);
  return static_cast<int>(u - pad.w - 1 - 2 * yp);
}

inline void unpackKey(const Unpacker& u, std::uint64_t k, int q, float* dist, std::int16_t* owner,
                      std::uint8_t* parent_move) {
  const bool reached = k + 1 > 1 && distanceBits(k) < u.reached_below;  // not blocked/unreached
  dist[q] = reached ? floatOf(distanceBits(k)) * u.res : kInf;
  owner[q] = reached ? static_cast<std::int16_t>((k >> 8) & 0xFFFFFFu) : std::int16_t{-1};
  parent_move[q] = reached ? static_cast<std::uint8_t>(k & 0xFFu) : std::uint8_t{0};
}

inline void writeSettled(const FieldWriter& out, int q, std::uint64_t k) {
  unpackKey(out.unpack, k, q, out.dist, out.owner, out.parent_move);
}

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

// What a settled cell with key `ku` offers its neighbours: the orthogonal and diagonal distances
// [grid units], its owner bits, and whether the diagonal offers land in bucket cur + 1.
struct Offers {
  float ortho;
  float diag;
  std::uint64_t owner;
  bool near;
};
inline Offers offersOf(std::uint64_t ku, const BucketLimits& b) {
  const float du = floatOf(distanceBits(ku));
  const float dd = du + kSqrt2;
  return {du + 1.0f, dd, ku & kOwnerMask, dd < b.two};
}

// The 3 x 3 keys around the cell settled kPrefetchAhead cells after bucket[i]: on grids beyond the
// cache their loads would otherwise stall the relaxation chain. A cache line holds 8 keys, so the
// left and right columns' lines cover the middle one; prefetching the middle column only misses
// the lines a wavefront enters sideways. Near the end of the bucket that cell lies in the next
// one, as far as it is queued yet: in a maze most buckets hold fewer cells than the prefetch
// distance.
[[gnu::always_inline]] inline void prefetchAhead(const std::uint64_t* keys, std::ptrdiff_t W,
                                                 const std::int32_t* bucket, std::size_t count,
                                                 std::size_t i, const Tails& tails) {
  const std::size_t later = i + kPrefetchAhead;
  std::ptrdiff_t ahead = bucket[count - 1];
  if (later < count) {
    ahead = bucket[later];
  } else if (later - count < tails.t1) {
    ahead = tails.q1[later - count];
  }
  __builtin_prefetch(keys + ahead - W - 1, 1);
  __builtin_prefetch(keys + ahead - W + 1, 1);
  __builtin_prefetch(keys + ahead - 1, 1);
  __builtin_prefetch(keys + ahead + 1, 1);
  __builtin_prefetch(keys + ahead + W - 1, 1);
  __builtin_prefetch(keys + ahead + W + 1, 1);
}

// The bucket loop of a kernel whose `Relax` (one settled cell's eight relaxations) has
// `Relax(keys, W)` and `cell(u, ku, limits, tails)`: settles cells bucket by bucket, writing them
// to `order` as padded indices (and, with kWriteAsSettled, their field values through `out`).
template <class Relax, bool kWriteAsSettled, bool kPrefetch>
SearchResult settleBuckets(std::uint64_t* keys, Queue& q, const Padding& pad, int* order,
                           const FieldWriter& out, StopRule& stop) {
  const std::ptrdiff_t W = pad.W;
  const Relax relax(keys, W);
  std::size_t settled = 0;
  for (std::int64_t cur = 0; tailOf(q, cur) + tailOf(q, cur + 1) + tailOf(q, cur + 2) > 0; ++cur) {
    assert(cur < kMaxBucket && "geodesic distance too long for float grid units");
    // Every cell at distance <= limit lies in a bucket below cur.
    if (static_cast<double>(cur) > stop.limit) return {settled, cur};
    const std::size_t bucket_first = settled;
    const BucketLimits limits = BucketLimits::of(cur);
    const std::size_t count = tailOf(q, cur);
    // Worst case per settled cell: 4 orthogonal writes to cur + 1, 4 diagonal writes to either;
    // kQueueSlack more because a kernel may write whole vectors at a tail.
    reserve(q, cur + 1, 8 * count + kQueueSlack);
    reserve(q, cur + 2, 4 * count + kQueueSlack);
    // Relaxations from this bucket go to the next two slots only, so this one is stable.
    const std::int32_t* bucket = slotOf(q, cur);
    Tails tails{slotOf(q, cur + 1), slotOf(q, cur + 2), tailOf(q, cur + 1), tailOf(q, cur + 2)};
    for (std::size_t i = 0; i < count; ++i) {
      const std::ptrdiff_t u = bucket[i];
      if constexpr (kPrefetch) prefetchAhead(keys, W, bucket, count, i, tails);
      const std::uint64_t ku = keys[u];
      if (distanceBits(ku) < limits.cur_bits) continue;  // stale: settled in an earlier bucket
      if constexpr (kWriteAsSettled) writeSettled(out, unpad(pad, u), ku);
      order[settled++] = static_cast<int>(u);
      relax.cell(u, ku, limits, tails);
    }
    tailOf(q, cur + 1) = tails.t1;
    tailOf(q, cur + 2) = tails.t2;
    tailOf(q, cur) = 0;
    if (stop.flags != nullptr && stop.missing > 0)
      finishStopBucket(stop, keys, order, bucket_first, settled);
  }
  return {settled, -1};
}

// A kernel's search in each mode (octile_kernel.hpp: the kernels' entry points).
template <class Relax>
SearchResult searchIn(SearchMode mode, std::uint64_t* keys, Queue& q, const Padding& pad,
                      int* order, const FieldWriter& out, StopRule& stop) {
  switch (mode) {
    case SearchMode::WriteAsSettled:
      return settleBuckets<Relax, true, false>(keys, q, pad, order, out, stop);
    case SearchMode::WriteAsSettledPrefetched:
      return settleBuckets<Relax, true, true>(keys, q, pad, order, out, stop);
    case SearchMode::KeysOnly:
      break;
  }
  return settleBuckets<Relax, false, true>(keys, q, pad, order, out, stop);
}

}  // namespace
}  // namespace dc::detail::octile
