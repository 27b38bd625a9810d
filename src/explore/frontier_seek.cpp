#include "discoverage/explore/frontier_seek.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <limits>

#include "discoverage/core/direction_field.hpp"
#include "discoverage/explore/frontier_targets.hpp"

namespace dc {

struct SeekScratchAccess {
  static GeodesicField& field(SeekScratch& s) { return s.field_; }
  static GeodesicScratch& geodesic(SeekScratch& s) { return s.geodesic_; }
  static std::vector<int>& candidates(SeekScratch& s) { return s.candidates_; }
  static std::vector<int>& near(SeekScratch& s) { return s.near_; }
};

std::size_t SeekScratch::memoryBytes() const {
  return dc::memoryBytes(field_) + geodesic_.memoryBytes() +
         (candidates_.capacity() + near_.capacity()) * sizeof(int);
}

std::size_t SeekScratch::estimateMemoryBytes(const GridGeometry& geometry, DistanceMode mode) {
  // Frontier cells as the coordinated strategy counts its targets: at most one cell in 8 of a
  // map is frontier in practice, twice that for margin.
  const std::size_t candidates = 2 * (static_cast<std::size_t>(geometry.cellCount()) / 16 + 1);
  return estimateFieldBytes(geometry, mode) + GeodesicScratch::estimateMemoryBytes(geometry, mode) +
         2 * candidates * sizeof(int);
}

namespace {

// The target among `candidates` (other robots' frontier cells) on the seeking robot's own field
// `field`: the nearest reached one within `compete` [m] of its owner's distance (any with
// compete 0); -1 when none.
int nearestTarget(const TeamView& view, const GeodesicField& field, std::span<const int> candidates,
                  double compete) {
  int best = -1;
  float best_d = 0.0f;
  for (const int q : candidates) {
    if (field.owner[q] < 0) continue;
    const float d = field.distance[q];
    if (compete > 0.0 && d - view.field.distance[q] > compete) continue;
    if (best < 0 || d < best_d || (d == best_d && q < best)) {
      best = q;
      best_d = d;
    }
  }
  return best;
}

// Whether some candidate the search has not settled could still be a target: its owner's
// distance plus compete [m] is at least the search's reach.
bool farEnough(const TeamView& view, const GeodesicField& field, std::span<const int> candidates,
               double compete) {
  for (const int q : candidates)
    if (field.owner[q] < 0 && view.field.distance[q] + compete >= field.reach) return true;
  return false;
}

}  // namespace

void seekFrontierDecisions(const TeamView& view, const SeekOptions& options,
                           std::span<std::uint8_t> wanted, std::span<Decision> decisions,
                           SeekScratch& scratch) {
  const int n = view.robotCount();
  assert(static_cast<int>(wanted.size()) == n && static_cast<int>(decisions.size()) == n);
  assert(view.sensor_range > 0.0 && options.beyond >= 0.0 && options.compete >= 0.0);
  // A lone robot's frontier cells are all its own: there is nothing to seek.
  if (n < 2 || !view.field.complete ||
      std::none_of(wanted.begin(), wanted.end(), [](std::uint8_t w) { return w != 0; }))
    return;
  using Clock = std::chrono::steady_clock;
  const auto t0 = view.times ? Clock::now() : Clock::time_point{};
  const GridGeometry& geo = view.geometry;
  const double beyond = options.beyond * view.sensor_range;
  const double compete = options.compete * view.sensor_range;
  std::vector<int>& candidates = SeekScratchAccess::candidates(scratch);
  candidates.clear();
  for (const int q : view.frontiers.cells)
    if (view.field.distance[q] > beyond) candidates.push_back(q);
  GeodesicField& field = SeekScratchAccess::field(scratch);
  for (int i = 0; i < n && !candidates.empty(); ++i) {
    if (!wanted[static_cast<std::size_t>(i)]) continue;
    const Vec2 p = view.positions[static_cast<std::size_t>(i)];
    // No path is shorter than the straight line: a cell farther from p than its owner's distance
    // plus compete is no target (the slack covers the float rounding of distances). Most seeks
    // end here without a search: in willow_garage with 4 robots, 9 in 10 searches found none.
    std::vector<int>& near = SeekScratchAccess::near(scratch);
    near.clear();
    const double slack = 1e-3 * geo.resolution;
    for (const int q : candidates)
      if (view.field.owner[q] != i && (compete == 0.0 || distance(p, geo.cellCentre(q)) - slack <=
                                                             view.field.distance[q] + compete))
        near.push_back(q);
    if (near.empty()) continue;
    // The search first reaches compete past the nearest candidate (there the target usually
    // is) and doubles that until it settles a target or no unsettled candidate can be one.
    double margin = compete;
    int target = -1;
    for (;;) {
      computeGeodesicField(view.traversable, geo, std::span<const Vec2>(&p, 1), view.field.mode,
                           field, SeekScratchAccess::geodesic(scratch),
                           GeodesicStop{near, 1.0, margin});
      target = nearestTarget(view, field, near, compete);
      // Every cell nearer than `reach` is settled: a target found below it is the nearest.
      if (field.complete || (target >= 0 && field.distance[target] < field.reach)) break;
      // An unsettled candidate lies at `reach` or farther; it can be a target only when its
      // owner's distance plus compete reaches that far.
      if (compete > 0.0 && !farEnough(view, field, near, compete)) break;
      margin = 2.0 * std::max(margin, geo.resolution);
    }
    // At the corner's centre there is no direction: the robot is left to the fallback.
    if (target >= 0 && steerToCorner(geo, p, firstCornerOf(view.blocking, geo, p, field, target),
                                     RobotMode::Cover, decisions[static_cast<std::size_t>(i)]))
      wanted[static_cast<std::size_t>(i)] = 0;
  }
  if (view.times)
    view.times->fallback_s += std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace dc
