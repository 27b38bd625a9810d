#include "discoverage/explore/coverage_fallback.hpp"

#include <cassert>
#include <chrono>
#include <limits>

namespace dc {

struct CoverageScratchAccess {
  using Buffers = CoverageScratch::Buffers;
  static Buffers& of(CoverageScratch& s) { return s.buffers_; }
};

void coverageDecisions(const TeamView& view, std::span<const std::uint8_t> needs_coverage,
                       double arrive_tolerance, std::span<Decision> decisions,
                       CoverageScratch& scratch) {
  CoverageScratchAccess::Buffers& s = CoverageScratchAccess::of(scratch);
  const int n = view.robotCount();
  assert(static_cast<int>(needs_coverage.size()) == n);
  assert(static_cast<int>(decisions.size()) == n);
  bool any = false;
  for (int i = 0; i < n; ++i) any = any || needs_coverage[i];
  if (!any) return;
  const auto t0 = view.times ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};

  s.sum_x.assign(n, 0);
  s.sum_y.assign(n, 0);
  s.count.assign(n, 0);
  s.best_d2.assign(n, std::numeric_limits<double>::infinity());
  s.target.assign(n, -1);
  const GridGeometry& geo = view.geometry;
  // Row-major passes over the owner grid read memory in order (the settle order jumps between the
  // robots' wavefronts); f(x, y, o) for every cell owned by a robot o that needs coverage.
  auto forEachCoveredCell = [&](auto&& f) {
    const std::int16_t* owner = view.field.owner.data();
    for (int y = 0; y < geo.height; ++y) {
      const std::int16_t* row = owner + static_cast<std::ptrdiff_t>(y) * geo.width;
      for (int x = 0; x < geo.width; ++x) {
        const int o = row[x];
        if (o >= 0 && needs_coverage[static_cast<std::size_t>(o)]) f(x, y, static_cast<std::size_t>(o));
      }
    }
  };
  // Uniform density (phi = 1) over the known traversable part of each cell. Integer sums of cell
  // indices make the centroid exact, independent of the visiting order.
  forEachCoveredCell([&](int x, int y, std::size_t o) {
    s.sum_x[o] += x;
    s.sum_y[o] += y;
    ++s.count[o];
  });
  // Centroids in grid units (cell centres at index + 0.5).
  s.centroid.resize(static_cast<std::size_t>(n));
  for (std::size_t o = 0; o < static_cast<std::size_t>(n); ++o) {
    if (s.count[o] == 0) continue;
    const auto c = static_cast<double>(s.count[o]);
    s.centroid[o] = {static_cast<double>(s.sum_x[o]) / c + 0.5, static_cast<double>(s.sum_y[o]) / c + 0.5};
  }
  forEachCoveredCell([&](int x, int y, std::size_t o) {
    const double dx = x + 0.5 - s.centroid[o].x;
    const double dy = y + 0.5 - s.centroid[o].y;
    const double d2 = dx * dx + dy * dy;
    // Strict < keeps the lowest cell index on ties: deterministic.
    if (d2 < s.best_d2[o]) {
      s.best_d2[o] = d2;
      s.target[o] = y * geo.width + x;
    }
  });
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
