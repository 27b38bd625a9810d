#pragma once
// Frontier seeking, a fallback for robots without frontiers that makes them useful: instead of
// geodesic Voronoi coverage (include/discoverage/explore/coverage_fallback.hpp), such a robot
// heads along its geodesic path for a frontier cell of another robot's Voronoi cell, as every
// robot of Yamauchi's multi-robot exploration heads for its nearest frontier ("Frontier-based
// exploration using multiple robots", Agents 1998). Once it is nearer to some frontier cells
// than their owner, the partition gives them to it and it explores again. Beyond the paper, used
// by discoverage-endgame (seek_frontier).
//
// Which cells (distances geodesic, r the sensing radius): a frontier cell q of another robot's
// Voronoi cell is a target of robot i when
//  * its owner is farther from it than beyond * r: a nearer one the owner's next looks clear,
//    and a robot sent there arrives when it is gone;
//  * d_i(q) <= d_owner(q) + compete * r: robot i is at most that much farther than the owner, so
//    it takes over a part of the owner's frontier soon after it starts. A frontier far beyond
//    its owner but farther still from robot i is the owner's to finish: sending robot i across
//    the map there lengthened the team's path in 12 of the survey's 16 maps with four robots,
//    by up to a quarter (docs/endgame.md).
// Robot i takes the target nearest to it (the lowest cell index on ties). A robot without a
// target is left to the coverage fallback.
//
// Cost per seeking robot and iteration: one pass over the frontier cells keeps those whose
// straight-line distance allows the second condition (no path is shorter), and most seeks end
// there; otherwise a single-source geodesic field of its own, bounded: the search ends once the
// nearest target is known (out to the nearest candidate plus compete * r, doubled until a target
// is settled or none can be, so at most about twice the search to its target), plus one
// first-corner walk. Memory: one field and its scratch, grown once.

#include <cstdint>
#include <span>
#include <vector>

#include "discoverage/explore/strategy.hpp"

namespace dc {

/// Which frontier cells a seeking robot may head for, in sensing radii (geodesic).
struct SeekOptions {
  double beyond = 1.0;   ///< the owner is farther from the cell than this [-], >= 0
  double compete = 1.0;  ///< the seeker is at most this much farther than the owner [-]; 0 = any
};

/// Reusable buffers of seekFrontierDecisions() (opaque): one per strategy object; no allocation
/// once they have grown to the map and frontier size.
class SeekScratch {
 public:
  /// Bytes of heap storage the buffers hold now (capacities).
  std::size_t memoryBytes() const;
  /// What memoryBytes() comes to after seeks on `geometry` in `mode` [bytes].
  static std::size_t estimateMemoryBytes(const GridGeometry& geometry, DistanceMode mode);

 private:
  friend struct SeekScratchAccess;  // src/explore/frontier_seek.cpp
  GeodesicField field_;
  GeodesicScratch geodesic_;
  std::vector<int> candidates_;  // frontier cells whose owner is beyond `beyond`
  std::vector<int> near_;        // those of them near enough to one robot (straight line)
};

/// For every robot i with wanted[i] != 0 that has a target (above; a lone robot has none):
/// writes a Cover decision toward the first corner of its geodesic path to it (heading, goal
/// distance to that corner's centre [m], stop_at_goal) and sets wanted[i] = 0. The others keep
/// wanted[i] and their decision, for the coverage fallback. Reads the owners' distances from
/// view.field; on a bounded one (complete false) it seeks nothing, since a robot left to the
/// fallback makes the caller compute the complete field and ask again (Strategy::fieldDemand).
/// Contract (asserted): view.sensor_range > 0; options within their ranges.
void seekFrontierDecisions(const TeamView& view, const SeekOptions& options,
                           std::span<std::uint8_t> wanted, std::span<Decision> decisions,
                           SeekScratch& scratch);

}  // namespace dc
