#include "discoverage/explore/mindist_strategy.hpp"

#include <cassert>

#include "discoverage/explore/frontier_targets.hpp"

namespace dc {

int MinDistStrategy::nearestFrontier(const TeamView& view, int robot) {
  int best = -1;
  float best_d = 0.0f;
  for (int q : view.frontiers.of(robot)) {
    const float d = view.field.distance[q];
    if (view.isOwnCell(robot, q)) continue;
    if (best < 0 || d < best_d || (d == best_d && q < best)) {
      best = q;
      best_d = d;
    }
  }
  return best;
}

void MinDistStrategy::decide(const TeamView& view, std::span<Decision> decisions) {
  const int n = view.robotCount();
  assert(static_cast<int>(decisions.size()) == n);
  needs_coverage_.assign(n, 0);
  for (int i = 0; i < n; ++i) {
    const int q = nearestFrontier(view, i);
    if (q < 0 || !steerToward(view, i, q, decisions[i])) needs_coverage_[i] = 1;
  }
  coverageDecisions(view, needs_coverage_, 0.5 * view.speed, decisions, coverage_);
}

}  // namespace dc
