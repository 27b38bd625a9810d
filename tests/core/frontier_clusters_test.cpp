#include "discoverage/core/frontier_clusters.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace dc {
namespace {

// Mask cells in row-major order, as a frontier list.
std::vector<int> cellsOf(const Grid<std::uint8_t>& mask) {
  std::vector<int> out;
  for (int i = 0; i < mask.size(); ++i)
    if (mask[i]) out.push_back(i);
  return out;
}

// Cell count of the 8-connected component of `start`, by a fresh breadth-first flood fill.
int naiveClusterCells(const Grid<std::uint8_t>& mask, int start) {
  std::vector<char> seen(static_cast<std::size_t>(mask.size()), 0);
  std::vector<int> queue{start};
  seen[static_cast<std::size_t>(start)] = 1;
  for (std::size_t k = 0; k < queue.size(); ++k) {
    const Cell c = mask.cellOf(queue[k]);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (!mask.contains(c.x + dx, c.y + dy)) continue;
        const int n = mask.index(c.x + dx, c.y + dy);
        if (!mask[n] || seen[static_cast<std::size_t>(n)]) continue;
        seen[static_cast<std::size_t>(n)] = 1;
        queue.push_back(n);
      }
  }
  return static_cast<int>(queue.size());
}

// 8 x 4 cells of 0.1 m: a 1-cell cluster at (0, 0) and a 5-cell one, an L with a diagonal step.
Grid<std::uint8_t> oneAndFive() {
  Grid<std::uint8_t> m(8, 4, 0);
  m.at(0, 0) = 1;
  m.at(4, 0) = m.at(5, 1) = m.at(5, 2) = m.at(5, 3) = m.at(6, 3) = 1;
  return m;
}

TEST(FrontierClusters, SplitsByClusterSizeInMetres) {
  const Grid<std::uint8_t> m = oneAndFive();
  const std::vector<int> all = cellsOf(m);
  std::vector<int> kept, ignored;
  FrontierClusterScratch scratch;
  // 0.1 m < 0.3 m <= 0.5 m: the single cell is ignored, the five kept.
  splitFrontierClusters(m, 0.1, all, 0.3, kept, ignored, scratch);
  EXPECT_EQ(ignored, std::vector<int>{m.index(0, 0)});
  EXPECT_EQ(kept, (std::vector<int>{m.index(4, 0), m.index(5, 1), m.index(5, 2), m.index(5, 3),
                                    m.index(6, 3)}));
  // Exactly the size keeps (5 × 0.1 m reaches 0.5 m); just above it ignores all.
  splitFrontierClusters(m, 0.1, all, 0.5, kept, ignored, scratch);
  EXPECT_EQ(kept.size(), 5u);
  splitFrontierClusters(m, 0.1, all, 0.5001, kept, ignored, scratch);
  EXPECT_TRUE(kept.empty());
  EXPECT_EQ(ignored, all);
  // 0 keeps everything; a coarser grid makes the same cells bigger.
  splitFrontierClusters(m, 0.1, all, 0.0, kept, ignored, scratch);
  EXPECT_EQ(kept, all);
  EXPECT_TRUE(ignored.empty());
  splitFrontierClusters(m, 0.5, all, 0.3, kept, ignored, scratch);
  EXPECT_EQ(kept, all);
  // The output follows the order of the list; a cluster counts its mask cells even when the list
  // names only some of them.
  const std::vector<int> some{m.index(6, 3), m.index(0, 0)};
  splitFrontierClusters(m, 0.1, some, 0.3, kept, ignored, scratch);
  EXPECT_EQ(kept, std::vector<int>{m.index(6, 3)});
  EXPECT_EQ(ignored, std::vector<int>{m.index(0, 0)});
  EXPECT_TRUE(std::all_of(scratch.cluster_size.begin(), scratch.cluster_size.end(),
                          [](std::int32_t s) { return s == 0; }));
}

TEST(FrontierClusters, MatchesANaiveFloodFillOnRandomMasks) {
  std::mt19937_64 rng(20);
  FrontierClusterScratch scratch;  // reused across grids of different sizes
  std::vector<int> kept, ignored;
  for (int trial = 0; trial < 200; ++trial) {
    const int w = 1 + static_cast<int>(rng() % 24), h = 1 + static_cast<int>(rng() % 24);
    const auto density = static_cast<unsigned>(rng() % 60);  // [%]
    Grid<std::uint8_t> m(w, h, 0);
    for (int i = 0; i < m.size(); ++i) m[i] = rng() % 100 < density ? 1 : 0;
    std::vector<int> list = cellsOf(m);
    std::shuffle(list.begin(), list.end(), rng);
    const double resolution = 0.05 * static_cast<double>(1 + rng() % 4);
    const double min_size = resolution * static_cast<double>(rng() % 8);
    splitFrontierClusters(m, resolution, list, min_size, kept, ignored, scratch);
    std::vector<int> want_kept, want_ignored;
    for (const int c : list)
      (naiveClusterCells(m, c) * resolution >= min_size - 1e-12 ? want_kept : want_ignored)
          .push_back(c);
    ASSERT_EQ(kept, want_kept) << "trial " << trial;
    ASSERT_EQ(ignored, want_ignored) << "trial " << trial;
  }
}

}  // namespace
}  // namespace dc
