#pragma once
// What a run will hold in memory, from the map size, the robot count and the options, before
// anything is allocated: apps compare it with a memory budget and refuse a run that cannot fit
// (docs/reliability.md). The estimate is a sum of named terms, one per structure, each computed by
// the structure's own estimate function next to its memoryBytes() accessor (tested against it).
//
//   const dc::MemoryEstimate e = dc::estimateRunMemory(truth.geometry, config, *strategy);
//   if (e.total() > budget) ...

#include <cstdint>
#include <string_view>
#include <vector>

#include "discoverage/core/grid.hpp"
#include "discoverage/explore/strategy.hpp"
#include "discoverage/sim/config.hpp"

namespace dc {

/// One structure's share of an estimate.
struct MemoryTerm {
  std::string_view name;  ///< e.g. "belief map", "geodesic search"
  std::uint64_t bytes = 0;
};

struct MemoryEstimate {
  std::vector<MemoryTerm> terms;
  std::uint64_t total() const {
    std::uint64_t sum = 0;
    for (const MemoryTerm& t : terms) sum += t.bytes;
    return sum;
  }
};

/// Heap memory [bytes] a Simulation of `config` on a map of `geometry` holds while it runs, with
/// `strategy` deciding (the object the run will use; only its estimateMemoryBytes() is read):
/// ground truth and its blocking mask, the belief map, the team planner (masks, geodesic and
/// direction fields with their scratch, partition), the strategy's own buffers, under limited
/// communication (config.comm) each robot's own map, log, messages and planner
/// (TeamKnowledge::estimateMemoryBytes), and the recorded history up to the iteration cap
/// (effectiveIterationCap). The automatic cap grows with the explorable area, which is known
/// only once the run is made: `explorable_bound_m2` [m²] bounds it from above, e.g. the map's free
/// area (TruthMap::freeArea()); < 0 (the default) takes the whole map's area.
/// Frontier-sized lists are counted for up to a
/// sixteenth of the cells being frontier at once. The robot count is config.starts.size(), or
/// config.robot_count when no starts are given. Not counted: the map file and decoded image while
/// loading (freed before the run starts), and what apps add (pictures, output buffers).
/// Simulation::memoryBytes() reports the same structures of a constructed run.
MemoryEstimate estimateRunMemory(const GridGeometry& geometry, const SimConfig& config,
                                 const Strategy& strategy, double explorable_bound_m2 = -1.0);

}  // namespace dc
