#pragma once
// Grid line of sight, shared by the sensor and the geodesic direction field.
//
// Definition (conservative and symmetric): point b is visible from point a when the closed
// segment [a, b] does not touch the CLOSED square of any blocking cell other than the cells that
// contain a and b themselves. Touching counts, so a segment passing exactly through a grid vertex
// between two diagonal blocking cells is blocked (no squeezing through diagonal gaps), and a
// segment running exactly along the edge of a blocking cell is blocked. The test depends only on
// the segment, never on its direction, hence visible(a, b) == visible(b, a).
// The segment must stay inside the grid: a segment leaving the grid is blocked.

#include <cstdint>

#include "discoverage/core/cell_state.hpp"
#include "discoverage/core/grid.hpp"

namespace dc {

/// A read-only view of a grid of one-byte cells for line-of-sight tests: a cell blocks where its
/// byte is nonzero. Made, without copying, from a 0/1 blocking mask or from a ground truth
/// (Truth::Free is 0, obstacles and void cells are not), so a simulation needs no blocking copy of
/// its truth. The grid must outlive the view.
class BlockingView {
 public:
  BlockingView(const Grid<std::uint8_t>& mask)  // NOLINT(google-explicit-constructor): a view
      : cells_(mask.data()), width_(mask.width()), height_(mask.height()) {}
  BlockingView(const Grid<Truth>& truth)  // NOLINT(google-explicit-constructor): a view
      : cells_(reinterpret_cast<const std::uint8_t*>(truth.data())),
        width_(truth.width()),
        height_(truth.height()) {
    static_assert(sizeof(Truth) == 1 && static_cast<int>(Truth::Free) == 0);
  }

  int width() const { return width_; }
  int height() const { return height_; }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  bool contains(Cell c) const { return contains(c.x, c.y); }
  /// Nonzero where the cell blocks; flat row-major index as Grid.
  std::uint8_t operator[](int index) const {
    assert(index >= 0 && index < width_ * height_);
    return cells_[index];
  }
  std::uint8_t at(int x, int y) const {
    assert(contains(x, y));
    return cells_[static_cast<std::ptrdiff_t>(y) * width_ + x];
  }
  const std::uint8_t* data() const { return cells_; }

 private:
  const std::uint8_t* cells_;
  int width_;
  int height_;
};

/// True when the segment from a to b, both in grid units (see GridGeometry::toGridUnits), touches
/// no cell with blocking[cell] != 0 other than the cells containing a and b.
/// Cost: O(number of cells the segment crosses).
bool segmentClear(BlockingView blocking, Vec2 a, Vec2 b);

/// Same test from world points [m].
inline bool segmentClear(BlockingView blocking, const GridGeometry& geometry, Vec2 a_world,
                         Vec2 b_world) {
  return segmentClear(blocking, geometry.toGridUnits(a_world), geometry.toGridUnits(b_world));
}

}  // namespace dc
