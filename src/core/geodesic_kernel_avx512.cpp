// The AVX-512 Octile search kernel and the vectorised passes that unpack its result, compiled with
// -mavx512f -mavx512vl -mavx512bw -mavx512dq (src/core/CMakeLists.txt) and run only on CPUs that
// have them (resolveSearchKernel). Nothing here but the entry points of octile_kernel.hpp has
// external linkage.
#if !defined(__AVX512F__) || !defined(__AVX512VL__) || !defined(__AVX512BW__) || \
    !defined(__AVX512DQ__)
#error "geodesic_kernel_avx512.cpp needs -mavx512f -mavx512vl -mavx512bw -mavx512dq"
#endif

#include <immintrin.h>

#include <cstddef>
#include <cstdint>

#include "octile_kernel.hpp"
#include "octile_search.inl"
#include "octile_vector.inl"

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"  // GCC 12 AVX-512 headers
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif

namespace dc::detail::octile {
namespace {

// The portable relaxation (geodesic_kernel_portable.cpp) on one 8-lane vector: the eight neighbour
// keys in the portable order (E, W, N, S, NE, NW, SE, SW) are loaded and stored one by one, but
// offers, minima, corner rules and push decisions take one instruction each for all lanes, and the
// pushed cells are compressed into the queues in lane order, so queues, settle order and field
// equal the portable kernel's. (Gathers and scatters measured slower than the scalar loads and
// stores here.)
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

}  // namespace

namespace avx512 {

SearchResult search(SearchMode mode, std::uint64_t* keys, Queue& q, const Padding& pad, int* order,
                    const FieldWriter& out, StopRule& stop) {
  return searchIn<Relax>(mode, keys, q, pad, order, out, stop);
}

int unpackRow(std::uint64_t* row, int count, int base, const Unpacker& u, float* dist,
              std::int16_t* owner, std::uint8_t* parent_move) {
  const __m512i code_mask = _mm512_set1_epi64(0xFF);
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
    // Owners are below kMaxGeodesicSources, so narrowing to 16 bits keeps them (and -1).
    _mm_storeu_si128(reinterpret_cast<__m128i*>(owner + base + x),
                     _mm256_cvtepi32_epi16(
                         _mm256_mask_and_epi32(none, reached, own, _mm256_set1_epi32(0xFFFFFF))));
    // The key's low byte is the parent move code; 0 where unreached.
    _mm_storel_epi64(reinterpret_cast<__m128i*>(parent_move + base + x),
                     _mm512_cvtepi64_epi8(_mm512_maskz_and_epi64(reached, k, code_mask)));
    _mm512_storeu_si512(row + x, _mm512_mask_mov_epi64(zero, traversable, unreached));
  }
  return x;
}

std::size_t unpadAll(const Padding& pad, const int* padded, std::size_t count, int* out) {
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
}  // namespace dc::detail::octile
