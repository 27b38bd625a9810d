#pragma once
// Geodesic Voronoi coverage, the fallback for robots without frontiers (paper V-B, after
// Breitenmoser et al., "Voronoi coverage of non-convex environments with a group of networked
// robots", ICRA 2010, with Dijkstra paths as in the paper): each such robot moves along its
// geodesic path toward the centroid of its geodesic Voronoi cell (one Lloyd step per iteration).
// A centroid outside the cell (non-convex cells) is replaced by the owned cell nearest to it.

#include <cstdint>
#include <span>
#include <vector>

#include "discoverage/explore/strategy.hpp"

namespace dc {

/// Reusable buffers of coverageDecisions() (opaque): one per strategy object; no allocation once
/// they have grown to the team size.
class CoverageScratch {
 public:
  /// The target cell of every robot in the last call (-1: none, or the robot needed no coverage).
  std::span<const int> targets() const { return buffers_.target; }

 private:
  friend struct CoverageScratchAccess;  // src/explore/coverage_fallback.cpp
  struct Buffers {
    std::vector<std::int64_t> sum_x, sum_y, count;  // per robot: sums of owned cell indices, cells
    std::vector<Vec2> centroid;                     // per robot [grid units]
    std::vector<double> best_d2;                    // per robot [grid units²]
    std::vector<int> target;
    std::vector<std::uint8_t> wanted;
  };
  Buffers buffers_;
};

/// Writes a Cover (or Idle) decision for every robot i with needs_coverage[i] != 0, leaving the
/// others untouched. The target of robot i is its owned cell whose centre is nearest to the exact
/// centroid of its owned cells (the lowest cell index on ties). Cost: two sequential passes over
/// the owner grid, shared by all such robots.
/// `arrive_tolerance` [m]: a robot closer than this to its target cell centre is Idle.
void coverageDecisions(const TeamView& view, std::span<const std::uint8_t> needs_coverage,
                       double arrive_tolerance, std::span<Decision> decisions,
                       CoverageScratch& scratch);

}  // namespace dc
