#pragma once
// Internal to the Octile geodesic search: what geodesic.cpp (the dispatch, compiled for baseline
// x86-64 or any other target) hands to the search kernels, each in its own file compiled for its
// own instruction set: geodesic_kernel_portable.cpp, geodesic_kernel_avx2.cpp (-mavx2 -mpopcnt)
// and geodesic_kernel_avx512.cpp (-mavx512f -mavx512vl -mavx512bw -mavx512dq), set per file in
// src/core/CMakeLists.txt.
//
// No instruction-set-specific code may leave a kernel's file. An inline function with external
// linkage that a kernel file compiles (a member function defined in a class, a template such as
// std::min or std::vector::resize when not inlined, which is always the case at -O0) is a weak
// symbol, and the linker keeps one copy for the whole program: it could be the AVX-512 one, which
// the portable kernel would then run on a CPU without AVX-512. Hence:
//  * the types below are plain aggregates without member functions, and these declarations are
//    the only functions with external linkage a kernel file defines (its entry points) or calls
//    (growQueue and finishStopBucket, defined in geodesic.cpp);
//  * everything a kernel compiles inline (octile_search.inl, octile_vector.inl, its relaxation)
//    lies in an anonymous namespace, a copy of its own per file, and uses no standard library
//    function (builtins only: __builtin_bit_cast, __builtin_popcount, __builtin_prefetch).
// src/core/check_kernel_symbols.cmake checks the vector kernels' objects after every build: they
// define no weak symbol and no global one outside their namespace.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace dc::detail::octile {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kSqrt2 = 1.41421356237309505f;

// Octile search on a padded working grid of 64-bit keys, one per cell, with a 1-cell border:
//   key = float bits of the distance [grid units] << 32 | owner << 8 | code,
//   code 1 = seed (parent -1), 2 + k = reached by move kNeighbours[k] (geodesic.cpp; the codes
//   of GeodesicField::parent_move, which stores the code itself), kBlocked = 0
//   for blocked and border cells, kUnreached = all ones.
// Distances are >= 0, so their float bits order like the values and one unsigned comparison of
// keys is the whole update rule: shorter wins, then the lower source index, then (irrelevant to the
// contract) the lower code, so a seed keeps parent -1 against an equal relaxation. A relaxation is
// a branchless min store; blocked neighbours hold the minimum key and never change, and a diagonal
// whose corner is blocked offers the maximum key, so the loop needs no masks or bounds checks.
constexpr std::uint64_t kBlocked = 0;
constexpr std::uint64_t kUnreached = ~std::uint64_t{0};
constexpr std::uint64_t kSeedCode = 1;
constexpr std::uint64_t kOwnerMask = 0xFFFFFF00u;
constexpr int kMaxSources = 1 << 24;
// Above this a float distance in grid units no longer grows by 1 per orthogonal step.
constexpr std::int64_t kMaxBucket = (std::int64_t{1} << 24) - 4;
// Queue entries a kernel may write beyond a tail (unused ones are overwritten by later pushes).
constexpr std::size_t kQueueSlack = 8;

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
// Bucket b lives in slot b & 3 (octile_search.inl: slotOf, tailOf, reserve).
struct Queue {
  std::vector<std::int32_t>* storage;  // the 4 slots; size() is the capacity
  std::int32_t* data[4];               // storage[i].data()
  std::size_t capacity[4];             // storage[i].size()
  std::size_t tails[4];
};

// Grows bucket `bucket`'s slot to at least `need` entries and updates data and capacity.
void growQueue(Queue& q, std::int64_t bucket, std::size_t need);

// Padded index of cell (x, y) and back (octile_search.inl: paddedIndex, unpad); W = width + 2.
struct Padding {
  std::ptrdiff_t W;
  int w;
  double inv_W;  // 1 / W
};

// GeodesicStop in grid units over padded indices. A source's nearest target is known exactly once
// the bucket holding it is finished: every cell below the bucket's upper edge is settled then.
struct StopRule {
  const std::uint64_t* flags = nullptr;  // padded target flags, a bit per cell; null = never stop
  float* nearest = nullptr;             // per source [grid units], +inf until found
  const int* source_cells = nullptr;    // per source, padded index of its own cell
  std::size_t source_count = 0;
  std::size_t missing = 0;  // sources without a target so far
  double factor = 1.0;
  double margin = 0.0;                                     // [grid units]
  double limit = std::numeric_limits<double>::infinity();  // [grid units], once missing == 0
};

// Called with the cells order[from, to) of a finished bucket while some source still lacks a
// target: records the targets among them and, once every source has one, sets rule.limit.
void finishStopBucket(StopRule& rule, const std::uint64_t* keys, const int* order, std::size_t from,
                      std::size_t to);

// Field values of one key (octile_search.inl: unpackKey); `reached_below` = distance bits of the
// first unsettled bucket (a stopped search leaves tentative keys behind) or all ones.
struct Unpacker {
  float res;  // [m] per grid unit
  std::uint32_t reached_below;
};

// Field values written as cells settle (octile_search.inl: writeSettled; their keys are final
// then), so unreached and unsettled cells keep the cleared values.
struct FieldWriter {
  Unpacker unpack;
  float* dist;
  std::int16_t* owner;
  std::uint8_t* parent_move;  // the key's code (GeodesicField::parent_move), 0 where unreached
};

struct SearchResult {
  std::size_t settled = 0;
  std::int64_t stop_bucket = -1;  // first bucket left unsettled; -1 = ran to the end
};

// How a search writes its result; each kernel has one loop per mode.
enum class SearchMode : std::uint8_t {
  WriteAsSettled,            // through the FieldWriter as cells settle (grids that stay in cache)
  WriteAsSettledPrefetched,  // the same on grids beyond the cache, prefetching keys
  KeysOnly,                  // the caller unpacks the keys afterwards; prefetching keys
};

// The search kernels. Each settles cells bucket by bucket from the seeded queue `q`, writing them
// to `order` as padded indices (and, in the WriteAsSettled modes, their field values through
// `out`); all give the same keys, order and field, bit for bit.
namespace portable {
SearchResult search(SearchMode mode, std::uint64_t* keys, Queue& q, const Padding& pad, int* order,
                    const FieldWriter& out, StopRule& stop);
}  // namespace portable

// The vector kernels, only where src/core/CMakeLists.txt builds them (x86-64, GCC or Clang: then
// DC_GEODESIC_VECTOR_KERNELS is 1) and only for a CPU that has their instruction sets
// (resolveSearchKernel).
namespace avx2 {
SearchResult search(SearchMode mode, std::uint64_t* keys, Queue& q, const Padding& pad, int* order,
                    const FieldWriter& out, StopRule& stop);
}  // namespace avx2

namespace avx512 {
SearchResult search(SearchMode mode, std::uint64_t* keys, Queue& q, const Padding& pad, int* order,
                    const FieldWriter& out, StopRule& stop);
// unpackAll's row pass (geodesic.cpp), eight cells at a time; returns the cells done (a multiple
// of 8), whose keys it also turns back into blocked / unreached ones.
int unpackRow(std::uint64_t* row, int count, int base, const Unpacker& u, float* dist,
              std::int16_t* owner, std::uint8_t* parent_move);
// Padded to grid indices (unpad), eight at a time; returns the entries done.
std::size_t unpadAll(const Padding& pad, const int* padded, std::size_t count, int* out);
}  // namespace avx512

}  // namespace dc::detail::octile
