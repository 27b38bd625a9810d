#pragma once
// Omnidirectional range sensor with line of sight, writing what it sees into a BeliefMap.
//
// Definition (the contract every kernel here meets exactly): a cell is seen from world position p
// [m] with range r [m] when its centre c satisfies inSensorRange(c, p, r) (closed disk) and
// segmentClear(truth_blocking, geometry, p, c) holds (include/discoverage/core/line_of_sight.hpp:
// conservative, symmetric; the seen cell itself may be an obstacle). An obstacle or void cell in
// range is also seen when a sight line reaches the middle of one of its faces turned toward p
// (blockerSurfaceVisible): a ray hits its surface. Without that, a wall seen at a grazing angle
// stays unknown (every line to a wall cell's centre then touches its neighbour in the wall) and
// robots would have to drive along every wall to "see" it. Nothing is seen from a position
// outside the map. Seen free cells become Knowledge::Free, seen obstacle and void cells
// Knowledge::Obstacle.
//
// The fast kernel (sense) decides most cells without tracing a ray, using two per-call angular
// tables around p, and falls back to segmentClear for every cell it cannot decide with a safety
// margin, so its result equals the per-cell reference (senseReference) exactly; see sensor.cpp.

#include <cstdint>
#include <vector>

#include "discoverage/core/belief_map.hpp"
#include "discoverage/core/cell_state.hpp"
#include "discoverage/core/geometry.hpp"
#include "discoverage/core/grid.hpp"
#include "discoverage/core/line_of_sight.hpp"

namespace dc {

/// Closed-disk range test shared by all kernels: |centre - position|² <= range², world units [m].
inline bool inSensorRange(Vec2 centre, Vec2 position, double range) {
  const double dx = centre.x - position.x;
  const double dy = centre.y - position.y;
  return dx * dx + dy * dy <= range * range;
}

/// Reusable buffers of the sensor kernel: create once per thread, pass to every call. After the
/// buffers have grown to the largest range used, sense() does not allocate. The buffers are
/// private to the kernel; only the statistics are yours to read and reset.
class SensorScratch {
 public:
  /// Statistics, accumulated over calls (reset them freely): rays traced with segmentClear and
  /// cells decided by the angular tables.
  std::uint64_t rays_traced = 0;
  std::uint64_t cells_decided = 0;
  /// Calls that built the angular tables, and calls that traced every target instead because the
  /// targets were few against the blockers to stamp (positions on grid lines count in neither).
  std::uint64_t table_calls = 0;
  std::uint64_t traced_calls = 0;

 private:
  friend struct SensorScratchAccess;  // src/core/sensor.cpp
  struct Buffers {
    std::vector<int> targets;          // unknown cells in range of the current call
    std::vector<double> clear_dist;    // per angular bin: nearest blocker touching the bin [cells]
    std::vector<double> shadow_dist;   // per angular bin: nearest full shadow start [cells]
    std::vector<int> hidden_blockers;  // blocking targets whose centre is hidden
    std::vector<int> blockers;         // blocking cells of the window, but the sensor's own cell
  };
  Buffers buffers_;
};

/// Senses from world position `position` [m] with range `range` [m] > 0 and records the result in
/// `belief` (see the definition at the top of this file). `truth_blocking` is truth.cells itself
/// (what blocks there is nonzero) or blockingMask(truth); belief, truth and truth_blocking must
/// have the same geometry. Cells already
/// known in `belief` are skipped (they cannot change). Returns the number of cells that changed.
/// Cost: O((r/res)²) plus one ray per cell the angular tables cannot decide (near shadow edges);
/// when the unknown cells in range are few, one ray each, O(targets · r/res) instead.
int sense(const TruthMap& truth, BlockingView truth_blocking, Vec2 position, double range,
          BeliefMap& belief, SensorScratch& scratch);

/// Reference kernel with the same contract as sense(): one segmentClear per cell in range
/// (O((r/res)³)). Meant for tests and benchmarks.
int senseReference(const TruthMap& truth, BlockingView truth_blocking, Vec2 position,
                   double range, BeliefMap& belief);

/// True when the segment from `pg` (grid units) to the middle of a face of blocking cell `b` turned
/// toward `pg` (moved 1e-3 cells inside b) is clear: the sensor's ray hits b's surface.
bool blockerSurfaceVisible(BlockingView truth_blocking, Vec2 pg, Cell b);

/// truth_blocking[i] = 1 for Truth::Obstacle and Truth::Void, 0 for Truth::Free: a 0/1 copy of what
/// truth.cells already says (for tests and tools that want a plain mask).
Grid<std::uint8_t> blockingMask(const TruthMap& truth);

}  // namespace dc
