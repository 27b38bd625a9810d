#pragma once
// Grid<T>: a small value type holding one T per cell in flat row-major storage, and
// GridGeometry: how cells map to the world.
//
// Coordinate conventions (written down once, here and in docs/conventions.md):
//  * World frame: metres, x to the right, y up (ROS map frame).
//  * Cell (x, y): x = column from the left, y = row from the BOTTOM. Cell (0, 0) is the lower-left
//    cell; its lower-left corner sits at `origin` (the ROS map_server `origin`).
//  * Cell (x, y) covers [origin.x + x*res, origin.x + (x+1)*res) x [origin.y + y*res, ...).
//    Its centre is origin + ((x + 0.5)*res, (y + 0.5)*res).
//  * Flat index = y * width + x. Row y = 0 is stored first (bottom row), so image files, whose
//    first row is the TOP, are flipped by the io layer on load and save.

#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "discoverage/core/geometry.hpp"
#include "discoverage/core/result.hpp"

namespace dc {

/// Bytes of heap storage a vector holds (capacity x element size).
template <class T, class Allocator>
std::size_t capacityBytes(const std::vector<T, Allocator>& v) {
  return v.capacity() * sizeof(T);
}

/// std::allocator whose elements made without a value are default-initialised, so that resize()
/// of a vector of trivial values leaves the new elements unwritten (and their pages untouched)
/// instead of zeroing them: for buffers that are sized once and then written by their users.
template <class T>
struct DefaultInitAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };
  DefaultInitAllocator() = default;
  template <class U>
  DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

/// Dense 2-D array of T, width x height cells, row-major with row 0 at the bottom.
template <class T>
class Grid {
 public:
  Grid() = default;
  Grid(int width, int height, T fill = T{})
      : width_(width), height_(height), data_(static_cast<std::size_t>(width) * height, fill) {
    assert(width >= 0 && height >= 0);
  }

  int width() const { return width_; }
  int height() const { return height_; }
  int size() const { return width_ * height_; }
  bool empty() const { return data_.empty(); }

  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  bool contains(Cell c) const { return contains(c.x, c.y); }
  int index(int x, int y) const {
    assert(contains(x, y));
    return y * width_ + x;
  }
  int index(Cell c) const { return index(c.x, c.y); }
  Cell cellOf(int index) const {
    assert(index >= 0 && index < size());
    return {index % width_, index / width_};
  }

  T& operator[](int i) {
    assert(i >= 0 && i < size());
    return data_[static_cast<std::size_t>(i)];
  }
  const T& operator[](int i) const {
    assert(i >= 0 && i < size());
    return data_[static_cast<std::size_t>(i)];
  }
  T& at(int x, int y) { return (*this)[index(x, y)]; }
  const T& at(int x, int y) const { return (*this)[index(x, y)]; }
  T& at(Cell c) { return at(c.x, c.y); }
  const T& at(Cell c) const { return at(c.x, c.y); }

  void fill(T value) { data_.assign(data_.size(), value); }
  /// Resizes to width x height and sets every cell to `value`; keeps capacity (no reallocation
  /// when the grid shrinks or stays the same size).
  void reset(int width, int height, T value = T{}) {
    assert(width >= 0 && height >= 0);
    width_ = width;
    height_ = height;
    data_.assign(static_cast<std::size_t>(width) * height, value);
  }

  T* data() { return data_.data(); }
  const T* data() const { return data_.data(); }
  /// Bytes of heap storage the grid holds (its capacity, which reset() keeps).
  std::size_t capacityBytes() const { return data_.capacity() * sizeof(T); }
  auto begin() { return data_.begin(); }
  auto end() { return data_.end(); }
  auto begin() const { return data_.begin(); }
  auto end() const { return data_.end(); }

  friend bool operator==(const Grid& a, const Grid& b) = default;

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<T> data_;
};

/// Placement of a grid in the world: size in cells, cell edge length [m] and the world position
/// [m] of the lower-left corner of cell (0, 0).
/// Bounds every map satisfies (validateGeometry), so that areas, distances and cell coordinates
/// stay finite and within int range: cell edges from 1 µm to 1000 km, origins within 1e9 m.
inline constexpr double kMinResolution = 1e-6;  ///< [m]
inline constexpr double kMaxResolution = 1e6;   ///< [m]
inline constexpr double kMaxOriginMagnitude = 1e9;  ///< |origin.x|, |origin.y| [m]

struct GridGeometry {
  int width = 0;
  int height = 0;
  double resolution = 1.0;  ///< cell edge length [m], > 0
  Vec2 origin{};            ///< world position of the lower-left corner of cell (0, 0) [m]

  bool contains(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width && c.y < height; }
  int cellCount() const { return width * height; }
  int index(Cell c) const {
    assert(contains(c));
    return c.y * width + c.x;
  }
  Cell cellOf(int index) const { return {index % width, index / width}; }

  /// World position [m] of the centre of cell c (c need not be inside the grid).
  Vec2 cellCentre(Cell c) const {
    return {origin.x + (c.x + 0.5) * resolution, origin.y + (c.y + 0.5) * resolution};
  }
  Vec2 cellCentre(int index) const { return cellCentre(cellOf(index)); }
  /// The cell whose half-open square contains world point p [m] (may lie outside the grid).
  Cell cellAt(Vec2 p) const {
    return {static_cast<int>(std::floor((p.x - origin.x) / resolution)),
            static_cast<int>(std::floor((p.y - origin.y) / resolution))};
  }
  /// Continuous cell coordinates of p: (0.5, 0.5) is the centre of cell (0, 0).
  Vec2 toGridUnits(Vec2 p) const {
    return {(p.x - origin.x) / resolution, (p.y - origin.y) / resolution};
  }
  bool containsPoint(Vec2 p) const { return contains(cellAt(p)); }
  double widthMetres() const { return width * resolution; }
  double heightMetres() const { return height * resolution; }
  double cellArea() const { return resolution * resolution; }

  friend bool operator==(const GridGeometry&, const GridGeometry&) = default;
};

/// Checks a map's geometry against the bounds above (size >= 1 x 1, at most 2^31 - 1 cells);
/// the error (Error::where "map") names the value and the bound.
inline Status validateGeometry(const GridGeometry& g) {
  if (g.width < 1 || g.height < 1 || static_cast<std::int64_t>(g.width) * g.height > INT32_MAX)
    return Error{"map", "the grid must have between 1 and 2^31 - 1 cells (" + std::to_string(g.width) + " x " +
                            std::to_string(g.height) + ")"};
  if (!(g.resolution >= kMinResolution && g.resolution <= kMaxResolution))
    return Error{"map", "resolution must be from 1e-06 to 1e+06 m per cell (got " + std::to_string(g.resolution) + ")"};
  if (!(std::abs(g.origin.x) <= kMaxOriginMagnitude && std::abs(g.origin.y) <= kMaxOriginMagnitude))
    return Error{"map", "origin must lie within 1e9 m of (0, 0) in x and y"};
  return {};
}

}  // namespace dc
