#pragma once
// Splits the frontier cells among robots by the geodesic Voronoi partition (paper, IV-B):
// the frontier set ∂S^g_i of robot i is the set of frontier cells that robot i owns.

#include <cstdint>
#include <span>
#include <vector>

#include "discoverage/core/grid.hpp"

namespace dc {

/// Frontier cells per robot in compressed layout: the cells of robot i are
/// cells[offsets[i] .. offsets[i+1]), sorted by cell index (so results never depend on the order in
/// which a frontier list happens to be stored).
struct FrontierPartition {
  std::vector<int> cells;
  std::vector<int> offsets;  ///< robot_count + 1 entries

  int robotCount() const { return offsets.empty() ? 0 : static_cast<int>(offsets.size()) - 1; }
  std::span<const int> of(int robot) const {
    return {cells.data() + offsets[robot], static_cast<std::size_t>(offsets[robot + 1] - offsets[robot])};
  }
  int total() const { return static_cast<int>(cells.size()); }
};

/// Assigns every frontier cell with owner[cell] >= 0 to that owner; frontier cells no robot can
/// reach (owner -1) are left out. No allocation once `out` has grown.
void partitionFrontiers(std::span<const int> frontier_cells, const Grid<std::int16_t>& owner,
                        int robot_count, FrontierPartition& out);

}  // namespace dc
