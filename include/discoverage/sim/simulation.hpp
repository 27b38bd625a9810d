#pragma once
// The simulated world: ground truth, the team's shared belief, the robots, and the step loop.
//
// Iteration 0 is the state after every robot has sensed once at its start. Each step():
//  1. computes the shared fields from the current positions on the known traversable cells:
//     multi-source geodesic distances and Voronoi partition, first-segment directions, and the
//     reachable frontier cells of each robot's cell;
//  2. ends the run when no reachable frontier remains (after `coverage_iterations` more steps of
//     coverage, if configured), when the explored area has not grown for the stall limit, or at
//     `max_iterations`;
//  3. asks the strategy for every robot's decision from that one state (synchronous update);
//  4. moves every robot (collision-safe dynamics), then every robot senses (ideal communication:
//     one shared belief map).
// Under CommModel::Limited (include/discoverage/sim/communication.hpp) the shared belief is the
// team's union, on which completion and the metrics are judged; every robot also keeps its own map
// (include/discoverage/sim/team_knowledge.hpp) and decides from it alone. A robot whose decision
// period (SimConfig::decision_periods) is not due keeps its last decision.

#include <chrono>
#include <memory>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "discoverage/control/team_planner.hpp"
#include "discoverage/core/belief_map.hpp"
#include "discoverage/core/cell_bits.hpp"
#include "discoverage/core/cell_state.hpp"
#include "discoverage/core/direction_field.hpp"
#include "discoverage/core/frontier_partition.hpp"
#include "discoverage/core/geodesic.hpp"
#include "discoverage/core/sensor.hpp"
#include "discoverage/explore/strategy.hpp"
#include "discoverage/sim/config.hpp"
#include "discoverage/sim/motion.hpp"
#include "discoverage/sim/phase_times.hpp"
#include "discoverage/sim/team_knowledge.hpp"

namespace dc {

enum class RunStatus : std::uint8_t { Running, Complete, MaxIterations, Stalled };
inline constexpr EnumNames<RunStatus, 4> kRunStatusNames{{{{RunStatus::Running, "running"},
                                                          {RunStatus::Complete, "complete"},
                                                          {RunStatus::MaxIterations, "max_iterations"},
                                                          {RunStatus::Stalled, "stalled"}}}};
inline std::string_view toString(RunStatus s) { return kRunStatusNames.name(s); }
inline std::optional<RunStatus> parseRunStatus(std::string_view text) {
  return kRunStatusNames.parse(text);
}

/// One row of metrics.csv.
struct IterationMetrics {
  int iteration = 0;
  double explored_m2 = 0.0;  ///< known free area [m²] (may include cells outside the explorable area)
  /// Known explorable cells / explorable cells (include/discoverage/sim/explorable.hpp): 1 exactly
  /// when every cell the team can explore is known, whatever else it has seen.
  double explored_fraction = 0.0;
  double optimum_m2 = 0.0;  ///< theoretical optimum (paper V-A): initial + N·2vr·k, capped at the explorable area
  int frontier_cells = 0;          ///< all frontier cells of the belief map
  int unemployed_robots = 0;       ///< robots without frontier in their cell (covering or idle)
  double path_length_m = 0.0;      ///< summed over robots [m]
};

/// The communication part of a metrics row, recorded under CommModel::Limited only.
struct CommMetrics {
  // Every fraction here counts explorable cells only and divides by the explorable cell count, as
  // explored_fraction does (include/discoverage/sim/explorable.hpp).
  double min_own_fraction = 0.0;  ///< smallest robot's own known explorable cells / explorable cells
  double overlap_fraction = 0.0;  ///< explorable cells found by more than one robot's own sensor / explorable
  /// Standard deviation over the robots of (explorable cells the robot found with its own sensor / explorable):
  /// how unevenly the team shares the sensing (Explore-Bench's coverage standard deviation).
  double found_fraction_std = 0.0;
  std::uint64_t messages_sent = 0;  ///< so far, lost ones included
  std::uint64_t messages_lost = 0;  ///< so far
  std::uint64_t cells_sent = 0;     ///< so far
  int links = 0;                    ///< robot pairs in contact (direct or relayed) now
  int isolated_robots = 0;          ///< robots in contact with nobody now
};

/// Free cells of the truth reachable (4-connected, equivalently 8-connected without corner
/// cutting) from the cells of `starts`; 1 = reachable.
Grid<std::uint8_t> reachableFreeCells(const TruthMap& truth, std::span<const Vec2> starts);

/// Whether every start is usable; the error (Error::where "starts") names the robot and position:
/// outside the map, inside an obstacle or void, closer than `robot_radius` to an obstacle, or in a
/// closed pocket much smaller than the largest free region.
Status checkStarts(const TruthMap& truth, std::span<const Vec2> starts, double robot_radius);

/// `count` distinct random cell centres in the largest free region (after inflating the truth by
/// `robot_radius`), drawn from `rng`. Empty when the map has no such cell.
std::vector<Vec2> randomStarts(const TruthMap& truth, int count, double robot_radius,
                               std::mt19937_64& rng);

class Simulation {
 public:
  /// Prefer makeSimulation() (include/discoverage/sim/experiment.hpp), which checks everything
  /// and returns an error value. Here `starts` must pass checkStarts() and `config`
  /// validateConfig(); `strategy` non-null. The robots are `starts` (config().robot_count and
  /// config().starts are set from them) and config().strategy / strategy_parameters are set from
  /// the strategy object's name() and parameterValues(), so config() always describes this run.
  Simulation(TruthMap truth, SimConfig config, std::vector<Vec2> starts,
             std::unique_ptr<Strategy> strategy);

  /// Runs one iteration; false when the run has ended (see status()).
  bool step();
  /// Steps until the run ends.
  void run();
  /// Marks every cell of the truth as known (Void and Obstacle as obstacle), as if the team had
  /// explored everything; for benchmarks and tests of the explored steady state (coverage).
  /// Under limited communication only the union is revealed, not the robots' own maps.
  /// Cost O(cells).
  void revealAll();
  /// With a non-null `times`, every following step() overwrites it with the durations of its
  /// phases (include/discoverage/sim/phase_times.hpp); null (the default) reads no clock at all.
  /// `times` must outlive its use.
  void setProfiler(PhaseTimes* times) {
    profile_ = times;
    planner_.setTiming(times != nullptr);
  }

  RunStatus status() const { return status_; }
  int iteration() const { return iteration_; }
  /// Iteration at which no reachable frontier was left, or -1.
  int completedAt() const { return completed_at_; }
  const SimConfig& config() const { return config_; }
  const TruthMap& truth() const { return truth_; }
  const BeliefMap& belief() const { return belief_; }
  std::span<const RobotState> robots() const { return robots_; }
  int robotCount() const { return static_cast<int>(robots_.size()); }
  /// What the strategy told each robot in the most recent step (robot i at [i]); before the first
  /// step and in a step that ended the run, the previous values (initially Idle, heading 0,
  /// distance 0). The goal point is goalPoint(position before that step, decision).
  std::span<const Decision> decisions() const { return decisions_; }
  /// Robot positions [m] from which the most recent decisions() were taken.
  std::span<const Vec2> decisionPositions() const { return positions_; }
  const Strategy& strategy() const { return *strategy_; }
  /// Free area reachable from the starts by a point robot (reachableFreeCells) [m²].
  double reachableFreeArea() const { return reachable_cells_ * truth_.geometry.cellArea(); }
  /// Area this team can explore (explorableCells with config().robot_radius) [m²]: what
  /// explored_fraction, completion and the optimum bound are judged against.
  double explorableArea() const { return explorable_cells_ * truth_.geometry.cellArea(); }
  /// The explorable cells (include/discoverage/sim/explorable.hpp), one bit per cell.
  const CellBits& explorableCells() const { return explorable_; }
  int stallLimit() const { return stall_limit_; }
  /// The iteration cap in use [iterations] (effectiveIterationCap of the config and explorableArea()).
  int iterationCap() const { return iteration_cap_; }

  /// Metrics of every iteration so far (index = iteration).
  /// Bytes of heap storage the run holds now (capacities of its grids, fields, scratch, strategy
  /// buffers and history): what estimateRunMemory (include/discoverage/sim/memory_estimate.hpp)
  /// predicts. Defined in src/sim/memory_estimate.cpp.
  std::size_t memoryBytes() const;
  const std::vector<IterationMetrics>& history() const { return history_; }
  /// Each robot's own map under CommModel::Limited (null under Ideal: the belief is shared).
  const TeamKnowledge* knowledge() const { return knowledge_.get(); }
  /// Under Limited, the communication metrics of every iteration (index = iteration); else empty.
  const std::vector<CommMetrics>& commHistory() const { return comm_history_; }
  /// Under Limited, robot r's own known explorable cells / explorable cells at iteration k is
  /// [k * robots + r]; else empty.
  const std::vector<double>& ownFractionHistory() const { return own_fraction_history_; }
  /// Under Limited, per robot: iterations (after iteration 0) in contact with no other robot.
  std::span<const int> isolatedIterations() const { return isolated_iterations_; }
  /// Robot states of every iteration so far: robot r at iteration k is [k * robots + r].
  const std::vector<RobotState>& trajectory() const { return trajectory_; }

  /// Fields of the most recent step or currentView() (for pictures and tests). A step computes only
  /// as much of the field as the strategy asks for (Strategy::fieldDemand), so after a step the
  /// field may be bounded (GeodesicField::complete false); a finished run leaves a complete one.
  const GeodesicField& field() const { return planner_.field(); }
  const DirectionField& directions() const { return planner_.directions(); }
  const FrontierPartition& frontierPartition() const { return planner_.frontierPartition(); }
  /// Recomputes the complete fields for the current positions without stepping, and returns the
  /// view a strategy would get on them.
  TeamView currentView();

 private:
  /// bounded: as far as the strategy's FieldDemand asks; else complete.
  void computeFields(bool bounded);
  void senseAll();
  void decideAll();
  void record();
  void recordComm();
  void startPhases();
  void endPhase(Phase phase);
  /// Moves the planner's stage times into their phases, taking them out of `within` (the phase
  /// during which the planner ran, if any).
  void absorbPlannerTimes(const Phase* within);

  TruthMap truth_;
  SimConfig config_;
  std::unique_ptr<Strategy> strategy_;
  BeliefMap belief_;
  std::vector<RobotState> robots_;
  std::mt19937_64 rng_;

  // Per-iteration buffers, reused.
  TeamPlanner planner_;
  std::vector<Vec2> positions_;
  std::vector<double> headings_;
  SensorScratch sensor_scratch_;
  std::vector<Decision> decisions_;
  // Out-of-step decisions and limited communication.
  std::vector<int> periods_, phases_;
  std::vector<std::uint8_t> due_;
  bool all_due_ = true;  // every period is 1
  std::vector<Decision> team_decisions_;
  std::unique_ptr<TeamKnowledge> knowledge_;
  std::vector<CommMetrics> comm_history_;
  std::vector<double> own_fraction_history_;
  std::vector<int> isolated_iterations_;
  PhaseTimes* profile_ = nullptr;
  DecideTimes decide_times_;
  std::chrono::steady_clock::time_point phase_start_;

  RunStatus status_ = RunStatus::Running;
  int iteration_ = 0;
  int completed_at_ = -1;
  int reachable_cells_ = 0;
  CellBits explorable_;
  int explorable_cells_ = 0;
  int known_explorable_ = 0;  // Knowledge::Free cells of belief_ on explorable_
  double initial_explored_m2_ = 0.0;
  int last_growth_iteration_ = 0;
  int last_known_free_ = 0;
  int stall_limit_ = 0;
  int iteration_cap_ = 0;
  std::vector<IterationMetrics> history_;
  std::vector<RobotState> trajectory_;
};

}  // namespace dc
