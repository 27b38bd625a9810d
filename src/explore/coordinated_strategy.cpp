#include "discoverage/explore/coordinated_strategy.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "discoverage/explore/frontier_targets.hpp"

namespace dc {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Whether e(p, t) can be (0, 0) for a reached target t other than p's own cell o on the
// single-source field of p: e is zero only where the first corner's centre is p, so only when p is
// o's centre and t's first corner is o. o is a seed (its own first corner), and so are the
// neighbours a robot can step to, so t's first corner is o only through a chain that steps from o
// itself: in Octile only o's 8 neighbours can have o as their parent, which seeding rules out but
// for float ties; in AnyAngle any cell may have o as its pivot.
bool zeroDirectionPossible(const GeodesicField& field, const GridGeometry& geo, Vec2 p) {
  const int o = geo.index(geo.cellAt(p));
  if (geo.cellCentre(o) != p) return false;
  if (field.mode == DistanceMode::AnyAngle) return true;
  const Cell c = geo.cellOf(o);
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const Cell u{c.x + dx, c.y + dy};
      if ((dx != 0 || dy != 0) && geo.contains(u) && field.parent(geo.index(u)) == o) return true;
    }
  return false;
}
}  // namespace

CoordinatedStrategy::CoordinatedStrategy(const ParameterValues& v)
    : beta_(v.at(0)), utility_range_(v.at(1)), values_(v) {
  assert(v.size() == kParameters.size());
}

void CoordinatedStrategy::computeRobotFields(const TeamView& view) {
  const std::size_t n = view.positions.size();
  field_of_.resize(n);
  directions_of_.resize(n);
  // This strategy asks for the complete shared field (default FieldDemand), and with one source
  // that is exactly the field computed below: same mask, metric, source and direction rule.
  if (n == 1) {
    field_of_[0] = &view.field;
    directions_of_[0] = &view.directions;
    return;
  }
  // Grows once for a team; resize keeps the existing fields' buffers.
  if (fields_.size() < n) {
    fields_.resize(n);
    directions_.resize(n);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::span<const Vec2> source = view.positions.subspan(i, 1);
    // Same metric as the shared field, so that a lone robot's costs equal MinDist's distances.
    computeGeodesicField(view.traversable, view.geometry, source, view.field.mode, fields_[i],
                         geodesic_scratch_);
    field_of_[i] = &fields_[i];
    // The assignment needs from the directions only which targets have e(p, t) != 0, and that is
    // every reached one unless zeroDirectionPossible(); the first corner of the one target a robot
    // gets is then found by its parent chain (firstCornerOf, equal to the field's).
    directions_of_[i] = nullptr;
    if (zeroDirectionPossible(fields_[i], view.geometry, source[0])) {
      computeDirectionField(view.blocking, view.geometry, source, fields_[i], directions_[i],
                            direction_scratch_);
      directions_of_[i] = &directions_[i];
    }
  }
}

double CoordinatedStrategy::computeCosts(const TeamView& view) {
  const GridGeometry& geo = view.geometry;
  // The partition groups cells by Voronoi owner; one global index order makes the tie rule
  // independent of the partition.
  targets_.assign(view.frontiers.cells.begin(), view.frontiers.cells.end());
  std::sort(targets_.begin(), targets_.end());
  target_xy_.clear();
  for (int t : targets_) target_xy_.push_back(geo.cellCentre(t));

  const std::size_t n = view.positions.size(), count = targets_.size();
  cost_.assign(n * count, kInf);
  double longest = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = view.positions[i];
    const DirectionField* directions = directions_of_[i];
    for (std::size_t k = 0; k < count; ++k) {
      const int t = targets_[k];
      // A target has a direction to leave in: reached, and not the robot's own cell (left out as
      // in MinDist). Without a direction field every reached target has one.
      if (view.isOwnCell(static_cast<int>(i), t)) continue;
      if (field_of_[i]->owner[t] < 0) continue;
      if (directions && squaredNorm(firstSegmentDirection(geo, p, *directions, t)) == 0.0) continue;
      const double d = field_of_[i]->distance[t];
      cost_[i * count + k] = d;
      longest = std::max(longest, d);
    }
  }
  return longest;
}

void CoordinatedStrategy::assignNearest(double longest) {
  assignments_.clear();
  std::size_t best = targets_.size();
  double best_d = kInf;
  // Strict <: the lowest cell index on ties, as in assignGreedily.
  for (std::size_t k = 0; k < targets_.size(); ++k) {
    if (cost_[k] < best_d) {
      best_d = cost_[k];
      best = k;
    }
  }
  if (best == targets_.size()) return;
  assignments_.push_back({0, targets_[best], 1.0 - beta_ * (best_d / longest)});
}

void CoordinatedStrategy::assignGreedily(double range) {
  const std::size_t count = targets_.size();
  const std::size_t n = assigned_.size();
  utility_.assign(count, 1.0);
  assignments_.clear();
  const double inv_range = 1.0 / range;
  const double range2 = range * range;
  for (std::size_t round = 0; round < n; ++round) {
    Assignment best;
    double best_score = -kInf;
    for (std::size_t i = 0; i < n; ++i) {
      if (assigned_[i]) continue;
      const double* cost = cost_.data() + i * count;
      for (std::size_t k = 0; k < count; ++k) {
        if (cost[k] == kInf) continue;
        const double s = utility_[k] - beta_ * cost[k];
        // Strict >: robot-major, ascending-cell scan keeps the lowest robot, then cell, on ties.
        if (s > best_score) {
          best_score = s;
          best = {static_cast<int>(i), static_cast<int>(k), s};
        }
      }
    }
    if (best.robot < 0) break;  // nobody left can reach a target
    assigned_[static_cast<std::size_t>(best.robot)] = 1;
    const Vec2 c = target_xy_[static_cast<std::size_t>(best.target)];
    for (std::size_t k = 0; k < count; ++k) {
      const double d2 = squaredNorm(target_xy_[k] - c);
      if (d2 < range2) utility_[k] -= 1.0 - std::sqrt(d2) * inv_range;
    }
    best.target = targets_[static_cast<std::size_t>(best.target)];
    assignments_.push_back(best);
  }
}

void CoordinatedStrategy::decide(const TeamView& view, std::span<Decision> decisions) {
  const int n = view.robotCount();
  assert(static_cast<int>(decisions.size()) == n);
  const double range = utility_range_ > 0.0 ? utility_range_ : view.sensor_range;
  assert(range > 0.0 && "TeamView::sensor_range must be set when utility_range is 0");

  computeRobotFields(view);
  const double longest = computeCosts(view);
  if (n == 1 && beta_ > 0.0) {
    assignNearest(longest);
  } else {
    if (longest > 0.0) {
      const double inv = 1.0 / longest;
      for (double& c : cost_)
        if (c != kInf) c *= inv;
    }
    assigned_.assign(static_cast<std::size_t>(n), 0);
    assignGreedily(range);
  }

  needs_coverage_.assign(static_cast<std::size_t>(n), 1);
  const GridGeometry& geo = view.geometry;
  for (const Assignment& a : assignments_) {
    const std::size_t i = static_cast<std::size_t>(a.robot);
    const Vec2 p = view.positions[i];
    const int corner = directions_of_[i]
                           ? directions_of_[i]->first_corner[a.target]
                           : firstCornerOf(view.blocking, geo, p, *field_of_[i], a.target);
    // Every assigned target has a first segment (computeCosts left out the others).
    [[maybe_unused]] const bool steered =
        steerToCorner(geo, p, corner, RobotMode::Explore, decisions[i]);
    assert(steered);
    needs_coverage_[i] = 0;
  }
  coverageDecisions(view, needs_coverage_, 0.5 * view.speed, decisions, coverage_);
}

std::size_t CoordinatedStrategy::memoryBytes() const {
  std::size_t bytes = geodesic_scratch_.memoryBytes() + direction_scratch_.memoryBytes() +
                      capacityBytes(targets_) + capacityBytes(target_xy_) + capacityBytes(cost_) +
                      capacityBytes(utility_);
  for (const GeodesicField& f : fields_) bytes += dc::memoryBytes(f);
  for (const DirectionField& d : directions_) bytes += dc::memoryBytes(d);
  return bytes;
}

std::size_t CoordinatedStrategy::estimateMemoryBytes(const GridGeometry& geometry, int robot_count,
                                                     DistanceMode mode) const {
  if (robot_count < 2) return 0;
  const auto robots = static_cast<std::size_t>(robot_count);
  const std::size_t targets = 2 * (static_cast<std::size_t>(geometry.cellCount()) / 16 + 1);
  return robots * (estimateFieldBytes(geometry, mode) + estimateDirectionFieldBytes(geometry)) +
         GeodesicScratch::estimateMemoryBytes(geometry, mode) +
         DirectionScratch::estimateMemoryBytes(geometry) +
         targets * (sizeof(int) + sizeof(Vec2) + sizeof(double) + robots * sizeof(double));
}

}  // namespace dc
