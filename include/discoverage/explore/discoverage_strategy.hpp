#pragma once
// DisCoverage for non-convex environments.
//
// Source: D. Haumann, A. Breitenmoser, V. Willert, K. Listmann, R. Siegwart, "DisCoverage for
// non-convex environments with arbitrary obstacles", ICRA 2011, eqs. (2)-(8); convex original:
// D. Haumann, K. Listmann, V. Willert, "DisCoverage: A new paradigm for multi-robot exploration",
// ICRA 2010.
//
// Robot i maximises H*_i(delta) = sum over its frontier cells q of
//   exp(-alpha^2 / 2 theta^2) * exp(-|q* - p_i|^2 / 2 sigma^2),   q* = T_p(q) (star transform),
// with alpha = wrap(delta - angle(q* - p_i)) and phi = 1. Since |q* - p| = d_g(p, q), the distance
// weight is the geodesic one. Robots without frontier cells fall back to geodesic coverage.
// The adaptive sigma (sigma = auto) is sigma_scale times the geodesic distance d_0 to the nearest
// frontier cell. The paper sets it to d_0 (sigma_scale 1, the default here) to avoid numerical issues
// when the nearest frontier is far (V-A); below 1 the weight has mostly fallen off at twice d_0, so
// the frontier around the nearest cell outweighs mass farther away (toward MinDist, IV-C).
//
// Bounded computation (tunable weight_cutoff = eps > 0): frontier cells whose distance weight
// exp(-|q* - p|^2 / 2 sigma^2) is below eps are left out, and the shared field is only computed
// out to where such cells begin (fieldDemand). With k = sqrt(2 ln(1/eps)), a cell is left out only
// when d_g(p, q) > 1.0825 k sigma + 4 res; for a hidden cell |q* - p| = d_g, and for a visible one
// d_g <= 1.0825 |q - p| + 4 res (octile paths along the segment, geodesic.hpp), so every cell left
// out has weight <= eps. H*(delta) therefore drops by at most eps per cell left out, everywhere;
// the nearest frontier alone contributes >= exp(-1/(2 s^2)) at its own heading (adaptive sigma,
// s = sigma_scale; exp(-1/2) at the paper's s = 1). Because cells below the cutoff are left out
// whether or not the field reached them, decisions on the bounded field equal those on the
// complete field bit for bit (FieldDemand.BoundedFieldsGiveTheSameDecisionsAsCompleteOnes in
// tests/explore/strategy_test.cpp). The cutoff itself moved the chosen heading by at most
// 1.0e-6 rad against weight_cutoff = 0 on 80 random explored scenes, asserted below 1e-5 rad
// (DisCoverage.WeightCutoffKeepsTheHeading); over a long run such differences can still grow into
// a different path, as any perturbation of a chaotic system does.

#include <array>
#include <vector>

#include "discoverage/explore/coverage_fallback.hpp"
#include "discoverage/explore/heading_objective.hpp"
#include "discoverage/explore/strategy.hpp"

namespace dc {

class DisCoverageStrategy final : public Strategy {
 public:
  static constexpr std::array<ParameterSpec, 7> kParameters{{
      {"theta", 0.5, 1e-3, 3.14159265358979, "rad",
       "standard deviation of the angular component exp(-alpha^2/2theta^2)"},
      {"sigma", 0.0, 0.0, 1e6, "m",
       "standard deviation of the distance component; 0 = adaptive: sigma_scale times the geodesic "
       "distance to the nearest frontier cell (paper V-A), at least one cell",
       "auto"},
      {"follow_local_optimum", 1.0, 0.0, 1.0, "bool",
       "1 = climb to the local optimum from the previous heading (paper eq. 8, the default: it "
       "keeps a robot from flip-flopping between two nearly equal peaks); 0 = global argmax"},
      {"nearest_only", 0.0, 0.0, 1.0, "bool",
       "1 = use only the nearest frontier cell (then DisCoverage reduces to MinDist, paper IV-C)"},
      {"heading_bins", 180.0, 16.0, 4096.0, "-",
       "coarse heading samples before the exact refinement of the best peaks"},
      {"weight_cutoff", 1e-9, 0.0, 1e-3, "-",
       "frontier cells with distance weight below this are left out and the geodesic field is "
       "computed only out to where they begin (bounded computation); 0 = every cell, complete field"},
      {"sigma_scale", 1.0, 0.01, 100.0, "-",
       "the adaptive sigma (sigma = auto) is this times the geodesic distance to the nearest "
       "frontier cell; 1 = paper V-A; below 1 the nearest frontier weighs more (toward MinDist)"},
  }};

  explicit DisCoverageStrategy(const ParameterValues& values);
  std::string_view name() const override { return "discoverage"; }
  std::span<const ParameterSpec> parameters() const override { return kParameters; }
  ParameterValues parameterValues() const override { return values_; }
  void decide(const TeamView& view, std::span<Decision> decisions) override;
  FieldDemand fieldDemand(const GridGeometry& geometry, int robot_count) const override;

  /// The objective terms of one robot (for plots and tests): one per frontier cell of robot i that
  /// is not its own cell and weighs at least weight_cutoff. When `cells` is given it receives the
  /// cell index of each term, in the same order (ascending). Returns the sigma [m] used; 0 with no
  /// terms when robot i has no frontier cell but its own.
  double objectiveTerms(const TeamView& view, int robot, std::vector<HeadingTerm>& out,
                        std::vector<int>* cells = nullptr) const;
  /// H's maximiser over the terms as decide() picks it (eq. 8 local climb from `previous` [rad],
  /// or the global argmax); `terms` not empty.
  HeadingChoice chooseHeading(std::span<const HeadingTerm> terms, double previous);
  double theta() const { return theta_; }
  int headingBins() const { return bins_; }

 private:
  double theta_;
  double sigma_;  // 0 = adaptive
  bool follow_local_;
  bool nearest_only_;
  int bins_;
  double cutoff_;  // 0 = no cutoff
  double sigma_scale_;  // of the adaptive sigma
  std::vector<HeadingTerm> terms_;
  HeadingSearchScratch search_;
  CoverageScratch coverage_;
  std::vector<std::uint8_t> needs_coverage_;
  ParameterValues values_;  // as constructed, in kParameters order
};

}  // namespace dc
