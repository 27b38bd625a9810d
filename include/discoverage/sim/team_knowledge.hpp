#pragma once
// What each robot of a `limited` run knows (include/discoverage/sim/communication.hpp): its own
// belief map, the last heard pose of every other robot, and the messages on their way to it; and
// how each robot decides from that knowledge alone.
//
// Cost: one BeliefMap, one change log (8 bytes per cell it knows) and one TeamPlanner per robot.
// Robots whose knowledge is identical (same map, same observe order, same known poses) share one
// planner computation per iteration: with full contact the whole team costs one planning round.

#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "discoverage/control/team_planner.hpp"
#include "discoverage/core/belief_map.hpp"
#include "discoverage/core/cell_bits.hpp"
#include "discoverage/core/sensor.hpp"
#include "discoverage/explore/strategy.hpp"
#include "discoverage/sim/communication.hpp"
#include "discoverage/sim/motion.hpp"

namespace dc {

/// A robot's pose as another robot last heard it.
struct HeardPose {
  Vec2 position;        ///< [m]
  double heading = 0.0; ///< [rad]
  int sent_at = -1;     ///< iteration the beacon was sent; -1: never heard
};

/// Totals over the run so far.
struct CommCounters {
  std::uint64_t messages_sent = 0;  ///< including lost ones
  std::uint64_t messages_lost = 0;
  std::uint64_t cells_sent = 0;     ///< cells in messages sent (lost ones included)
};

class TeamKnowledge {
 public:
  /// `robots` > 0 maps over `geometry` inflated by `inflation_radius` [m]; `config` validated.
  TeamKnowledge(const GridGeometry& geometry, double inflation_radius, const CommConfig& config,
                int robots, std::uint64_t seed, PlannerSettings settings);

  /// Links, deliveries, sensing and sending of iteration `iteration` (>= 0, increasing) for the
  /// robots in `robots` (their current poses), sensing with `sensor_range` [m] on the truth.
  void exchange(const TruthMap& truth, BlockingView truth_blocking,
                std::span<const RobotState> robots, double sensor_range, int iteration,
                SensorScratch& scratch);

  /// Decisions of the robots with due[r] != 0 into decisions[r], each from its own map and the
  /// poses it knows (its own exact, the others as last heard, in robot order); the others keep
  /// theirs. Sizes equal the robot count.
  void decide(std::span<const RobotState> robots, std::span<const std::uint8_t> due,
              Strategy& strategy, std::span<Decision> decisions);

  int robotCount() const { return static_cast<int>(maps_.size()); }
  const BeliefMap& map(int robot) const { return maps_[static_cast<std::size_t>(robot)]; }
  /// The blocking mask robot `robot` last decided on (its own map's inflated obstacles and
  /// unknown cells); before its first decision an empty grid (the robot is Idle until then).
  const Grid<std::uint8_t>& motionMask(int robot) const;
  /// What `robot` last heard of `other` (robot != other).
  const HeardPose& heard(int robot, int other) const { return heard_[pair(robot, other)]; }
  /// Whether a and b were in contact (direct, or relayed when on) in the latest exchange().
  bool inContact(int a, int b) const { return contact_[pair(a, b)] != 0; }
  /// Whether a and b were within a direct link in the latest exchange().
  bool directLink(int a, int b) const { return direct_[pair(a, b)] != 0; }
  /// Iteration of the latest exchange() (0 before the first).
  int latestIteration() const { return now_; }
  /// Age [iterations] beyond which a heard pose is left out of the partition of the robot that
  /// heard it (forgetAfter(config, sensor range, speed) of the run): heard(r, o) is used by r when
  /// latestIteration() - sent_at <= forgetAfterIterations().
  int forgetAfterIterations() const { return forget_after_; }
  const CommCounters& counters() const { return counters_; }
  /// From now on overlapCells, foundCells and countedFree count only the cells in *cells (null:
  /// every cell). `cells` has the maps' size and must outlive *this; call it before the first
  /// exchange().
  void countWithin(const CellBits* cells) { counted_ = cells; }
  /// Counted cells that more than one robot found with its own sensor while they were unknown to it.
  int overlapCells() const { return overlap_cells_; }
  /// Counted cells `robot` found with its own sensor while they were unknown to it.
  int foundCells(int robot) const { return found_[static_cast<std::size_t>(robot)]; }
  /// Counted cells that `robot`'s own map knows as free, sensed or received.
  int countedFree(int robot) const { return counted_free_[static_cast<std::size_t>(robot)]; }
  /// Planner computations in the latest decide() (shared ones counted once).
  int plannerRounds() const { return planner_rounds_; }

  /// Bytes of heap storage held now: the robots' maps, logs, messages and planners.
  std::size_t memoryBytes() const;
  /// What memoryBytes() comes to for `robots` robots on `geometry` with `config` and distances in
  /// `mode` [bytes]. Each robot is counted with a map that learns every cell (its change list too:
  /// it is cleared only when the robot plans for itself), a log of every cell and a planner of its
  /// own; a link with latency L holds up to L + 1 messages of at most `cells_per_message` cells
  /// (what a robot senses in one round; at most `bandwidth` when limited). A message carrying a
  /// longer backlog (the first one after a separation) is not counted beyond that.
  static std::size_t estimateMemoryBytes(const GridGeometry& geometry, int robots,
                                         const CommConfig& config, std::size_t cells_per_message,
                                         DistanceMode mode);

 private:
  struct LogEntry {
    std::int32_t cell;
    std::int16_t via;  // robot the cell came from (the robot itself when sensed)
    Knowledge knowledge;
  };
  struct Message {
    int due = 0;
    int from = 0;
    HeardPose beacon;
    std::vector<std::pair<std::int32_t, Knowledge>> cells;
  };

  std::size_t pair(int a, int b) const {
    return static_cast<std::size_t>(a) * maps_.size() + static_cast<std::size_t>(b);
  }
  void computeLinks(const TruthMap& truth, BlockingView truth_blocking,
                    std::span<const RobotState> robots);
  /// Applies the messages to `robot` due at `iteration` whose sender is below (`lower`) or above it.
  void deliver(int robot, int iteration, bool lower);
  void send(int from, int to, const RobotState& state, int iteration);
  /// Appends map changes [begin, end) of robot's changed-cell list to its log and hash.
  void logChanges(int robot, std::size_t begin, int via);
  void recordCell(int robot, int cell, Knowledge k, int via);
  bool sameKnowledge(int a, int b) const;
  double uniform();

  CommConfig config_;
  std::vector<BeliefMap> maps_;
  std::vector<std::vector<LogEntry>> logs_;
  std::vector<std::uint64_t> hashes_;        // of each map's observe order
  std::vector<std::size_t> cursors_;         // [from * n + to]: next log entry to offer
  std::vector<HeardPose> heard_;             // [robot * n + other]
  std::vector<std::uint8_t> direct_, contact_;
  std::vector<std::vector<Message>> inbox_;  // [robot]: in sending order
  // Cell lists of delivered messages, kept for reuse: no allocation per message once grown.
  std::vector<std::vector<std::pair<std::int32_t, Knowledge>>> spare_cells_;
  std::mt19937_64 loss_rng_;
  CommCounters counters_;
  Grid<std::uint8_t> found_by_;  // robots that found each cell with their own sensor (capped)
  int overlap_cells_ = 0;
  std::vector<int> found_;  // [robot]
  std::vector<int> counted_free_;  // [robot]
  const CellBits* counted_ = nullptr;

  // Planning, per robot; buffers reused.
  std::vector<TeamPlanner> planners_;
  std::vector<int> planned_by_;  // whose planner robot r last decided on, or -1
  std::vector<std::vector<int>> view_ids_;
  std::vector<std::vector<Vec2>> view_positions_;
  std::vector<std::vector<double>> view_headings_;
  std::vector<std::vector<Decision>> view_decisions_;
  std::vector<std::uint8_t> computed_;
  std::vector<int> component_, stack_;
  int planner_rounds_ = 0;
  int forget_after_ = 0;  // forgetAfter() of the run
  int now_ = 0;           // iteration of the latest exchange()
};

}  // namespace dc
