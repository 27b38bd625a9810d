#include "discoverage/explore/discoverage_strategy.hpp"

#include <cassert>
#include <chrono>
#include <cmath>
#include <limits>

namespace dc {

DisCoverageStrategy::DisCoverageStrategy(const ParameterValues& v)
    : theta_(v.at(0)),
      sigma_(v.at(1)),
      follow_local_(v.at(2) != 0.0),
      nearest_only_(v.at(3) != 0.0),
      bins_(static_cast<int>(v.at(4))),
      cutoff_(v.at(5)),
      sigma_scale_(v.at(6)),
      values_(v) {
  assert(v.size() == kParameters.size());
}

namespace {
// Octile geodesic distances overestimate straight ones by at most this factor (geodesic.hpp),
// plus at most kSeedSlack cells from the source's seed hop.
constexpr double kOctileOverestimate = 1.0825;
constexpr double kSeedSlack = 4.0;
}  // namespace

FieldDemand DisCoverageStrategy::fieldDemand(const GridGeometry& geometry, int /*robot_count*/) const {
  if (nearest_only_) return {1.0, 0.0};
  if (cutoff_ <= 0.0) return {};
  // Weight exp(-d^2 / 2 sigma^2) < cutoff beyond d = k sigma (see the header).
  const double k = std::sqrt(2.0 * std::log(1.0 / cutoff_));
  const double res = geometry.resolution;
  if (sigma_ > 0.0) return {1.0, kOctileOverestimate * k * sigma_ + kSeedSlack * res};
  // Adaptive sigma = s max(d_nearest, res) <= s (d_nearest + res), s = sigma_scale.
  const double reach = kOctileOverestimate * k * sigma_scale_;
  return {reach, (reach + kSeedSlack) * res};
}

double DisCoverageStrategy::objectiveTerms(const TeamView& view, int robot,
                                           std::vector<HeadingTerm>& out,
                                           std::vector<int>* cells_out) const {
  out.clear();
  if (cells_out) cells_out->clear();
  const std::span<const int> cells = view.frontiers.of(robot);
  const Vec2 p = view.positions[robot];
  const GridGeometry& geo = view.geometry;
  double nearest = std::numeric_limits<double>::infinity();
  int nearest_cell = -1;
  for (int q : cells) {
    const double d = view.field.distance[q];
    if (view.isOwnCell(robot, q)) continue;  // same exclusion as MinDist
    if (d < nearest || (d == nearest && q < nearest_cell)) {
      nearest = d;
      nearest_cell = q;
    }
  }
  if (nearest_cell < 0) return 0.0;
  // Adaptive sigma (paper V-A, scaled) with a floor of one cell so that a robot standing on a
  // frontier cell does not divide by zero (the reference simulator produced NaN there).
  const double sigma = sigma_ > 0.0 ? sigma_ : sigma_scale_ * std::max(nearest, geo.resolution);
  const double inv = 1.0 / (2.0 * sigma * sigma);
  // Terms below the cutoff are left out whether or not the field reached them, so the result does
  // not depend on how far the field went.
  const double min_weight = nearest_only_ ? 0.0 : cutoff_;
  auto addTerm = [&](int q) {
    if (view.isOwnCell(robot, q)) return;
    // q* = T_p(q): visible cells stay where they are, hidden ones are moved onto the ray of the
    // first path segment at geodesic distance (paper Def. 3).
    const Vec2 offset = starTransform(geo, p, view.field, view.directions, q) - p;
    const double d2 = squaredNorm(offset);
    const double weight = std::exp(-d2 * inv);
    if (weight < min_weight) return;
    out.push_back({angleOf(offset), weight});
    if (cells_out) cells_out->push_back(q);
  };
  if (nearest_only_) {
    addTerm(nearest_cell);
  } else {
    for (int q : cells) addTerm(q);
  }
  return sigma;
}

HeadingChoice DisCoverageStrategy::chooseHeading(std::span<const HeadingTerm> terms,
                                                 double previous) {
  return follow_local_ ? maximiseHeadingLocal(terms, theta_, bins_, previous, search_)
                       : maximiseHeadingGlobal(terms, theta_, bins_, search_);
}

void DisCoverageStrategy::decide(const TeamView& view, std::span<Decision> decisions) {
  const int n = view.robotCount();
  assert(static_cast<int>(decisions.size()) == n);
  needs_coverage_.assign(n, 0);
  for (int i = 0; i < n; ++i) {
    using Clock = std::chrono::steady_clock;
    const auto t0 = view.times ? Clock::now() : Clock::time_point{};
    const double sigma = objectiveTerms(view, i, terms_);
    if (view.times) view.times->objective_s += std::chrono::duration<double>(Clock::now() - t0).count();
    if (terms_.empty()) {
      needs_coverage_[i] = 1;
      continue;
    }
    const HeadingChoice c = chooseHeading(terms_, view.headings[i]);
    decisions[i] = {RobotMode::Explore, c.heading, sigma};
  }
  coverageDecisions(view, needs_coverage_, 0.5 * view.speed, decisions, coverage_);
}

}  // namespace dc
