#pragma once
// One decision round of a team: from a belief map and the robots' poses to every robot's Decision.
// The simulator (include/discoverage/sim/simulation.hpp) and the robot-in-the-loop controller
// (include/discoverage/control/controller.hpp) both decide through this class, so the same
// belief and poses give the same decisions, bit for bit.
//
// A round:
//  1. masks: the belief's known traversable cells plus every robot's own cell (traversable) and
//     its inverse (blocking, the line-of-sight mask), kept up to date from the belief's change
//     list (BeliefMap::changedCells) after the first full copy;
//     the frontier cells to plan for: the belief's, less the clusters smaller than
//     PlannerSettings::min_frontier_size (splitFrontierClusters(); all of them at 0);
//  2. fields: multi-source geodesic distances and Voronoi owner from all robots, first-segment
//     directions, the reachable frontier cells of each robot's cell; bounded by the strategy's
//     FieldDemand when asked;
//  3. decide(): the strategy's decisions; when some robot is not exploring after a decision on a
//     bounded field (the coverage fallback needs whole Voronoi cells), or the strategy says the
//     bounded field did not suffice (Strategy::boundedFieldSufficed), the complete field is
//     computed and the strategy asked again;
//  4. oscillation recovery (PlannerSettings::break_oscillations): a robot that comes back to a
//     position it held 2 to kOscillationWindow moves ago, while the belief has not changed, is in
//     a cycle that cannot reveal anything. Rounds in which it does not move (a unicycle turning in
//     place, an idle robot) are no moves, so a cycle with turns in it is seen as soon as one
//     without; "back" is within kOscillationTolerance steps v (or a hundredth of a cell, if more),
//     so a cycle that creeps by less than that per cycle is one too. Until the belief changes it
//     follows the geodesic path to its nearest frontier cell instead (MinDist's decision with
//     Decision::stop_at_goal: each round moves it to, or toward, the path's first corner along a
//     clear segment, so its geodesic distance to that frontier shrinks every round and the belief
//     must change).
// Buffers are reused: no allocation per round once they have grown.

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "discoverage/core/belief_map.hpp"
#include "discoverage/core/direction_field.hpp"
#include "discoverage/core/frontier_clusters.hpp"
#include "discoverage/core/frontier_partition.hpp"
#include "discoverage/core/geodesic.hpp"
#include "discoverage/explore/strategy.hpp"

namespace dc {

/// What every robot of the team shares for planning.
struct PlannerSettings {
  double speed = 0.1;         ///< nominal travel per iteration v [m/iteration], > 0
  double sensor_range = 2.0;  ///< sensing radius r [m], > 0
  DistanceMode distance_mode = DistanceMode::Octile;
  /// Step 4 of a round (see above); off, the strategy's decisions are returned as they are.
  bool break_oscillations = true;
  /// [m] >= 0, finite: frontier clusters (8-connected, splitFrontierClusters()) smaller than this
  /// are ignored, as explore_lite's min_frontier_size: no robot targets them or counts them as
  /// work. 0 keeps every frontier cell.
  double min_frontier_size = 0.0;
};

/// Moves (positions) the oscillation recovery remembers per robot.
inline constexpr int kOscillationWindow = 8;
/// [steps v] How near a robot must come back to a remembered position to be cycling: a unicycle
/// cycle between two poses creeps by about 1 % of v per cycle where its drives are not exactly
/// opposite (a pinhole map of `discoverage generate`); a move that makes progress is a step.
inline constexpr double kOscillationTolerance = 0.05;

/// The stages of computeFields().
enum class PlannerStage : std::uint8_t { Masks, Geodesic, Directions, Partition };
inline constexpr std::size_t kPlannerStageCount = 4;

/// Timing of computeFields() [s] by stage.
struct PlannerTimes {
  std::array<double, kPlannerStageCount> stage_s{};
  double& operator[](PlannerStage s) { return stage_s[static_cast<std::size_t>(s)]; }
  double total() const { return stage_s[0] + stage_s[1] + stage_s[2] + stage_s[3]; }
};

class TeamPlanner {
 public:
  explicit TeamPlanner(PlannerSettings settings = {}) : settings_(settings) {}

  const PlannerSettings& settings() const { return settings_; }

  /// Masks and fields for robots at `positions` [m] (each on a cell of the belief's grid) with
  /// previous headings `headings` [rad] (same size). `bounded`: only as far as
  /// strategy.fieldDemand() asks; else the complete field. The belief's change list must hold
  /// every change since the previous call (or call resetMasks() first); `belief` must outlive
  /// the round (view(), decide()).
  void computeFields(const BeliefMap& belief, std::span<const Vec2> positions,
                     std::span<const double> headings, const Strategy& strategy, bool bounded);
  /// The strategy's decisions on the current fields (decisions.size() == robot count), with the
  /// complete-field retry and the oscillation recovery described above. Call it once per round
  /// (the recovery counts rounds by its calls). `identities`, when given (same size), names the
  /// robot at each position of this round (e.g. its team index): the planner of one robot under
  /// limited communication sees the robots it has heard of, a set that can change from round to
  /// round. When it differs from the last round's, the recovery forgets the positions it holds, so
  /// that one robot's positions are never taken for another's. Empty: the same robots every round.
  void decide(Strategy& strategy, std::span<Decision> decisions, DecideTimes* times = nullptr,
              std::span<const int> identities = {});
  /// Forget the masks: the next round copies them from the belief in full (after the belief was
  /// replaced rather than extended).
  void resetMasks() { masks_valid_ = false; }

  /// The view a strategy gets of the current round (references into *this and the belief).
  TeamView view(DecideTimes* times = nullptr) const;
  const GeodesicField& field() const { return field_; }
  const DirectionField& directions() const { return directions_; }
  const FrontierPartition& frontierPartition() const { return partition_; }
  /// The belief's frontier cells in clusters smaller than settings().min_frontier_size at the last
  /// computeFields() (in the belief's frontier order; empty at 0): left out of the partition.
  std::span<const int> ignoredFrontierCells() const { return ignored_frontier_; }
  const Grid<std::uint8_t>& traversable() const { return traversable_; }
  const Grid<std::uint8_t>& blocking() const { return blocking_; }
  std::span<const Vec2> positions() const { return positions_; }
  /// Whether robot `robot` is in oscillation recovery after the last decide().
  bool recovering(int robot) const {
    return static_cast<std::size_t>(robot) < recent_.size() &&
           recent_[static_cast<std::size_t>(robot)].recovering;
  }

  /// When on, computeFields() adds the durations of its stages to times() (also when decide()
  /// recomputes); off (the default) reads no clock.
  /// Bytes of heap storage held now: masks, fields, their scratch and the partition.
  std::size_t memoryBytes() const;
  /// What memoryBytes() comes to for `robot_count` robots on `geometry` with `mode` distances,
  /// assuming at most a sixteenth of the cells are frontier cells at once [bytes].
  static std::size_t estimateMemoryBytes(const GridGeometry& geometry, int robot_count,
                                         DistanceMode mode);

  void setTiming(bool on) { timing_ = on; }
  /// Stage durations accumulated since the last resetTimes().
  const PlannerTimes& times() const { return times_; }
  void resetTimes() { times_ = PlannerTimes{}; }

 private:
  void updateMasks(const BeliefMap& belief);
  void breakOscillations(std::span<Decision> decisions, std::span<const int> identities);

  // The positions of a robot's last moves since the belief last changed, in a ring.
  struct RecentPositions {
    std::array<Vec2, kOscillationWindow> position{};
    int filled = 0;  // records held, <= kOscillationWindow
    int next = 0;    // ring slot of the next record
    bool recovering = false;
  };
  void stageEnded(PlannerStage stage);

  PlannerSettings settings_;
  const BeliefMap* belief_ = nullptr;
  // traversable_ = belief traversable + the robots' own cells (own_cells_), blocking_ its inverse.
  Grid<std::uint8_t> traversable_, blocking_;
  std::vector<int> own_cells_;
  bool masks_valid_ = false;
  std::vector<Vec2> positions_;
  std::vector<double> headings_;
  GeodesicField field_;
  GeodesicScratch geodesic_scratch_;
  DirectionField directions_;
  DirectionScratch direction_scratch_;
  FrontierPartition partition_;
  std::vector<RecentPositions> recent_;
  int recent_known_ = -1;  // belief.knownCount() when recent_ was last cleared
  std::vector<int> recent_ids_;  // the identities recent_ belongs to (empty: none given)
  std::vector<int> kept_frontier_, ignored_frontier_;
  FrontierClusterScratch cluster_scratch_;
  bool timing_ = false;
  PlannerTimes times_;
  std::chrono::steady_clock::time_point stage_start_;
};

}  // namespace dc
