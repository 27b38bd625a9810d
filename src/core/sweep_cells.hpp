#pragma once
// Internal to direction_field.cpp: the two views of the grids that its visibility sweep reads.
//
// The sweep walks an octant column by column. In half of the octants a column runs along a grid
// row, in the other half across rows, one cache line per cell (and, at power-of-two widths, all of
// a column's lines in the same cache sets). Those octants can instead run along the rows of
// transposed copies; to make the copies cheap, blocking and ownership are packed into one byte per
// cell there (TransposedCodes).

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "discoverage/core/grid.hpp"

namespace dc::detail {

/// The lowest address of the `group` cells of a run from cell i on, the run starting at `first`
/// and stepping by `step` (+1 or -1) in memory: its first cell ascending, its last descending.
inline std::ptrdiff_t groupLow(std::ptrdiff_t first, std::ptrdiff_t step, int i, int group) {
  return first + step * i - (step < 0 ? group - 1 : 0);
}

/// The real grids, indexed like them.
struct DirectCells {
  const std::uint8_t* blocking;  ///< != 0 blocks
  const std::int16_t* owner;     ///< owner source per cell, -1 = reached by none

  bool blocks(std::ptrdiff_t i) const { return blocking[i] != 0; }
  bool owned(std::ptrdiff_t i, std::int32_t source) const { return owner[i] == source; }
  /// True when none of the 8 cells from `first` on (stepping by `step`, +1 or -1) blocks: then a
  /// run is worth markOwnedRun, which tests them in groups of 8.
  bool groupClear(std::ptrdiff_t first, std::ptrdiff_t step) const {
    std::uint64_t b;
    std::memcpy(&b, blocking + groupLow(first, step, 0, 8), 8);
    return b == 0;
  }
  /// Marks visible (vis = 1) the cells `source` owns along a run that starts at `first` and steps
  /// by `step` (+1 or -1) in memory, up to `count` cells or the first blocking one. Returns the
  /// cells passed (never the blocking one); sets `owned` when one of them is owned by `source`.
  int markOwnedRun(std::uint8_t* vis, std::ptrdiff_t first, std::ptrdiff_t step, int count,
                   std::int32_t source, bool& owned) const;
};

/// Byte codes of a transposed grid: kBlockingCode, 0 = reached by no source, s + 1 = owned by s.
struct TransposedCodes {
  static constexpr std::uint8_t kBlockingCode = 255;
  /// Sources with an index up to this fit a code.
  static constexpr std::size_t kMaxSources = 254;
  const std::uint8_t* codes;

  bool blocks(std::ptrdiff_t i) const { return codes[i] == kBlockingCode; }
  bool owned(std::ptrdiff_t i, std::int32_t source) const { return codes[i] == source + 1; }
  /// As DirectCells::groupClear (markOwnedRun tests groups of 16 here).
  bool groupClear(std::ptrdiff_t first, std::ptrdiff_t step) const {
    std::uint64_t c;
    std::memcpy(&c, codes + groupLow(first, step, 0, 8), 8);
    const std::uint64_t inverted = ~c;  // a blocking code becomes a zero byte
    constexpr std::uint64_t kLow = 0x0101010101010101u;
    return ((inverted - kLow) & ~inverted & (kLow << 7)) == 0;
  }
  /// As DirectCells::markOwnedRun.
  int markOwnedRun(std::uint8_t* vis, std::ptrdiff_t first, std::ptrdiff_t step, int count,
                   std::int32_t source, bool& owned) const;
};

/// codes_t (h x w) = the transposed codes of `blocking` and `owner` (w x h). Contract: every
/// owner index is below TransposedCodes::kMaxSources and blocking cells are owned by none.
void transposeCodes(const Grid<std::uint8_t>& blocking, const Grid<std::int16_t>& owner,
                    Grid<std::uint8_t>& codes_t);

/// visible (w x h) |= the transpose of visible_t (h x w).
void mergeTransposed(const Grid<std::uint8_t>& visible_t, Grid<std::uint8_t>& visible);

}  // namespace dc::detail
