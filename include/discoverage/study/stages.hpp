#pragma once
// Picking the iterations worth a picture from a finished run's metrics and trajectory: the start,
// the moments a robot becomes and stops being unemployed (no frontier in its geodesic Voronoi
// cell, paper V-B), the completion of exploration and the end of the run. Used for the image
// sequence of the paper's Fig. 5 (`discoverage demo`).

#include <span>
#include <string>
#include <vector>

#include "discoverage/sim/motion.hpp"
#include "discoverage/sim/simulation.hpp"

namespace dc {

/// A run of consecutive iterations [first, last] whose metrics all have unemployed_robots > 0.
struct UnemploymentStretch {
  int first = -1;
  int last = -1;
  int length() const { return first < 0 ? 0 : last - first + 1; }
};

/// The longest stretch that ends before `before_iteration` (exclusive; e.g.
/// Simulation::completedAt(), so that the coverage phase after completion, where every robot is
/// unemployed, does not count). Ties go to the earlier stretch. `metrics` indexed by iteration
/// (Simulation::history()). A stretch still open at `before_iteration` is left out: it has no end
/// to show. Returns a stretch with first = -1 when there is none.
UnemploymentStretch longestUnemployment(std::span<const IterationMetrics> metrics,
                                        int before_iteration);

enum class StageKind : std::uint8_t {
  Initial,           ///< iteration 0: every robot has sensed once at its start
  UnemployedBegins,  ///< first iteration of the longest unemployment stretch before completion
  UnemployedEnds,    ///< the first iteration after it: every robot has frontier again
  ExplorationDone,   ///< Simulation::completedAt(): no reachable frontier left
  Final,             ///< the last iteration (after the coverage iterations, if any)
};

struct Stage {
  StageKind kind = StageKind::Initial;
  int iteration = 0;
  std::vector<int> unemployed;  ///< robots whose mode is not Explore at `iteration` (0-based)
};

/// The stages of a finished run in iteration order: Initial; UnemployedBegins/Ends when
/// longestUnemployment(metrics, completed_at or the end) finds a stretch; ExplorationDone when
/// `completed_at` >= 0 and it differs from the last iteration; Final. Stages falling on the same
/// iteration as an earlier one are left out. `trajectory` in Simulation::trajectory() layout with
/// one entry per robot per metrics row. Contract (asserted): metrics non-empty, robot_count > 0.
std::vector<Stage> pickStages(std::span<const IterationMetrics> metrics,
                              std::span<const RobotState> trajectory, int robot_count,
                              int completed_at);

/// A short caption of a stage, e.g. "iteration 16: robot 2 unemployed" (robots counted from 1 as
/// in the pictures' legends).
std::string stageCaption(const Stage& stage);

}  // namespace dc
