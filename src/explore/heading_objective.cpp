#include "discoverage/explore/heading_objective.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

#include "discoverage/core/geometry.hpp"

namespace dc {

struct HeadingSearchScratchAccess {
  using Buffers = HeadingSearchScratch::Buffers;
  static Buffers& of(HeadingSearchScratch& s) { return s.buffers_; }
};

namespace {

using Buffers = HeadingSearchScratchAccess::Buffers;

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

double binCentre(int k, int bins) { return -kPi + (k + 0.5) * kTwoPi / bins; }

void ensureKernel(double theta, int bins, Buffers& s) {
  if (s.kernel_bins == bins && s.kernel_theta == theta) return;
  s.kernel.assign(bins, 0.0);
  for (int j = 0; j < bins; ++j) {
    const double a = wrapAngle(j * kTwoPi / bins);
    s.kernel[j] = std::exp(-a * a / (2.0 * theta * theta));
  }
  s.kernel_bins = bins;
  s.kernel_theta = theta;
}

void coarse(std::span<const HeadingTerm> terms, double theta, int bins, Buffers& s,
            std::vector<double>& out) {
  assert(bins >= 16 && theta > 0.0);
  ensureKernel(theta, bins, s);
  s.histogram.assign(bins, 0.0);
  for (const HeadingTerm& t : terms) {
    const double u = (wrapAngle(t.angle) + kPi) / kTwoPi * bins;
    const int b = std::clamp(static_cast<int>(u), 0, bins - 1);
    s.histogram[b] += t.weight;
  }
  out.assign(bins, 0.0);
  // Circular convolution; empty bins are skipped, which makes sparse frontiers cheap.
  for (int b = 0; b < bins; ++b) {
    const double h = s.histogram[b];
    if (h == 0.0) continue;
    for (int k = 0; k < bins; ++k) {
      int j = k - b;
      if (j < 0) j += bins;
      out[k] += h * s.kernel[j];
    }
  }
}

// Golden-section search for the maximum of the exact H on [lo, hi].
HeadingChoice refine(std::span<const HeadingTerm> terms, double theta, double lo, double hi,
                     double tolerance) {
  const double inv_phi = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = lo, b = hi;
  double c = b - inv_phi * (b - a), d = a + inv_phi * (b - a);
  double fc = headingObjective(terms, theta, c), fd = headingObjective(terms, theta, d);
  while (b - a > tolerance) {
    if (fc >= fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - inv_phi * (b - a);
      fc = headingObjective(terms, theta, c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + inv_phi * (b - a);
      fd = headingObjective(terms, theta, d);
    }
  }
  const double x = 0.5 * (a + b);
  return {wrapAngle(x), headingObjective(terms, theta, x)};
}

HeadingChoice refineAroundBin(std::span<const HeadingTerm> terms, double theta, int bins, int k,
                              double tolerance) {
  const double w = kTwoPi / bins;
  const double c = binCentre(k, bins);
  // The true maximum of a coarse peak lies within one bin of its centre (binning moves every
  // term by at most half a bin).
  HeadingChoice best = refine(terms, theta, c - 1.5 * w, c + 1.5 * w, tolerance);
  const double at_centre = headingObjective(terms, theta, c);
  if (at_centre > best.value) best = {wrapAngle(c), at_centre};
  return best;
}

bool better(const HeadingChoice& a, const HeadingChoice& b) {
  return a.value > b.value || (a.value == b.value && a.heading < b.heading);
}

}  // namespace

double headingObjective(std::span<const HeadingTerm> terms, double theta, double delta) {
  const double inv = 1.0 / (2.0 * theta * theta);
  double h = 0.0;
  for (const HeadingTerm& t : terms) {
    const double a = wrapAngle(delta - t.angle);
    h += t.weight * std::exp(-a * a * inv);
  }
  return h;
}

void coarseHeadingObjective(std::span<const HeadingTerm> terms, double theta, int bins,
                            HeadingSearchScratch& scratch, std::vector<double>& out) {
  coarse(terms, theta, bins, HeadingSearchScratchAccess::of(scratch), out);
}

HeadingChoice maximiseHeadingGlobal(std::span<const HeadingTerm> terms, double theta, int bins,
                                    HeadingSearchScratch& scratch, int refine_peaks, double tolerance) {
  assert(!terms.empty());
  Buffers& s = HeadingSearchScratchAccess::of(scratch);
  if (terms.size() == 1) return {wrapAngle(terms[0].angle), terms[0].weight};
  coarse(terms, theta, bins, s, s.smoothed);
  const std::vector<double>& h = s.smoothed;
  // The strongest local maxima of the circular coarse curve are refined.
  s.peaks.clear();
  for (int k = 0; k < bins; ++k) {
    const double prev = h[(k + bins - 1) % bins], next = h[(k + 1) % bins];
    if (h[k] >= prev && h[k] > next) s.peaks.push_back(k);
  }
  if (s.peaks.empty()) s.peaks.push_back(0);  // flat curve: every bin equal
  const auto wanted = static_cast<std::ptrdiff_t>(
      std::min<std::size_t>(static_cast<std::size_t>(std::max(refine_peaks, 1)), s.peaks.size()));
  std::partial_sort(s.peaks.begin(), s.peaks.begin() + wanted, s.peaks.end(),
                    [&](int a, int b) { return h[a] > h[b] || (h[a] == h[b] && a < b); });
  HeadingChoice best{0.0, -1.0};
  for (std::ptrdiff_t i = 0; i < wanted; ++i) {
    const HeadingChoice c = refineAroundBin(terms, theta, bins, s.peaks[i], tolerance);
    if (better(c, best)) best = c;
  }
  return best;
}

HeadingChoice maximiseHeadingLocal(std::span<const HeadingTerm> terms, double theta, int bins,
                                   double start, HeadingSearchScratch& scratch, double tolerance) {
  assert(!terms.empty());
  Buffers& s = HeadingSearchScratchAccess::of(scratch);
  if (terms.size() == 1) return {wrapAngle(terms[0].angle), terms[0].weight};
  coarse(terms, theta, bins, s, s.smoothed);
  const std::vector<double>& h = s.smoothed;
  int k = std::clamp(static_cast<int>((wrapAngle(start) + kPi) / kTwoPi * bins), 0, bins - 1);
  for (int steps = 0; steps < bins; ++steps) {
    const int left = (k + bins - 1) % bins, right = (k + 1) % bins;
    if (h[right] > h[k] && h[right] >= h[left]) {
      k = right;
    } else if (h[left] > h[k]) {
      k = left;
    } else {
      break;
    }
  }
  return refineAroundBin(terms, theta, bins, k, tolerance);
}

}  // namespace dc
