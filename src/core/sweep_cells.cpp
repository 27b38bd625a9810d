#include "sweep_cells.hpp"

#include <algorithm>
#include <cassert>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace dc::detail {
namespace {

// The runs' cells are independent, so groups are tested at once; a group holding a blocking cell
// goes to the scalar loop, which stops in front of that cell.

template <class Cells>
int scalarRun(const Cells& cells, std::uint8_t* vis, std::ptrdiff_t first, std::ptrdiff_t step,
              int i, int count, std::int32_t source, bool& owned) {
  for (; i < count; ++i) {
    const std::ptrdiff_t idx = first + step * i;
    if (cells.blocks(idx)) break;
    if (cells.owned(idx, source)) {
      owned = true;
      vis[idx] = 1;
    }
  }
  return i;
}

#if defined(__SSE2__)
__m128i load16(const std::uint8_t* p) {
  return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
}
void store16(std::uint8_t* p, __m128i v) {
  _mm_storeu_si128(reinterpret_cast<__m128i*>(p), v);
}

// Transposes the 16 x 16 bytes r[row] (byte = column) in place, by interleaving ever wider pieces.
void transpose16(__m128i r[16]) {
  __m128i a[16];
  for (int i = 0; i < 8; ++i) {  // pairs of rows, columns 0-7 and 8-15
    a[i] = _mm_unpacklo_epi8(r[2 * i], r[2 * i + 1]);
    a[i + 8] = _mm_unpackhi_epi8(r[2 * i], r[2 * i + 1]);
  }
  __m128i b[16];  // b[4 * quad + i]: rows 4i..4i+3 of columns 4 quad..4 quad+3
  for (int half = 0; half < 2; ++half)
    for (int i = 0; i < 4; ++i) {
      const __m128i lo = a[8 * half + 2 * i];
      const __m128i hi = a[8 * half + 2 * i + 1];
      b[4 * (2 * half) + i] = _mm_unpacklo_epi16(lo, hi);
      b[4 * (2 * half + 1) + i] = _mm_unpackhi_epi16(lo, hi);
    }
  for (int quad = 0; quad < 4; ++quad) {
    const __m128i* q = b + 4 * quad;
    const __m128i top01 = _mm_unpacklo_epi32(q[0], q[1]);  // columns 0, 1 of the quad, rows 0-7
    const __m128i top23 = _mm_unpackhi_epi32(q[0], q[1]);
    const __m128i bottom01 = _mm_unpacklo_epi32(q[2], q[3]);  // rows 8-15
    const __m128i bottom23 = _mm_unpackhi_epi32(q[2], q[3]);
    r[4 * quad] = _mm_unpacklo_epi64(top01, bottom01);
    r[4 * quad + 1] = _mm_unpackhi_epi64(top01, bottom01);
    r[4 * quad + 2] = _mm_unpacklo_epi64(top23, bottom23);
    r[4 * quad + 3] = _mm_unpackhi_epi64(top23, bottom23);
  }
}
#endif

// Calls tile(y0, x0, y1, x1) for the 16 x 16 tiles of a w x h grid, each cut to its part
// [x0, x1) x [y0, y1) inside the grid.
template <class Tile>
void forEachTile(int w, int h, Tile&& tile) {
  for (int y0 = 0; y0 < h; y0 += 16)
    for (int x0 = 0; x0 < w; x0 += 16) tile(y0, x0, std::min(h, y0 + 16), std::min(w, x0 + 16));
}

}  // namespace

int DirectCells::markOwnedRun(std::uint8_t* vis, std::ptrdiff_t first, std::ptrdiff_t step,
                              int count, std::int32_t source, bool& owned) const {
  int i = 0;
#if defined(__SSE2__)
  const __m128i wanted = _mm_set1_epi16(static_cast<std::int16_t>(source));
  for (; i + 8 <= count; i += 8) {
    const std::ptrdiff_t low = groupLow(first, step, i, 8);
    std::uint64_t blocked;
    std::memcpy(&blocked, blocking + low, 8);
    if (blocked != 0) break;
    const __m128i equal =
        _mm_cmpeq_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(owner + low)), wanted);
    const __m128i bytes = _mm_packs_epi16(equal, _mm_setzero_si128());
    const std::uint64_t marks =
        static_cast<std::uint64_t>(_mm_cvtsi128_si64(bytes)) & 0x0101010101010101u;
    if (marks == 0) continue;
    owned = true;
    std::uint64_t v;
    std::memcpy(&v, vis + low, 8);
    v |= marks;
    std::memcpy(vis + low, &v, 8);
  }
#endif
  return scalarRun(*this, vis, first, step, i, count, source, owned);
}

int TransposedCodes::markOwnedRun(std::uint8_t* vis, std::ptrdiff_t first, std::ptrdiff_t step,
                                  int count, std::int32_t source, bool& owned) const {
  int i = 0;
#if defined(__SSE2__)
  const __m128i blocking = _mm_set1_epi8(static_cast<char>(kBlockingCode));
  const __m128i wanted = _mm_set1_epi8(static_cast<char>(source + 1));
  const __m128i one = _mm_set1_epi8(1);
  for (; i + 16 <= count; i += 16) {
    const std::ptrdiff_t low = groupLow(first, step, i, 16);
    const __m128i c = load16(codes + low);
    if (_mm_movemask_epi8(_mm_cmpeq_epi8(c, blocking)) != 0) break;
    const __m128i marks = _mm_and_si128(_mm_cmpeq_epi8(c, wanted), one);
    if (_mm_movemask_epi8(_mm_cmpeq_epi8(marks, one)) == 0) continue;
    owned = true;
    store16(vis + low, _mm_or_si128(load16(vis + low), marks));
  }
#endif
  return scalarRun(*this, vis, first, step, i, count, source, owned);
}

void transposeCodes(const Grid<std::uint8_t>& blocking, const Grid<std::int16_t>& owner,
                    Grid<std::uint8_t>& codes_t) {
  const int w = blocking.width();
  const int h = blocking.height();
  assert(owner.width() == w && owner.height() == h);
  if (codes_t.width() != h || codes_t.height() != w) codes_t.reset(h, w);
  const std::uint8_t* blk = blocking.data();
  const std::int16_t* own = owner.data();
  std::uint8_t* out = codes_t.data();
  auto code = [&](std::ptrdiff_t i) {
    assert(own[i] < static_cast<std::int16_t>(TransposedCodes::kMaxSources));
    return blk[i] != 0 ? TransposedCodes::kBlockingCode : static_cast<std::uint8_t>(own[i] + 1);
  };
  forEachTile(w, h, [&](int y0, int x0, int y1, int x1) {
#if defined(__SSE2__)
    if (y1 - y0 == 16 && x1 - x0 == 16) {
      const __m128i one = _mm_set1_epi16(1);
      const __m128i zero = _mm_setzero_si128();
      __m128i r[16];
      for (int i = 0; i < 16; ++i) {
        const std::ptrdiff_t row = static_cast<std::ptrdiff_t>(y0 + i) * w + x0;
        const auto* o = reinterpret_cast<const __m128i*>(own + row);
        // owner + 1 lies in [0, kMaxSources]: the saturating pack keeps it.
        const __m128i lo = _mm_add_epi16(_mm_loadu_si128(o), one);
        const __m128i hi = _mm_add_epi16(_mm_loadu_si128(o + 1), one);
        const __m128i free = _mm_cmpeq_epi8(load16(blk + row), zero);
        r[i] = _mm_or_si128(_mm_packus_epi16(lo, hi), _mm_andnot_si128(free, _mm_set1_epi8(-1)));
      }
      transpose16(r);
      for (int i = 0; i < 16; ++i)
        store16(out + static_cast<std::ptrdiff_t>(x0 + i) * h + y0, r[i]);
      return;
    }
#endif
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x)
        out[static_cast<std::ptrdiff_t>(x) * h + y] = code(static_cast<std::ptrdiff_t>(y) * w + x);
  });
}

void mergeTransposed(const Grid<std::uint8_t>& visible_t, Grid<std::uint8_t>& visible) {
  const int w = visible.width();
  const int h = visible.height();
  assert(visible_t.width() == h && visible_t.height() == w);
  const std::uint8_t* in = visible_t.data();
  std::uint8_t* out = visible.data();
  forEachTile(w, h, [&](int y0, int x0, int y1, int x1) {
#if defined(__SSE2__)
    if (y1 - y0 == 16 && x1 - x0 == 16) {
      __m128i r[16];
      for (int i = 0; i < 16; ++i) r[i] = load16(in + static_cast<std::ptrdiff_t>(x0 + i) * h + y0);
      transpose16(r);
      for (int i = 0; i < 16; ++i) {
        std::uint8_t* row = out + static_cast<std::ptrdiff_t>(y0 + i) * w + x0;
        store16(row, _mm_or_si128(load16(row), r[i]));
      }
      return;
    }
#endif
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x)
        out[static_cast<std::ptrdiff_t>(y) * w + x] |= in[static_cast<std::ptrdiff_t>(x) * h + y];
  });
}

}  // namespace dc::detail
