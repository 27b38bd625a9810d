#include "discoverage/core/frontier_clusters.hpp"

#include <cassert>
#include <cmath>

namespace dc {

void splitFrontierClusters(const Grid<std::uint8_t>& frontier_mask, double resolution,
                           std::span<const int> frontier_cells, double min_size,
                           std::vector<int>& kept, std::vector<int>& ignored,
                           FrontierClusterScratch& scratch) {
  assert(resolution > 0.0 && min_size >= 0.0 && std::isfinite(min_size));
  kept.clear();
  ignored.clear();
  std::vector<std::int32_t>& size = scratch.cluster_size;
  // All zero between calls, so a grid of the same size needs no clearing: the cost stays with
  // the frontier, not the map.
  if (size.size() != static_cast<std::size_t>(frontier_mask.size()))
    size.assign(static_cast<std::size_t>(frontier_mask.size()), 0);
  scratch.visited.clear();
  const int w = frontier_mask.width();
  const double min_cells = min_size / resolution * (1.0 - 1e-9);
  for (const int start : frontier_cells) {
    assert(frontier_mask[start] != 0);
    if (size[static_cast<std::size_t>(start)] == 0) {
      const std::size_t first = scratch.visited.size();
      size[static_cast<std::size_t>(start)] = -1;  // queued
      scratch.visited.push_back(start);
      scratch.stack.assign(1, start);
      while (!scratch.stack.empty()) {
        const int i = scratch.stack.back();
        scratch.stack.pop_back();
        const int x = i % w, y = i / w;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            if (!frontier_mask.contains(x + dx, y + dy)) continue;
            const int n = (y + dy) * w + x + dx;
            if (frontier_mask[n] == 0 || size[static_cast<std::size_t>(n)] != 0) continue;
            size[static_cast<std::size_t>(n)] = -1;
            scratch.visited.push_back(n);
            scratch.stack.push_back(n);
          }
      }
      const auto count = static_cast<std::int32_t>(scratch.visited.size() - first);
      for (std::size_t k = first; k < scratch.visited.size(); ++k)
        size[static_cast<std::size_t>(scratch.visited[k])] = count;
    }
    (size[static_cast<std::size_t>(start)] >= min_cells ? kept : ignored).push_back(start);
  }
  for (const int i : scratch.visited) size[static_cast<std::size_t>(i)] = 0;
}

}  // namespace dc
