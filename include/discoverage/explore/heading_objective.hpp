#pragma once
// The DisCoverage objective over headings (paper, eqs. 3 and 6):
//   H(delta) = sum_q w_q * exp(-alpha_q(delta)^2 / (2 theta^2)),  alpha_q = wrap(delta - beta_q),
// with one term per frontier cell q: beta_q [rad] the direction of its transformed point
// q* = T_p(q) seen from the robot and w_q = exp(-|q* - p|^2 / (2 sigma^2)) its distance weight.
//
// Evaluation is linear in the number of terms: the weights are binned once into an angular
// histogram, a circular convolution with the angular kernel gives H at every bin centre, and the
// best peaks are then refined on the exact sum by golden-section search, so the result does not
// depend on the bin width (the paper's simulator sampled 63 headings 0.1 rad apart).

#include <span>
#include <vector>

namespace dc {

struct HeadingTerm {
  double angle;   ///< beta_q [rad], any value (wrapped internally)
  double weight;  ///< w_q >= 0
};

/// Reusable buffers of the heading search (opaque): one per thread, passed to every call; no
/// allocation once they have grown to the largest bin count used.
class HeadingSearchScratch {
 private:
  friend struct HeadingSearchScratchAccess;  // src/explore/heading_objective.cpp
  struct Buffers {
    std::vector<double> histogram;
    std::vector<double> smoothed;
    std::vector<double> kernel;  // the angular kernel for (kernel_bins, kernel_theta)
    std::vector<int> peaks;
    int kernel_bins = 0;
    double kernel_theta = 0.0;
  };
  Buffers buffers_;
};

/// Exact H(delta) for the given terms; theta [rad] > 0. O(terms).
double headingObjective(std::span<const HeadingTerm> terms, double theta, double delta);

struct HeadingChoice {
  double heading = 0.0;  ///< [rad] in [-pi, pi)
  double value = 0.0;    ///< H at that heading
};

/// Global maximiser of H over [-pi, pi). `bins` >= 16 coarse samples; the top `refine_peaks` local
/// maxima of the coarse curve are refined on the exact H to `tolerance` [rad].
/// Terms must not be empty. Ties resolve to the smaller heading (deterministic).
HeadingChoice maximiseHeadingGlobal(std::span<const HeadingTerm> terms, double theta, int bins,
                                    HeadingSearchScratch& scratch, int refine_peaks = 3,
                                    double tolerance = 1e-7);

/// Local maximiser following the paper's eq. (8): hill-climbs the coarse curve from `start` [rad]
/// to the nearest local maximum uphill and refines it on the exact H.
HeadingChoice maximiseHeadingLocal(std::span<const HeadingTerm> terms, double theta, int bins,
                                   double start, HeadingSearchScratch& scratch,
                                   double tolerance = 1e-7);

/// Coarse H at the centres of `bins` equal bins starting at -pi (bin k centred at
/// -pi + (k + 0.5) * 2pi/bins). Exposed for plots and tests.
void coarseHeadingObjective(std::span<const HeadingTerm> terms, double theta, int bins,
                            HeadingSearchScratch& scratch, std::vector<double>& out);

}  // namespace dc
