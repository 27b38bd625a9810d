#pragma once
// Frontier clusters: the 8-connected components of the frontier cells, as explore_lite groups its
// frontiers, and the split into clusters big enough to plan for and those too small to bother
// with (explore_lite's min_frontier_size: a frontier a robot would cross in one step is mostly a
// sensing artefact, e.g. a single unseen cell behind a table leg).

#include <cstdint>
#include <span>
#include <vector>

#include "discoverage/core/grid.hpp"

namespace dc {

/// Reusable buffers of splitFrontierClusters(). Between calls every entry of `cluster_size` is 0.
struct FrontierClusterScratch {
  std::vector<std::int32_t> cluster_size;  // per cell: its cluster's cell count, 0 = not labelled
  std::vector<int> stack;
  std::vector<int> visited;
};

/// The size of a cluster of `cells` frontier cells [m]: cells × resolution [m/cell], the measure
/// explore_lite uses (a cluster's length along the frontier when it is a line of cells).
inline double frontierClusterSize(int cells, double resolution) { return cells * resolution; }

/// Splits `frontier_cells` (cell indices, each with frontier_mask != 0) by the size of their
/// cluster: a cluster is an 8-connected component of the cells with frontier_mask != 0 (plain
/// 8-connectivity, as explore_lite's; a diagonal step between two obstacles connects too). Cells
/// of clusters with frontierClusterSize() >= min_size go to `kept`, the others to `ignored`, both
/// in the order of `frontier_cells`; a relative tolerance of 1e-9 makes e.g. 5 cells of 0.1 m
/// reach 0.5 m despite rounding. resolution [m/cell] > 0; min_size [m] >= 0 and finite (0 keeps
/// every cell). Cost: O(cells of the clusters met); no allocation once the buffers have grown.
void splitFrontierClusters(const Grid<std::uint8_t>& frontier_mask, double resolution,
                           std::span<const int> frontier_cells, double min_size,
                           std::vector<int>& kept, std::vector<int>& ignored,
                           FrontierClusterScratch& scratch);

}  // namespace dc
