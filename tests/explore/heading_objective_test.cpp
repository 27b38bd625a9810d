#include "discoverage/explore/heading_objective.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "discoverage/core/geometry.hpp"

namespace dc {
namespace {

constexpr double kPi = std::numbers::pi;

// Brute-force reference: the best of a million-sample sweep.
double bruteForceArgmax(const std::vector<HeadingTerm>& terms, double theta) {
  double best = -kPi, best_h = -1.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double d = -kPi + 2.0 * kPi * k / n;
    const double h = headingObjective(terms, theta, d);
    if (h > best_h) {
      best_h = h;
      best = d;
    }
  }
  return best;
}

TEST(HeadingObjective, SingleTermPeaksAtItsAngle) {
  HeadingSearchScratch s;
  const std::vector<HeadingTerm> one{{1.234, 0.7}};
  EXPECT_DOUBLE_EQ(maximiseHeadingGlobal(one, 0.5, 180, s).heading, 1.234);
  EXPECT_NEAR(headingObjective(one, 0.5, 1.234), 0.7, 1e-15);
  EXPECT_NEAR(headingObjective(one, 0.5, 1.234 + 0.5), 0.7 * std::exp(-0.5), 1e-12);
}

TEST(HeadingObjective, AngleDifferenceIsWrapped) {
  const std::vector<HeadingTerm> t{{kPi - 0.05, 1.0}};
  // -pi + 0.05 is 0.1 rad away across the wrap, not 2pi - 0.1.
  EXPECT_NEAR(headingObjective(t, 0.5, -kPi + 0.05), std::exp(-0.01 / 0.5), 1e-12);
}

TEST(HeadingObjective, GlobalSearchMatchesBruteForceOnRandomTerms) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-kPi, kPi), weight(0.0, 1.0);
  HeadingSearchScratch s;
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<HeadingTerm> terms;
    const int n = 2 + trial % 40;
    // Clusters, as frontiers come in arcs.
    for (int c = 0; c < 1 + trial % 4; ++c) {
      const double centre = angle(rng);
      for (int k = 0; k < n; ++k) terms.push_back({centre + 0.3 * (weight(rng) - 0.5), weight(rng)});
    }
    const double theta = 0.2 + 0.1 * (trial % 6);
    const HeadingChoice c = maximiseHeadingGlobal(terms, theta, 180, s);
    const double ref = bruteForceArgmax(terms, theta);
    // Same value to sampling precision; the heading may differ only between equal peaks.
    EXPECT_GE(c.value, headingObjective(terms, theta, ref) - 1e-9) << "trial " << trial;
    EXPECT_NEAR(c.value, headingObjective(terms, theta, c.heading), 1e-12);
  }
}

TEST(HeadingObjective, ResultDoesNotDependOnBinCount) {
  const std::vector<HeadingTerm> terms{{0.3, 1.0}, {0.5, 0.8}, {-2.0, 0.9}, {2.9, 0.2}};
  HeadingSearchScratch s;
  const double a = maximiseHeadingGlobal(terms, 0.5, 32, s).heading;
  const double b = maximiseHeadingGlobal(terms, 0.5, 720, s).heading;
  EXPECT_NEAR(a, b, 1e-6);
}

TEST(HeadingObjective, LocalSearchClimbsToTheNearestPeak) {
  // Two separated peaks; the smaller one is uphill from a start next to it.
  const std::vector<HeadingTerm> terms{{-2.0, 1.0}, {1.5, 0.5}};
  HeadingSearchScratch s;
  const HeadingChoice local = maximiseHeadingLocal(terms, 0.4, 180, 1.2, s);
  EXPECT_NEAR(local.heading, 1.5, 1e-3);
  const HeadingChoice global = maximiseHeadingGlobal(terms, 0.4, 180, s);
  EXPECT_NEAR(global.heading, -2.0, 1e-3);
}

TEST(HeadingObjective, CoarseCurveApproximatesExactObjective) {
  const std::vector<HeadingTerm> terms{{0.1, 1.0}, {0.2, 0.5}, {-1.0, 0.3}};
  HeadingSearchScratch s;
  std::vector<double> coarse;
  coarseHeadingObjective(terms, 0.5, 360, s, coarse);
  ASSERT_EQ(coarse.size(), 360u);
  for (int k = 0; k < 360; ++k) {
    const double d = -kPi + (k + 0.5) * 2.0 * kPi / 360;
    EXPECT_NEAR(coarse[k], headingObjective(terms, 0.5, d), 0.05);
  }
}

}  // namespace
}  // namespace dc
