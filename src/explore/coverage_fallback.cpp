#include "discoverage/explore/coverage_fallback.hpp"

#include <cassert>
#include <chrono>
#include <limits>

namespace dc {

void coverageDecisions(const TeamView& view, std::span<const std::uint8_t> needs_coverage,
                       double arrive_tolerance, std::span<Decision> decisions,
                       CoverageScratch& s) {
  const int n = view.robotCount();
  assert(static_cast<int>(needs_coverage.size()) == n);
  assert(static_cast<int>(decisions.size()) == n);
  bool any = false;
  for (int i = 0; i < n; ++i) any = any || needs_coverage[i];
  if (!any) return;
  const auto t0 = view.times ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};

  s.sum_x.assign(n, 0.0);
  s.sum_y.assign(n, 0.0);
  s.count.assign(n, 0.0);
  s.best_d2.assign(n, std::numeric_limits<double>::infinity());
  s.target.assign(n, -1);
  const GridGeometry& geo = view.geometry;
  const auto& owner = view.field.owner;
  // Uniform density (phi = 1) over the known traversable part of each cell.
  for (int cell : view.field.order) {
    const int o = owner[cell];
    if (!needs_coverage[o]) continue;
    const Vec2 c = geo.cellCentre(cell);
    s.sum_x[o] += c.x;
    s.sum_y[o] += c.y;
    s.count[o] += 1.0;
  }
  for (int cell : view.field.order) {
    const int o = owner[cell];
    if (!needs_coverage[o] || s.count[o] == 0.0) continue;
    const Vec2 centroid{s.sum_x[o] / s.count[o], s.sum_y[o] / s.count[o]};
    const double d2 = squaredNorm(geo.cellCentre(cell) - centroid);
    // Strict < keeps the first cell in settle order on ties: deterministic.
    if (d2 < s.best_d2[o]) {
      s.best_d2[o] = d2;
      s.target[o] = cell;
    }
  }
  for (int i = 0; i < n; ++i) {
    if (!needs_coverage[i]) continue;
    Decision& d = decisions[i];
    d.heading = view.headings[i];
    d.goal_distance = 0.0;
    d.mode = RobotMode::Idle;
    const int target = s.target[i];
    if (target < 0) continue;
    const Vec2 p = view.positions[i];
    const Vec2 goal = geo.cellCentre(target);
    if (distance(p, goal) <= arrive_tolerance) continue;
    const Vec2 e = firstSegmentDirection(geo, p, view.directions, target);
    if (squaredNorm(e) == 0.0) continue;
    d.mode = RobotMode::Cover;
    d.heading = angleOf(e);
    // Along the first segment, stop at the first corner (or the target when visible).
    const int corner = view.directions.first_corner[target];
    d.goal_distance = distance(p, geo.cellCentre(corner >= 0 ? corner : target));
  }
  if (view.times)
    view.times->fallback_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace dc
