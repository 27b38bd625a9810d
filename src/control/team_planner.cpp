#include "discoverage/control/team_planner.hpp"

#include <algorithm>
#include <cassert>

#include "discoverage/explore/frontier_targets.hpp"
#include "discoverage/explore/mindist_strategy.hpp"

namespace dc {

void TeamPlanner::updateMasks(const BeliefMap& belief) {
  const GridGeometry& geo = belief.geometry();
  const Grid<std::uint8_t>& known = belief.traversable();
  auto set = [&](int i, std::uint8_t traversable) {
    traversable_[i] = traversable;
    blocking_[i] = traversable ? 0 : 1;
  };
  if (!masks_valid_ || traversable_.width() != geo.width || traversable_.height() != geo.height) {
    traversable_ = known;
    blocking_.reset(geo.width, geo.height);
    for (int i = 0; i < blocking_.size(); ++i) blocking_[i] = traversable_[i] ? 0 : 1;
    masks_valid_ = true;
  } else {
    // The belief's traversability changes only at newly known cells and, for a new obstacle,
    // within its inflation disk; the change list covers everything since the previous round.
    // Re-applying it (two rounds on one change list) is harmless.
    for (const int i : own_cells_) set(i, known[i]);
    const bool inflating = !belief.inflationOffsets().empty() && belief.inflationRadius() > 0.0;
    for (const int i : belief.changedCells()) {
      set(i, known[i]);
      if (!inflating || belief.at(i) != Knowledge::Obstacle) continue;
      const Cell c = geo.cellOf(i);
      for (const Cell d : belief.inflationOffsets()) {
        const Cell n{c.x + d.x, c.y + d.y};
        if (geo.contains(n)) set(geo.index(n), known.at(n));
      }
    }
  }
  // A robot's own cell is always usable as a source, even if a newly sensed obstacle inflated it.
  own_cells_.clear();
  for (const Vec2 p : positions_) {
    const int i = geo.index(geo.cellAt(p));
    own_cells_.push_back(i);
    set(i, 1);
  }
}

void TeamPlanner::stageEnded(PlannerStage stage) {
  if (!timing_) return;
  const auto now = std::chrono::steady_clock::now();
  times_[stage] += std::chrono::duration<double>(now - stage_start_).count();
  stage_start_ = now;
}

void TeamPlanner::computeFields(const BeliefMap& belief, std::span<const Vec2> positions,
                                std::span<const double> headings, const Strategy& strategy,
                                bool bounded) {
  assert(positions.size() == headings.size());
  const GridGeometry& geo = belief.geometry();
  if (timing_) stage_start_ = std::chrono::steady_clock::now();
  belief_ = &belief;
  if (positions.data() != positions_.data()) positions_.assign(positions.begin(), positions.end());
  if (headings.data() != headings_.data()) headings_.assign(headings.begin(), headings.end());
  for ([[maybe_unused]] const Vec2 p : positions_) assert(geo.contains(geo.cellAt(p)));
  updateMasks(belief);
  // The belief's own list at 0, so that the default plans exactly as without the setting.
  std::span<const int> frontier = belief.frontierCells();
  ignored_frontier_.clear();
  if (settings_.min_frontier_size > 0.0) {
    splitFrontierClusters(belief.frontierMask(), geo.resolution, frontier,
                          settings_.min_frontier_size, kept_frontier_, ignored_frontier_,
                          cluster_scratch_);
    frontier = kept_frontier_;
  }
  stageEnded(PlannerStage::Masks);
  GeodesicStop stop;
  if (bounded) {
    const FieldDemand demand = strategy.fieldDemand(geo, static_cast<int>(positions_.size()));
    if (demand.factor > 0.0) stop = {frontier, demand.factor, demand.marginFor(settings_.sensor_range)};
  }
  computeGeodesicField(traversable_, geo, positions_, settings_.distance_mode, field_,
                       geodesic_scratch_, stop);
  stageEnded(PlannerStage::Geodesic);
  computeDirectionField(blocking_, geo, positions_, field_, directions_, direction_scratch_);
  stageEnded(PlannerStage::Directions);
  partitionFrontiers(frontier, field_.owner, static_cast<int>(positions_.size()),
                     partition_);
  stageEnded(PlannerStage::Partition);
}

TeamView TeamPlanner::view(DecideTimes* times) const {
  assert(belief_);
  return TeamView{belief_->geometry(), *belief_,   traversable_,        blocking_,
                  field_,              directions_, partition_,          positions_,
                  headings_,           settings_.speed, settings_.sensor_range, times};
}

void TeamPlanner::decide(Strategy& strategy, std::span<Decision> decisions, DecideTimes* times,
                         std::span<const int> identities) {
  assert(identities.empty() || identities.size() == decisions.size());
  assert(belief_ && decisions.size() == positions_.size());
  strategy.decide(view(times), decisions);
  if (!field_.complete &&
      (!strategy.boundedFieldSufficed() ||
       std::any_of(decisions.begin(), decisions.end(),
                   [](const Decision& d) { return d.mode != RobotMode::Explore; }))) {
    // The coverage fallback needs whole Voronoi cells; a strategy may need cells beyond the bound.
    computeFields(*belief_, positions_, headings_, strategy, false);
    strategy.decide(view(times), decisions);
  }
  if (settings_.break_oscillations) breakOscillations(decisions, identities);
}

void TeamPlanner::breakOscillations(std::span<Decision> decisions,
                                    std::span<const int> identities) {
  // Any change of the belief is progress: forget the cycle and hand back to the strategy. Other
  // robots at the same positions of the round would compare one robot's past with another's.
  if (belief_->knownCount() != recent_known_ || recent_.size() != positions_.size() ||
      !std::equal(identities.begin(), identities.end(), recent_ids_.begin(), recent_ids_.end())) {
    recent_.assign(positions_.size(), RecentPositions{});
    recent_known_ = belief_->knownCount();
    recent_ids_.assign(identities.begin(), identities.end());
  }
  // Cycles of the integrator repeat positions to rounding, those of the unicycle creep (see
  // kOscillationTolerance); either is far below a step that makes progress.
  const double tolerance =
      std::max(0.01 * belief_->geometry().resolution, kOscillationTolerance * settings_.speed);
  const TeamView v = view();
  for (std::size_t i = 0; i < positions_.size(); ++i) {
    RecentPositions& r = recent_[i];
    const Vec2 p = positions_[i];
    auto ago = [&r](int k) { return r.position[static_cast<std::size_t>((r.next + kOscillationWindow - k) % kOscillationWindow)]; };
    // A robot standing still (turning in place, or idle) is not cycling, and no move to remember.
    if (r.filled == 0 || distance(p, ago(1)) > tolerance) {
      for (int k = 2; k <= r.filled && !r.recovering; ++k) r.recovering = distance(p, ago(k)) <= tolerance;
      r.position[static_cast<std::size_t>(r.next)] = p;
      r.next = (r.next + 1) % kOscillationWindow;
      r.filled = std::min(r.filled + 1, kOscillationWindow);
    }
    if (!r.recovering || decisions[i].mode != RobotMode::Explore) continue;
    const int robot = static_cast<int>(i);
    const int q = MinDistStrategy::nearestFrontier(v, robot);
    Decision d;
    if (q >= 0 && steerToward(v, robot, q, d)) {
      d.stop_at_goal = true;
      decisions[i] = d;
    }
  }
}

std::size_t TeamPlanner::memoryBytes() const {
  return traversable_.capacityBytes() + blocking_.capacityBytes() + capacityBytes(own_cells_) +
         capacityBytes(positions_) + capacityBytes(headings_) + dc::memoryBytes(field_) +
         geodesic_scratch_.memoryBytes() + dc::memoryBytes(directions_) +
         direction_scratch_.memoryBytes() + capacityBytes(partition_.cells) +
         capacityBytes(partition_.offsets);
}

std::size_t TeamPlanner::estimateMemoryBytes(const GridGeometry& geometry, int robot_count,
                                             DistanceMode mode) {
  const auto n = static_cast<std::size_t>(geometry.cellCount());
  const auto robots = static_cast<std::size_t>(std::max(robot_count, 1));
  const std::size_t partition = 2 * (n / 16 + 1) * sizeof(int) + (robots + 1) * sizeof(int);
  const std::size_t per_robot = 2 * (sizeof(int) + sizeof(Vec2) + sizeof(double));
  return 2 * n + estimateFieldBytes(geometry, mode) + GeodesicScratch::estimateMemoryBytes(geometry, mode) +
         estimateDirectionFieldBytes(geometry) + DirectionScratch::estimateMemoryBytes(geometry) +
         partition + robots * per_robot;
}

}  // namespace dc
