// The AVX2 Octile search kernel, compiled with -mavx2 -mpopcnt (src/core/CMakeLists.txt) and run
// only on CPUs that have them (resolveSearchKernel). Nothing here but the entry point of
// octile_kernel.hpp has external linkage.
#if !defined(__AVX2__) || !defined(__POPCNT__)
#error "geodesic_kernel_avx2.cpp needs -mavx2 -mpopcnt"
#endif

#include <immintrin.h>

#include <cstddef>
#include <cstdint>
#include <limits>

#include "octile_kernel.hpp"
#include "octile_search.inl"
#include "octile_vector.inl"

namespace dc::detail::octile {
namespace {

// The portable relaxation (geodesic_kernel_portable.cpp) with AVX2, as the AVX-512 kernel does it
// but without AVX-512's unsigned 64-bit comparisons and compression: keys are compared as signed
// after flipping their top bit, and the pushed cells are gathered in lane order by a permutation
// from a table of all 256 push masks. Two 4-lane halves: orthogonal (E, W, N, S) and diagonal
// (NE, NW, SE, SW).

// Pushed lanes in order per push mask.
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

constexpr long long kTopBit = std::numeric_limits<long long>::min();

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
    flip = _mm256_set1_epi64x(kTopBit);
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

}  // namespace

namespace avx2 {

SearchResult search(SearchMode mode, std::uint64_t* keys, Queue& q, const Padding& pad, int* order,
                    const FieldWriter& out, StopRule& stop) {
  return searchIn<Relax>(mode, keys, q, pad, order, out, stop);
}

}  // namespace avx2
}  // namespace dc::detail::octile
