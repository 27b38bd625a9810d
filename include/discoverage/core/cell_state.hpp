#pragma once
// The states a cell can be in: the ground truth of the environment and a team's belief of it.

#include <cstdint>

#include "discoverage/core/grid.hpp"

namespace dc {

/// Ground truth of one cell.
enum class Truth : std::uint8_t {
  Free = 0,      ///< part of the environment, traversable, transparent
  Obstacle = 1,  ///< part of the environment, not traversable, blocks sensing
  Void = 2,      ///< not part of the environment (ROS "unknown" 205): treated like an obstacle
};

/// What a team knows of one cell.
enum class Knowledge : std::uint8_t {
  Unknown = 0,
  Free = 1,
  Obstacle = 2,  ///< a sensed obstacle or void cell
};

inline bool blocksSight(Truth t) { return t != Truth::Free; }

/// Ground-truth occupancy map: cell states plus their placement in the world.
struct TruthMap {
  GridGeometry geometry;
  Grid<Truth> cells;  ///< same size as geometry

  int freeCellCount() const {
    int n = 0;
    for (Truth t : cells) n += (t == Truth::Free);
    return n;
  }
  /// Area of the free cells [m²].
  double freeArea() const { return freeCellCount() * geometry.cellArea(); }
};

}  // namespace dc
