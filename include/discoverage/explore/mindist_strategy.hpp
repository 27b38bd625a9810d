#pragma once
// MinDist: frontier-based exploration toward the nearest frontier.
//
// Source: B. Yamauchi, "A frontier-based approach for autonomous exploration", CIRA 1997; in the
// non-convex form of Haumann et al. (ICRA 2011, V-A): p(k+1) = p(k) + v e(p(k), q) with q the
// frontier cell of the robot's geodesic Voronoi cell with minimal geodesic distance and e the
// first segment of the geodesic path. Robots without frontier cells fall back to coverage.

#include <array>

#include "discoverage/explore/coverage_fallback.hpp"
#include "discoverage/explore/strategy.hpp"

namespace dc {

class MinDistStrategy final : public Strategy {
 public:
  static constexpr std::array<ParameterSpec, 0> kParameters{};

  explicit MinDistStrategy(const ParameterValues& values) : values_(values) {}
  std::string_view name() const override { return "mindist"; }
  std::span<const ParameterSpec> parameters() const override { return kParameters; }
  ParameterValues parameterValues() const override { return values_; }
  void decide(const TeamView& view, std::span<Decision> decisions) override;
  /// Only the nearest frontier matters: the field is needed out to it (exact, no approximation).
  FieldDemand fieldDemand(const GridGeometry& /*geometry*/, int /*robot_count*/) const override {
    return {1.0, 0.0};
  }

  /// The nearest frontier cell of robot i by geodesic distance (ties: lowest cell index), leaving
  /// out the robot's own cell (TeamView::isOwnCell); -1 when there is none.
  static int nearestFrontier(const TeamView& view, int robot);

 private:
  CoverageScratch coverage_;
  std::vector<std::uint8_t> needs_coverage_;
  ParameterValues values_;  // as constructed, in kParameters order
};

}  // namespace dc
