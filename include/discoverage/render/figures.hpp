#pragma once
// The paper's figures built on the generic pictures: exploration progress (Fig. 4c), the
// DisCoverage objective over headings, and the star-shaped transformation (Fig. 3).

#include <span>
#include <string>
#include <vector>

#include "discoverage/core/belief_map.hpp"
#include "discoverage/core/direction_field.hpp"
#include "discoverage/core/geodesic.hpp"
#include "discoverage/explore/heading_objective.hpp"
#include "discoverage/render/image.hpp"
#include "discoverage/render/plot.hpp"
#include "discoverage/sim/simulation.hpp"

namespace dc::render {

/// One run's metrics for the progress plot.
struct ProgressRun {
  std::string name;  ///< legend entry, e.g. the strategy
  std::span<const IterationMetrics> metrics;
};

/// Explored area [m²] over iterations, one series per run in robot colours 0, 1, ..., plus the
/// theoretical optimum (IterationMetrics::optimum_m2, dashed grey). Runs whose optima agree over
/// their common iterations (same map, team and start) share one optimum line, drawn as far as the
/// longest of them; a run whose optimum differs gets its own dashed line "optimum (name)".
LinePlot progressPlot(std::span<const ProgressRun> runs, const std::string& title = "Exploration progress");

/// H*(δ) over δ in [-π, π) from `samples` >= 16 exact evaluations of headingObjective(terms,
/// theta, δ), x ticks at multiples of π/2, with a marker at `chosen_heading` [rad].
LinePlot objectivePlot(std::span<const HeadingTerm> terms, double theta, double chosen_heading,
                       const std::string& title = "DisCoverage objective", int samples = 721);

/// Input of the star-shaped transformation picture.
struct StarScene {
  const BeliefMap* belief = nullptr;         ///< required
  const GeodesicField* field = nullptr;      ///< required, same geometry
  const DirectionField* directions = nullptr;  ///< required, from `field`
  Vec2 robot{};                   ///< p [m]: the owner source of every frontier cell given
  std::span<const int> frontier;  ///< robot's frontier cells q (reached, owned by the robot at p)
  int path_stride = 1;            ///< draw the geodesic path of every path_stride-th cell (>= 1)
  int robot_colour = 0;           ///< robotColour index
};

/// Two panels side by side over the same world window (p, every q and every q* = T_p(q), plus a
/// margin of 15 % or at least 10 cells): left, the
/// frontier cells q (orange) and their geodesic paths to p (GeodesicField::parent chains); right,
/// the images q* (robot colour) with the straight segments p -> q* that replace those paths.
/// Cells use the map colours, faded so the geometry stays readable. Width about `width_px`.
EncodedImage renderStarTransform(const StarScene& scene, ImageFormat format, int width_px = 1400);

}  // namespace dc::render
