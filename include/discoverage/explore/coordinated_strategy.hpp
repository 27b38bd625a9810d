#pragma once
// Coordinated multi-robot exploration: greedy cost-utility assignment of frontier targets.
//
// Source: W. Burgard, M. Moors, C. Stachniss, F. E. Schneider, "Coordinated multi-robot
// exploration", IEEE Transactions on Robotics 21(3):376-386, 2005, Sec. IV and Table I.
//
// Each iteration (the paper re-plans when a robot reaches its target; here every iteration, like
// the other strategies):
//  1. targets t are the reachable frontier cells (all of them: no downsampling, see below);
//  2. robot i's travel cost is V_i(t) = d_g(p_i, t) / D, with d_g from a single-source geodesic
//     field of robot i on the view's traversable mask (same DistanceMode as the shared field) and
//     D the largest finite d_g over all robots and targets, so V lies in [0, 1] like U;
//  3. every target starts with utility U(t) = 1;
//  4. while some unassigned robot can reach a target: pick the pair (i, t) maximising
//     U(t) - beta * V_i(t) over unassigned robots i, assign t to i, and lower the utility of every
//     target t' by P(|t - t'|), P(d) = max(0, 1 - d / r) (the paper's linear estimate of the
//     probability that t' is seen from t; |.| is the Euclidean distance between cell centres, with
//     no line-of-sight test, as in the paper). Utilities may become negative (not clamped: a
//     target near two assigned ones is worth less than one near a single one).
// Ties: the lowest robot index, then the lowest cell index. Each robot moves along e(p_i, t_i), the
// first segment of its geodesic path to its target (as MinDist). A frontier cell whose centre is
// the robot's own point is not a target for that robot. Robots that get no target (nothing
// reachable) fall back to geodesic Voronoi coverage.
//
// Cost per iteration: one geodesic field per robot, O(N * cells), plus the assignment,
// O(N^2 * T) for N robots and T frontier cells. No direction field per robot: the assignment needs
// only which targets have a first segment (every reached one, unless the robot stands exactly on
// a cell centre that some path steps out of, when its direction field is computed to tell), and
// the one target a robot gets has its first corner found along its parent chain
// (firstCornerOf), the direction field's own value. A lone robot's fields are the
// view's own (the shared field of one source is its single-source field), so one robot costs no
// field of its own; with beta > 0 every utility is 1 for it, the largest U - beta V is at its
// nearest target whatever D is, so it takes that target by comparing distances and asks for the
// shared field only out to it (fieldDemand), exactly MinDist's work. T <= cells, so the per-robot fields
// dominate for the team sizes of interest and the targets are not downsampled.
// Memory: about 17 bytes per cell per robot, grown once and reused.

#include <array>
#include <span>
#include <vector>

#include "discoverage/explore/coverage_fallback.hpp"
#include "discoverage/explore/strategy.hpp"

namespace dc {

class CoordinatedStrategy final : public Strategy {
 public:
  static constexpr std::array<ParameterSpec, 2> kParameters{{
      {"beta", 1.0, 0.0, 1e6, "-",
       "weight of the travel cost: maximise U(t) - beta * V_i(t) with V_i(t) the geodesic distance "
       "divided by the largest robot-target distance of the iteration (paper: beta = 1)"},
      {"utility_range", 0.0, 0.0, 1e6, "m",
       "range r of the utility reduction P(d) = max(0, 1 - d/r) around an assigned target; "
       "0 = the sensor range",
       "auto"},
  }};

  /// One step of the greedy assignment.
  struct Assignment {
    int robot = -1;
    int target = -1;     ///< frontier cell index
    double score = 0.0;  ///< U(t) - beta * V_i(t) [-] when it was chosen
  };

  /// `values` in kParameters order (asserted size).
  explicit CoordinatedStrategy(const ParameterValues& values);
  std::string_view name() const override { return "coordinated"; }
  std::span<const ParameterSpec> parameters() const override { return kParameters; }
  ParameterValues parameterValues() const override { return values_; }
  /// Contract (asserted): view.sensor_range > 0 when utility_range is 0.
  void decide(const TeamView& view, std::span<Decision> decisions) override;
  /// A lone robot with beta > 0 takes its nearest target (every utility is 1), so it needs the
  /// field only out to there, as MinDist; otherwise the complete field: D normalises every cost
  /// by the largest robot-target distance, which only the complete fields tell.
  FieldDemand fieldDemand(const GridGeometry& /*geometry*/, int robot_count) const override {
    return robot_count == 1 && beta_ > 0.0 ? FieldDemand{1.0, 0.0} : FieldDemand{};
  }
  /// The per-robot fields, their scratch and the cost table.
  std::size_t memoryBytes() const override;
  /// A geodesic and a direction field per robot (none for a lone robot, which uses the view's;
  /// the direction fields are rarely computed, but may be), one scratch of each, and a cost table
  /// for up to a sixteenth of the cells as targets.
  std::size_t estimateMemoryBytes(const GridGeometry& geometry, int robot_count,
                                  DistanceMode mode) const override;

  /// The assignment of the last decide(), in the order it was made; each robot at most once,
  /// robots that got no target are absent.
  std::span<const Assignment> assignments() const { return assignments_; }
  /// Robot i's single-source geodesic field of the last decide() (for tests and plots); for a lone
  /// robot the view's field, valid as long as that is.
  const GeodesicField& robotField(int robot) const { return *field_of_[static_cast<std::size_t>(robot)]; }
  double beta() const { return beta_; }

 private:
  void computeRobotFields(const TeamView& view);
  // Robot-target distances into cost_; returns the largest finite one.
  double computeCosts(const TeamView& view);
  void assignGreedily(double range);
  void assignNearest(double longest);

  double beta_;
  double utility_range_;  // [m], 0 = sensor range

  // Reused across iterations.
  std::vector<GeodesicField> fields_;
  std::vector<DirectionField> directions_;
  std::vector<const GeodesicField*> field_of_;         // robot i's field: fields_[i] or the view's
  std::vector<const DirectionField*> directions_of_;   // likewise; null: none computed
  GeodesicScratch geodesic_scratch_;
  DirectionScratch direction_scratch_;
  std::vector<int> targets_;       // frontier cells, ascending index
  std::vector<Vec2> target_xy_;    // their centres [m]
  std::vector<double> cost_;       // V_i(t) at [i * T + k]; +infinity = not a target for i
  std::vector<double> utility_;    // U(t)
  std::vector<std::uint8_t> assigned_;
  std::vector<Assignment> assignments_;
  std::vector<std::uint8_t> needs_coverage_;
  CoverageScratch coverage_;
  ParameterValues values_;  // as constructed, in kParameters order
};

}  // namespace dc
