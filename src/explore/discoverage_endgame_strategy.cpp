#include "discoverage/explore/discoverage_endgame_strategy.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "discoverage/explore/frontier_targets.hpp"
#include "discoverage/explore/mindist_strategy.hpp"

namespace dc {
namespace {

// The paper strategy's values (its kParameters order) from the variant's, matched by name: a
// tunable the variant does not declare (nearest_only) keeps the paper strategy's default.
ParameterValues paperValues(const ParameterValues& v) {
  const auto& own = DisCoverageEndgameStrategy::kParameters;
  assert(v.size() == own.size());
  ParameterValues out;
  for (const ParameterSpec& paper : DisCoverageStrategy::kParameters) {
    double value = paper.default_value;
    for (std::size_t k = 0; k < own.size(); ++k)
      if (own[k].name == paper.name) value = v[k];
    out.push_back(value);
  }
  return out;
}

// True when one of the 8 neighbours of `u` is a known obstacle.
bool besideKnownObstacle(const BeliefMap& belief, Cell u) {
  const GridGeometry& g = belief.geometry();
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const Cell w{u.x + dx, u.y + dy};
      if (g.contains(w) && belief.at(g.index(w)) == Knowledge::Obstacle) return true;
    }
  return false;
}

int findRoot(std::vector<int>& parent, int k) {
  while (parent[k] != k) {
    parent[k] = parent[parent[k]];  // path halving
    k = parent[k];
  }
  return k;
}

}  // namespace

DisCoverageEndgameStrategy::DisCoverageEndgameStrategy(const ParameterValues& v)
    : paper_(paperValues(v)),
      whole_frontier_(v.at(13) != 0.0),
      judge_range_(v.at(14)),
      remnant_length_(v.at(5)),
      collect_range_(v.at(6)),
      handover_(v.at(7) != 0.0),
      wall_gap_(v.at(8)),
      collect_behind_(v.at(9)),
      collect_alone_(v.at(10)),
      collect_length_(v.at(12)),
      seek_frontier_(v.at(15) != 0.0),
      seek_{v.at(16), v.at(17)},
      values_(v) {}

void DisCoverageEndgameStrategy::clusterCells(const GridGeometry& geometry) {
  const std::vector<int>& cells = clustered();
  const int n = static_cast<int>(cells.size());
  assert(std::is_sorted(cells.begin(), cells.end()));
  parent_.resize(n);
  for (int k = 0; k < n; ++k) parent_[k] = k;
  const auto position = [&](int q) {
    const auto it = std::lower_bound(cells.begin(), cells.end(), q);
    return it != cells.end() && *it == q ? static_cast<int>(it - cells.begin()) : -1;
  };
  const auto join = [&](int a, int b) {
    a = findRoot(parent_, a);
    b = findRoot(parent_, b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  };
  // Every 8-neighbour pair is seen once from its lower-index cell: east and the row above.
  for (int k = 0; k < n; ++k) {
    const Cell c = geometry.cellOf(cells[k]);
    const Cell next[] = {{c.x + 1, c.y}, {c.x - 1, c.y + 1}, {c.x, c.y + 1}, {c.x + 1, c.y + 1}};
    for (const Cell m : next) {
      if (!geometry.contains(m)) continue;
      const int j = position(geometry.index(m));
      if (j >= 0) join(k, j);
    }
  }
  cluster_size_.assign(n, 0);
  for (int k = 0; k < n; ++k) ++cluster_size_[findRoot(parent_, k)];
}

void DisCoverageEndgameStrategy::scanNeighbours(const TeamView& view, bool wall_gaps, bool open) {
  const GridGeometry& g = view.geometry;
  const BeliefMap& belief = view.belief;
  const std::vector<int>& cells = clustered();
  const int n = static_cast<int>(cells.size());
  gap_unknown_.assign(n, 0);
  gap_touching_.assign(n, 0);
  open_.assign(n, 0);
  for (int k = 0; k < n; ++k) {
    const int root = findRoot(parent_, k);
    const Cell c = g.cellOf(cells[k]);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const Cell u{c.x + dx, c.y + dy};
        if (!g.contains(u)) continue;
        const int q = g.index(u);
        if (!belief.isKnown(q)) {
          if (!wall_gaps) continue;
          ++gap_unknown_[root];
          gap_touching_[root] += besideKnownObstacle(belief, u) ? 1 : 0;
        } else if (open && belief.isFrontier(q) && view.field.owner[q] < 0) {
          open_[static_cast<std::size_t>(root)] = 1;
        }
      }
  }
}

bool DisCoverageEndgameStrategy::isRemnant(int root, double remnant_length, double res,
                                           double wall_gap) const {
  if (cluster_size_[root] * res > remnant_length) return false;
  if (wall_gap <= 0.0 || gap_unknown_[root] == 0) return true;
  return gap_touching_[root] >= wall_gap * gap_unknown_[root];
}

bool DisCoverageEndgameStrategy::frontierBeyond(const TeamView& view, int root,
                                                int nearest_term) {
  const double direction = terms_[static_cast<std::size_t>(nearest_term)].angle;
  const double reach = view.field.distance[terms_cells_[static_cast<std::size_t>(nearest_term)]];
  for (std::size_t k = 0; k < terms_cells_.size(); ++k) {
    if (findRoot(parent_, clusterPosition(k)) == root) continue;
    if (view.field.distance[terms_cells_[k]] <= reach) continue;
    if (std::abs(wrapAngle(terms_[k].angle - direction)) <= collect_alone_) return true;
  }
  return false;
}

DisCoverageEndgameStrategy::Rule DisCoverageEndgameStrategy::classify(const TeamView& view,
                                                                      int robot, int& nearest,
                                                                      double& largest_cluster) {
  nearest = MinDistStrategy::nearestFrontier(view, robot);
  largest_cluster = 0.0;
  sigma_ = paper_.objectiveTerms(view, robot, terms_, &terms_cells_);
  if (terms_.empty()) return Rule::None;
  choice_ = paper_.chooseHeading(terms_, view.headings[static_cast<std::size_t>(robot)]);
  if (ownClusterList()) {
    // The partition keeps each robot's cells ascending, and the terms are a subset of them in the
    // same order: one merged pass picks the judged cells and each term's position among them.
    cluster_cells_.clear();
    term_pos_.resize(terms_cells_.size());
    const double within = whole_frontier_ ? std::numeric_limits<double>::infinity()
                                          : judge_range_ * view.sensor_range;
    std::size_t k = 0;  // next term
    for (int q : view.frontiers.of(robot)) {
      if (view.isOwnCell(robot, q)) continue;
      const bool weighed = k < terms_cells_.size() && terms_cells_[k] == q;
      if (!weighed && view.field.distance[q] > within) continue;
      if (weighed) term_pos_[k++] = static_cast<int>(cluster_cells_.size());
      cluster_cells_.push_back(q);
    }
    assert(k == terms_cells_.size());
  }
  clusterCells(view.geometry);
  // The whole frontier on a bounded field: a cluster that reaches past the field may be longer,
  // and clusters may lie wholly beyond it. What such a part settles is still settled: a cluster
  // longer than a remnant here is longer in the whole, and one that ends inside the field is whole.
  const bool partial = whole_frontier_ && !view.field.complete;
  if (wall_gap_ > 0.0 || partial) scanNeighbours(view, wall_gap_ > 0.0, partial);
  const double res = view.geometry.resolution;
  const double remnant_length = remnant_length_ * view.sensor_range;
  bool not_all_remnants = false;  // some cluster of the robot's frontier is surely no remnant
  for (int k = 0; k < static_cast<int>(cluster_size_.size()); ++k) {
    if (cluster_size_[k] == 0) continue;  // not a root
    largest_cluster = std::max(largest_cluster, cluster_size_[k] * res);
    if (isRemnant(k, remnant_length, res, wall_gap_)) continue;
    const bool whole = !partial || !open_[static_cast<std::size_t>(k)];
    if (whole || cluster_size_[k] * res > remnant_length) not_all_remnants = true;
  }
  if (nearest < 0) return Rule::Objective;
  // The nearest cell may weigh below the cutoff (fixed sigma): it then has no cluster here and
  // the paper objective decides, as it does not see it either.
  const auto it = std::lower_bound(terms_cells_.begin(), terms_cells_.end(), nearest);
  if (it == terms_cells_.end() || *it != nearest) return Rule::Objective;
  const int nearest_term = static_cast<int>(it - terms_cells_.begin());
  const int root = findRoot(parent_, clusterPosition(static_cast<std::size_t>(nearest_term)));
  const bool in_range = view.field.distance[nearest] <= collect_range_ * view.sensor_range;
  const bool handover = handover_ && !not_all_remnants;
  // On part of the frontier a hand-over is never settled (more may lie beyond the field), nor the
  // collection of a cluster that may go on beyond it.
  if (partial && (handover || (in_range && open_[static_cast<std::size_t>(root)] &&
                               cluster_size_[root] * res <= remnant_length)))
    return Rule::Undecided;
  // Pieces up to collect_length are collected by length alone: no wall-gap fraction for them.
  const bool short_piece = cluster_size_[root] * res <= collect_length_ * view.sensor_range;
  const bool collect =
      isRemnant(root, remnant_length, res, short_piece ? 0.0 : wall_gap_) && in_range;
  if (!handover && !collect) return Rule::Objective;
  // Steering fails only when the first path segment has no direction; the objective then has.
  if (!steerToward(view, robot, nearest, steer_)) return Rule::Objective;
  if (handover) return Rule::Handover;
  // A remnant the objective heads past is seen on the way, often without a detour.
  if (std::abs(wrapAngle(steer_.heading - choice_.heading)) < collect_behind_) return Rule::Objective;
  if (collect_alone_ > 0.0 && frontierBeyond(view, root, nearest_term)) return Rule::Objective;
  return Rule::Collect;
}

void DisCoverageEndgameStrategy::decide(const TeamView& view, std::span<Decision> decisions) {
  const int n = view.robotCount();
  assert(static_cast<int>(decisions.size()) == n);
  needs_coverage_.assign(n, 0);
  undecided_ = false;
  for (int i = 0; i < n; ++i) {
    int nearest = -1;
    double largest = 0.0;
    const Rule rule = classify(view, i, nearest, largest);
    if (rule == Rule::Undecided) {
      undecided_ = true;  // the caller asks again on the complete field
      return;
    }
    if (rule == Rule::None) {
      needs_coverage_[i] = 1;
      continue;
    }
    decisions[i] = rule == Rule::Objective ? Decision{RobotMode::Explore, choice_.heading, sigma_}
                                           : steer_;
  }
  sought_.assign(needs_coverage_.begin(), needs_coverage_.end());
  if (seek_frontier_) seekFrontierDecisions(view, seek_, needs_coverage_, decisions, seek_scratch_);
  for (int i = 0; i < n; ++i) sought_[i] = sought_[i] && !needs_coverage_[i];
  coverageDecisions(view, needs_coverage_, 0.5 * view.speed, decisions, coverage_);
}

std::size_t DisCoverageEndgameStrategy::memoryBytes() const { return seek_scratch_.memoryBytes(); }

std::size_t DisCoverageEndgameStrategy::estimateMemoryBytes(const GridGeometry& geometry,
                                                            int robot_count,
                                                            DistanceMode mode) const {
  // A lone robot seeks nothing (its frontier is all its own).
  return seek_frontier_ && robot_count > 1 ? SeekScratch::estimateMemoryBytes(geometry, mode) : 0;
}

}  // namespace dc
