#pragma once
// BeliefMap: a team's shared knowledge of the environment, with incrementally maintained frontier
// cells and a traversability mask for planning (known free and outside the inflated known
// obstacles and map border).
//
// Knowledge is monotone: a cell goes from Unknown to Free or Obstacle once and never changes again
// (the first observation wins). Every derived structure relies on this and is updated locally:
//  * Frontiers: each cell keeps the number of its in-map 8-neighbours that are still Unknown, so a
//    change re-evaluates only the 3x3 neighbourhood, in O(1) per cell. Membership is a 0/1 mask;
//    the frontier list's positions sit in a hash table sized by the frontier (CellPositions), for
//    O(1) swap-with-last removal without a 4-byte index per cell.
//    A diagonal Unknown neighbour counts only when the two cells beside the diagonal step are not
//    both known obstacles (the same no-corner-cutting rule as motion and line of sight): the cell
//    in the corner of two walls can never be seen (every sight line to it touches a wall square),
//    so without the rule a free cell next to every wall corner would stay a frontier for ever.
//  * Inflation: a FLAG grid (not a counter, because obstacles never disappear) marks the cells whose
//    centre lies within the inflation radius of the centre of a known obstacle cell or of a cell
//    outside the map. The disk of integer offsets is precomputed once; a new obstacle stamps it,
//    the border is stamped at construction.
// Conventions: docs/conventions.md (cells, 8-neighbourhood, row 0 at the bottom).

#include <cstdint>
#include <vector>

#include "discoverage/core/cell_positions.hpp"
#include "discoverage/core/cell_state.hpp"
#include "discoverage/core/grid.hpp"

namespace dc {

/// Inclusive rectangle of cells; empty when min > max.
struct CellBox {
  int min_x = 0;
  int min_y = 0;
  int max_x = -1;
  int max_y = -1;

  bool empty() const { return min_x > max_x || min_y > max_y; }
  bool contains(Cell c) const {
    return c.x >= min_x && c.x <= max_x && c.y >= min_y && c.y <= max_y;
  }
  /// Grows the box to include cell c.
  void extend(Cell c) {
    if (empty()) {
      min_x = max_x = c.x;
      min_y = max_y = c.y;
      return;
    }
    if (c.x < min_x) min_x = c.x;
    if (c.x > max_x) max_x = c.x;
    if (c.y < min_y) min_y = c.y;
    if (c.y > max_y) max_y = c.y;
  }
  friend bool operator==(const CellBox&, const CellBox&) = default;
};

/// Integer cell offsets (dx, dy) whose centre distance (dx·res, dy·res) is <= radius [m], i.e.
/// (dx·res)² + (dy·res)² <= radius²·(1 + 1e-9) (the tolerance makes e.g. 0.3 m at 0.1 m cells
/// include 3 cells despite rounding). Includes (0, 0). radius >= 0, resolution > 0 [m].
/// Row-major order (dy, then dx, increasing).
std::vector<Cell> diskOffsets(double radius, double resolution);

/// A team's shared knowledge of the environment with incremental frontiers and traversability.
/// Memory: 4 bytes per cell plus the frontier and change lists (memoryBytes). Not thread-safe for
/// concurrent writes.
class BeliefMap {
 public:
  BeliefMap() = default;
  /// All cells Unknown. inflation_radius [m] >= 0: cells whose centre lies within (<=, see
  /// diskOffsets) this distance of the centre of a known obstacle cell, or of the centre of any cell
  /// outside the map (the outside counts as obstacle), are not traversable. With radius 0 nothing is inflated, so
  /// traversable == known free. Cost: O(cells).
  explicit BeliefMap(const GridGeometry& geometry, double inflation_radius = 0.0);

  const GridGeometry& geometry() const { return geometry_; }
  double inflationRadius() const { return inflation_radius_; }
  const Grid<Knowledge>& knowledge() const { return knowledge_; }
  Knowledge at(int index) const { return knowledge_[index]; }
  bool isKnown(int index) const { return knowledge_[index] != Knowledge::Unknown; }

  /// Frontier = known-free cell with at least one Unknown cell among its 8 neighbours (cells outside
  /// the map do not count as unknown; a diagonal neighbour only when the two cells beside that
  /// diagonal are not both known obstacles, see above). O(1).
  bool isFrontier(int index) const { return frontier_mask_[index] != 0; }
  /// Indices of all frontier cells, without duplicates. Order is deterministic (depends only on the
  /// sequence of observe calls); a removal moves the last element into the removed slot.
  const std::vector<int>& frontierCells() const { return frontier_list_; }
  /// 1 where isFrontier(), else 0: the frontier as a grid, kept up to date by observe() (for
  /// pictures and array views of the belief; the grid's storage never moves).
  const Grid<std::uint8_t>& frontierMask() const { return frontier_mask_; }

  /// 1 where a robot centre may be: known free and not inflated-blocked; 0 elsewhere.
  const Grid<std::uint8_t>& traversable() const { return traversable_; }
  bool isTraversable(int index) const { return traversable_[index] != 0; }
  /// True where the cell centre lies within the inflation radius of a known obstacle centre or of
  /// the outside of the map (regardless of the cell's own knowledge).
  bool isInflated(int index) const { return (neighbourhood_[index] & kInflated) != 0; }
  /// The precomputed inflation disk (see diskOffsets).
  const std::vector<Cell>& inflationOffsets() const { return inflation_offsets_; }

  int knownFreeCount() const { return known_free_; }          ///< number of Knowledge::Free cells
  int knownObstacleCount() const { return known_obstacle_; }  ///< number of Knowledge::Obstacle cells
  int knownCount() const { return known_free_ + known_obstacle_; }
  /// Number of Unknown cells among the in-map 8-neighbours of a cell (0..8).
  int unknownNeighbourCount(int index) const { return neighbourhood_[index] & kUnknownCount; }

  /// Sets a cell's knowledge. k must be Free or Obstacle. Only Unknown cells change (a cell's first
  /// observation wins; known cells never revert). Frontier flags/list and traversability are updated
  /// for the 3x3 neighbourhood, plus the inflation disk for a new obstacle. Returns true if the cell
  /// changed. Cost: O(1), or O(inflation disk) for a new obstacle.
  bool observe(int index, Knowledge k);

  /// Number of cells that changed knowledge since construction (a revision counter: it grows by one
  /// per successful observe call).
  std::uint64_t revision() const { return revision_; }
  /// Cells whose knowledge changed since the last clearChanges(), in the order they changed. Each
  /// cell appears at most once, so this never exceeds the cell count.
  const std::vector<int>& changedCells() const { return changed_cells_; }
  /// Smallest box containing every cell whose knowledge, frontier status or traversability changed
  /// since the last clearChanges(). Empty when nothing changed.
  const CellBox& changedBox() const { return changed_box_; }
  /// Bytes of heap storage held now: the capacities of every grid and list.
  std::size_t memoryBytes() const;
  /// What memoryBytes() comes to on `geometry` during an exploration whose rounds change at most
  /// `changes_per_round` cells, assuming at most a sixteenth of the cells are frontier cells at
  /// once (lists grow by doubling, so capacities are counted at twice those sizes) [bytes].
  static std::size_t estimateMemoryBytes(const GridGeometry& geometry,
                                         std::size_t changes_per_round);

  /// Starts a new change report (keeps the capacity of the change list).
  void clearChanges() {
    changed_cells_.clear();
    changed_box_ = CellBox{};
  }

 private:
  void updateFrontier(int index);
  bool hasOpenUnknownNeighbour(int index) const;
  void stampInflation(Cell centre);

  GridGeometry geometry_{};
  double inflation_radius_ = 0.0;
  // Per cell: the number of Unknown in-map 8-neighbours (low bits) and the inflation flag.
  static constexpr std::uint8_t kUnknownCount = 0x0F;
  static constexpr std::uint8_t kInflated = 0x80;
  Grid<Knowledge> knowledge_;
  Grid<std::uint8_t> neighbourhood_;
  Grid<std::uint8_t> traversable_;
  CellPositions frontier_pos_;  // position in frontier_list_ of each frontier cell
  Grid<std::uint8_t> frontier_mask_;
  std::vector<int> frontier_list_;
  std::vector<Cell> inflation_offsets_;
  int known_free_ = 0;
  int known_obstacle_ = 0;
  std::uint64_t revision_ = 0;
  std::vector<int> changed_cells_;
  CellBox changed_box_{};
};

}  // namespace dc
