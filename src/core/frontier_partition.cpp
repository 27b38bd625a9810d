#include "discoverage/core/frontier_partition.hpp"

#include <algorithm>
#include <cassert>

namespace dc {

void partitionFrontiers(std::span<const int> frontier_cells, const Grid<std::int16_t>& owner,
                        int robot_count, FrontierPartition& out) {
  assert(robot_count >= 0);
  out.offsets.assign(static_cast<std::size_t>(robot_count) + 1, 0);
  // Counting sort by owner keeps this linear in the number of frontier cells.
  for (int cell : frontier_cells) {
    const int o = owner[cell];
    assert(o < robot_count);
    if (o >= 0) ++out.offsets[static_cast<std::size_t>(o) + 1];
  }
  for (int i = 0; i < robot_count; ++i) out.offsets[i + 1] += out.offsets[i];
  out.cells.resize(static_cast<std::size_t>(out.offsets[robot_count]));
  // Use the tail of offsets as write cursors, then restore.
  std::vector<int>& cursor = out.offsets;
  for (int cell : frontier_cells) {
    const int o = owner[cell];
    if (o >= 0) out.cells[static_cast<std::size_t>(cursor[o]++)] = cell;
  }
  for (int i = robot_count; i > 0; --i) cursor[i] = cursor[i - 1];
  cursor[0] = 0;
  for (int i = 0; i < robot_count; ++i)
    std::sort(out.cells.begin() + out.offsets[i], out.cells.begin() + out.offsets[i + 1]);
}

}  // namespace dc
