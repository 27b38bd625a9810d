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

#include <array>
#include <vector>

#include "discoverage/explore/coverage_fallback.hpp"
#include "discoverage/explore/heading_objective.hpp"
#include "discoverage/explore/strategy.hpp"

namespace dc {

class DisCoverageStrategy final : public Strategy {
 public:
  static constexpr std::array<ParameterSpec, 5> kParameters{{
      {"theta", 0.5, 1e-3, 3.14159265358979, "rad",
       "standard deviation of the angular component exp(-alpha^2/2theta^2)"},
      {"sigma", 0.0, 0.0, 1e6, "m",
       "standard deviation of the distance component; 0 = adaptive: the geodesic distance to the "
       "nearest frontier cell (paper V-A), at least one cell"},
      {"follow_local_optimum", 1.0, 0.0, 1.0, "bool",
       "1 = climb to the local optimum from the previous heading (paper eq. 8, the default: it "
       "keeps a robot from flip-flopping between two nearly equal peaks); 0 = global argmax"},
      {"nearest_only", 0.0, 0.0, 1.0, "bool",
       "1 = use only the nearest frontier cell (then DisCoverage reduces to MinDist, paper IV-C)"},
      {"heading_bins", 180.0, 16.0, 4096.0, "-",
       "coarse heading samples before the exact refinement of the best peaks"},
  }};

  explicit DisCoverageStrategy(const ParameterValues& values);
  std::string_view name() const override { return "discoverage"; }
  void decide(const TeamView& view, std::span<Decision> decisions) override;

  /// The objective terms of one robot (for plots and tests): one per frontier cell of robot i.
  /// Returns the sigma [m] used.
  double objectiveTerms(const TeamView& view, int robot, std::vector<HeadingTerm>& out) const;
  double theta() const { return theta_; }
  int headingBins() const { return bins_; }

 private:
  double theta_;
  double sigma_;  // 0 = adaptive
  bool follow_local_;
  bool nearest_only_;
  int bins_;
  std::vector<HeadingTerm> terms_;
  HeadingSearchScratch search_;
  CoverageScratch coverage_;
  std::vector<std::uint8_t> needs_coverage_;
};

}  // namespace dc
