#pragma once
// A set of cells of a grid as one bit per cell (row-major indices as Grid's): 1/8 byte per cell
// for masks that are written once and only read, such as the cells a run judges exploration on.

#include <bit>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "discoverage/core/grid.hpp"

namespace dc {

class CellBits {
 public:
  CellBits() = default;
  /// The cells where mask != 0.
  explicit CellBits(const Grid<std::uint8_t>& mask)
      : words_((static_cast<std::size_t>(mask.size()) + 63) / 64, 0),
        width_(mask.width()),
        height_(mask.height()) {
    for (int i = 0; i < mask.size(); ++i)
      if (mask[i] != 0) words_[static_cast<std::size_t>(i) >> 6] |= std::uint64_t{1} << (i & 63);
  }

  int size() const { return width_ * height_; }
  bool operator[](int index) const {
    assert(index >= 0 && index < size());
    return ((words_[static_cast<std::size_t>(index) >> 6] >> (index & 63)) & 1u) != 0;
  }
  /// Number of cells in the set.
  int count() const {
    int n = 0;
    for (const std::uint64_t w : words_) n += std::popcount(w);
    return n;
  }
  /// The set as a 0/1 grid (a copy, O(cells)).
  Grid<std::uint8_t> toGrid() const {
    Grid<std::uint8_t> g(width_, height_, 0);
    for (int i = 0; i < g.size(); ++i) g[i] = (*this)[i] ? 1 : 0;
    return g;
  }
  std::size_t capacityBytes() const { return words_.capacity() * sizeof(std::uint64_t); }

 private:
  std::vector<std::uint64_t> words_;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace dc
