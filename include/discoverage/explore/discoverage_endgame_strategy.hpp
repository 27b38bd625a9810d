#pragma once
// DisCoverage with an end-game: the paper's objective while there is area to head for, the nearest
// frontier (MinDist) for remnants. A variant beyond the paper; `discoverage` stays the paper method.
//
// Why: DisCoverage's adaptive sigma (paper V-A) sets the distance scale to the nearest frontier, so
// a robot heads for the angular mass of all its frontier cells. Once the open area is known, what is
// left are remnants: short frontier pieces (often single cells along walls) scattered over the map.
// Their mass points across the map, the robot drives past the near ones and must come back for each
// later, which is the long tail after ~100 % explored. A remnant reveals little, so the objective's
// reason to prefer mass (heading where most can be seen) no longer holds; the nearest-first tour of
// frontier-based exploration (Yamauchi, CIRA 1997) is then the cheap way to close them. Weighing
// frontier cells by what they can still reveal rather than counting them follows the utility of
// Burgard, Moors, Stachniss, Schneider (IEEE T-RO 2005); here it only decides when to hand over.
//
// Rule, per robot i, over its DisCoverage terms (its frontier cells but its own cell, with distance
// weight >= weight_cutoff, exactly the set the paper objective sums) and its frontier cells within
// geodesic distance judge_range * r (below):
//  * These cells are grouped into clusters (8-connected frontier cells). A cluster is a remnant
//    when its length, cells x resolution, is at most remnant_length * r (r the sensing radius): a
//    piece that short is cleared by one look from near it, while the frontier of an open unknown
//    area is an arc of about pi r or longer; and when it lies beside a gap in a seen wall: of the
//    unknown cells beside its cells (8-neighbours, counted once per frontier cell beside them) at
//    least the fraction wall_gap have a known obstacle among their own 8-neighbours (the
//    collection waives this test for pieces up to collect_length * r). The frontier across a
//    corridor or a room opening is as short, but the unknown cells beyond it lie in the open
//    between the opening's sides, away from known obstacles: with length alone the robot took
//    openings for remnants and explored them nearest-first, later to 99 % than DisCoverage in
//    mazes and houses (docs/endgame.md). An opening of one or two cells passes the test (its
//    unknown cells touch both sides); openings that narrow admit no robot wider than a cell.
//  * Hand-over: when every cluster is a remnant, the robot steers to its nearest frontier cell as
//    MinDist does (include/discoverage/explore/frontier_targets.hpp, steerToward).
//  * Collection of what would be left behind: when the cluster of the nearest frontier cell is a
//    remnant within geodesic distance collect_range * r and the first segment of the path to it
//    turns at least collect_behind (a quarter turn) away from the objective's heading, the robot
//    takes it first: the detour is at most that distance now, against a return trip later. A
//    remnant ahead is left to the objective: the robot passes it and most such remnants (gaps in
//    dashed walls along a drift) are seen from the way without a stop; collected, they cost a
//    stop each, later to 99 % than DisCoverage in the mine of docs/endgame.md. Nor is a remnant
//    collected when another weighted frontier cell lies beyond it, farther along a path whose
//    first segment leaves within collect_alone (pi/8) of the remnant's: the robot goes that way
//    again for that cell and passes the remnant then (the way out of a dead-end drift of a mine);
//    a trip back is saved only for a remnant that would need a trip of its own. A piece up to
//    collect_length * r (default 0.5 r) is collected by its length alone, beside a wall gap or
//    not: the frontier of a closet, of a strip along a wall not yet seen or of a cell where walls
//    meet, which the wall-gap test misses and which otherwise costs a trip of its own at the end.
//    Up to the whole remnant length one robot finishes sooner still, but mazes and hospital wards
//    are then later to 99 %: their side openings, 1-2 m wide, are collected and explored nearest
//    first (docs/endgame.md).
//  * Otherwise it follows the DisCoverage heading (paper eqs. 2-8, same tunables and defaults but
//    one): the adaptive sigma is sigma_scale = 0.5 times the distance d_0 to the nearest frontier,
//    not d_0. With the paper's d_0 a robot heads for the angular mass of frontier up to several d_0
//    away and leaves pieces of the open area behind for later trips: the tail is not only remnants.
//    With half of it, frontier beyond about 2 d_0 weighs little, the robot clears the frontier
//    around it before it moves on (toward the nearest-first order of MinDist, which DisCoverage
//    with nearest_only reduces to, paper IV-C), and the objective still aggregates what is near.
//    On the survey of docs/endgame.md this, not the two rules, took most groups to MinDist's 100 %;
//    the price is 99 % later than DisCoverage in some houses, whose large rooms DisCoverage's
//    mass-first order sees sooner.
//  * Which clusters: those of the cells the objective weighs, and of the robot's frontier cells
//    within geodesic distance judge_range * r (default 1 r: what one look around it covers). The
//    weighed cells alone reach about 3 d_0 on the shorter scale (weight_cutoff), which shrinks
//    with d_0: beside a stepped wall or among the gaps of a mine drift the nearest frontier cell
//    is a cell or two away, "every cluster is a remnant" then holds for the few cells near the
//    robot while the open frontier lies a few metres on, and the hand-over took the nearest-first
//    order in the middle of the run (judge_range 0, the rule until 2026-12-25; docs/endgame.md).
//    A cluster is judged by its part within that reach. With whole_frontier 1 both rules judge
//    the clusters of all of the robot's frontier cells (its Voronoi cell; a piece is then its
//    whole length): the hand-over waits until what the robot has left is remnants; on the survey
//    it misses 17 goals to judge_range 1's 14 and needs the complete field far more often
//    (docs/endgame.md, Design iterations).
//  * A robot with no frontier in its Voronoi cell seeks one (seek_frontier, default on): it
//    heads for another robot's frontier cell that lies beyond one sensing radius of that robot
//    and at most one sensing radius farther from itself (seek_beyond, seek_compete), and takes
//    that part of the frontier over when it gets there (include/discoverage/explore/
//    frontier_seek.hpp, after Yamauchi, Agents 1998). The paper's robots cover their cells
//    instead (paper V-B); with four robots a fifth to two fifths of the robot-iterations in
//    the survey's mazes, mine and houses were spent so. Without the two limits idle robots drove
//    across the map to the last frontier of others: the team's path grew in 12 of the 16 maps,
//    by up to a quarter (docs/endgame.md).
// remnant_length = 0 and seek_frontier = 0 turn the rules off except for clusters of no cells,
// so the variant then decides exactly as `discoverage` with the same sigma_scale; wall_gap = 0
// judges remnants by length alone.
//
// Bounded computation: it asks for DisCoverage's field plus judge_range * r (fieldDemand, margin
// in sensing radii) and reads only cells with weight >= weight_cutoff or within that distance,
// which that field always reaches, so its decisions on the bounded field equal those on the
// complete one. With a cutoff (and whole_frontier 0), a cluster so far away that its cells weigh
// below the cutoff and lie beyond judge_range is not seen, as it is not by the objective. With
// whole_frontier the bounded field holds only part of the robot's frontier. That part often
// settles both rules: a cluster in it longer than a remnant is longer in the whole frontier, and
// a cluster none of whose cells borders an unreached frontier cell is whole. When it does not
// (every cluster in it may be a remnant, or the nearest cell's cluster may be one and runs on
// beyond the field), classify() says Rule::Undecided and boundedFieldSufficed() is false: the
// simulator computes the complete field and asks again, so the decisions are those on the
// complete field. Cost per robot and iteration: O(n log n) for the n frontier cells it judges
// and the robot's frontier cells in the field, on top of DisCoverage's (the wall-gap count reads
// 81 belief cells per frontier cell); no per-cell buffers.

#include <array>
#include <cstdint>
#include <numbers>
#include <vector>

#include "discoverage/explore/coverage_fallback.hpp"
#include "discoverage/explore/discoverage_strategy.hpp"
#include "discoverage/explore/frontier_seek.hpp"
#include "discoverage/explore/strategy.hpp"

namespace dc {

class DisCoverageEndgameStrategy final : public Strategy {
 public:
  static constexpr std::array<ParameterSpec, 18> kParameters{{
      DisCoverageStrategy::kParameters[0],  // theta
      DisCoverageStrategy::kParameters[1],  // sigma
      DisCoverageStrategy::kParameters[2],  // follow_local_optimum
      DisCoverageStrategy::kParameters[4],  // heading_bins
      DisCoverageStrategy::kParameters[5],  // weight_cutoff
      {"remnant_length", 1.0, 0.0, 100.0, "-",
       "a frontier cluster whose length (cells x resolution) is at most this many sensing radii is "
       "a remnant, cleared by one look; 0 = plain DisCoverage"},
      {"collect_range", 1.0, 0.0, 100.0, "-",
       "a remnant holding the nearest frontier cell is taken first when that cell is within this "
       "many sensing radii (geodesic); 0 = only the hand-over"},
      {"handover", 1.0, 0.0, 1.0, "bool",
       "1 = steer to the nearest frontier cell (MinDist) when every cluster is a remnant"},
      {"wall_gap", 1.0, 0.0, 1.0, "-",
       "a short cluster is a remnant only when at least this fraction of the unknown cells "
       "beside it touch a known obstacle (a gap in a seen wall, not an opening; the collection "
       "waives it up to collect_length); 0 = length alone"},
      {"collect_behind", std::numbers::pi / 2.0, 0.0, std::numbers::pi, "rad",
       "collect a remnant only when the path to it turns at least this far from the objective's "
       "heading (left behind, not passed on the way); 0 = in any direction"},
      {"collect_alone", std::numbers::pi / 8.0, 0.0, std::numbers::pi, "rad",
       "collect a remnant only when no other weighted frontier cell lies beyond it within this "
       "angle of its path's first segment (a trip back for it would be a trip for it alone); "
       "0 = whatever lies beyond"},
      {"sigma_scale", 0.5, 0.01, 100.0, "-",
       "the adaptive sigma is this times the geodesic distance to the nearest frontier cell "
       "(discoverage: 1, the paper's); 0.5 = the frontier around the nearest cell outweighs mass "
       "farther away, so less is left behind"},
      {"collect_length", 0.5, 0.0, 100.0, "-",
       "the collection takes a remnant at most this many sensing radii long by its length alone, "
       "a longer one only beside a wall gap (wall_gap); 0 = always with the wall gap, "
       "remnant_length = by length alone"},
      {"whole_frontier", 0.0, 0.0, 1.0, "bool",
       "1 = both rules judge the clusters of all of the robot's frontier cells (a complete field "
       "whenever a bounded one does not settle them), 0 = only of those its objective weighs"},
      {"judge_range", 1.0, 0.0, 100.0, "-",
       "both rules judge the clusters of the robot's frontier cells that its objective weighs and "
       "of those within this geodesic distance, in sensing radii; 0 = only the weighed ones"},
      {"seek_frontier", 1.0, 0.0, 1.0, "bool",
       "a robot with no frontier in its Voronoi cell: 1 = heads along its geodesic path for the "
       "nearest frontier cell of another robot that it can share (seek_beyond, seek_compete), "
       "else covers its cell; 0 = geodesic Voronoi coverage (the paper's fallback)"},
      {"seek_beyond", 1.0, 0.0, 100.0, "-",
       "seek_frontier heads only for frontier cells farther than this many sensing radii from "
       "the robot whose Voronoi cell holds them (geodesic): nearer ones its owner sees soon"},
      {"seek_compete", 1.0, 0.0, 100.0, "-",
       "seek_frontier heads only for frontier cells at most this many sensing radii farther "
       "from it than from their owner; 0 = any"},
  }};

  explicit DisCoverageEndgameStrategy(const ParameterValues& values);
  std::string_view name() const override { return "discoverage-endgame"; }
  std::span<const ParameterSpec> parameters() const override { return kParameters; }
  ParameterValues parameterValues() const override { return values_; }
  void decide(const TeamView& view, std::span<Decision> decisions) override;
  FieldDemand fieldDemand(const GridGeometry& geometry, int robot_count) const override {
    FieldDemand demand = paper_.fieldDemand(geometry, robot_count);
    if (demand.factor > 0.0) demand.margin_ranges = judge_range_;
    return demand;
  }
  bool boundedFieldSufficed() const override { return !undecided_; }
  /// seek_frontier's field and scratch.
  std::size_t memoryBytes() const override;
  std::size_t estimateMemoryBytes(const GridGeometry& geometry, int robot_count,
                                  DistanceMode mode) const override;

  /// What decides robot i this iteration (for tests and inspection). Undecided: with
  /// whole_frontier on a bounded field, the part of the robot's frontier that field holds does
  /// not settle a rule; the complete field does.
  enum class Rule : std::uint8_t { None, Objective, Collect, Handover, Undecided };
  /// The rule that decides robot i in this view (None: no terms, the coverage fallback decides).
  /// `nearest` receives its nearest frontier cell (-1 when none) and `largest_cluster` the length
  /// [m] of its largest cluster of the cells the rules judge: its weighted frontier cells and
  /// those within judge_range, or all its frontier cells in the field with whole_frontier (0 when
  /// none).
  Rule classify(const TeamView& view, int robot, int& nearest, double& largest_cluster);
  /// Whether the last decide() sent robot i, which had no frontier cell, toward another robot's
  /// frontier (seek_frontier); false for a robot it left to the coverage fallback, or that had
  /// frontier cells.
  bool seeks(int robot) const {
    return robot >= 0 && static_cast<std::size_t>(robot) < sought_.size() &&
           sought_[static_cast<std::size_t>(robot)] != 0;
  }
  /// The DisCoverage objective on the variant's distance scale (sigma_scale and the paper's
  /// tunables as given): its objectiveTerms() are the terms the Objective rule maximises.
  const DisCoverageStrategy& objective() const { return paper_; }

 private:
  // Whether the rules judge more than the terms' cells (whole_frontier, judge_range): then
  // classify() gathers them in cluster_cells_.
  bool ownClusterList() const { return whole_frontier_ || judge_range_ > 0.0; }
  // The cells clustered, ascending: the terms' cells and those within judge_range, or all of the
  // robot's with whole_frontier (only the terms' with neither).
  const std::vector<int>& clustered() const { return ownClusterList() ? cluster_cells_ : terms_cells_; }
  // Position in clustered() of the term at position k of terms_cells_.
  int clusterPosition(std::size_t k) const {
    return ownClusterList() ? term_pos_[k] : static_cast<int>(k);
  }
  // Cells per 8-connected cluster of clustered(): fills parent_ and cluster_size_.
  void clusterCells(const GridGeometry& geometry);
  // Per cluster root, from the 8-neighbours of its cells: with `wall_gaps`, the unknown ones
  // (counted once per cell beside them) and how many of those have a known obstacle among their
  // own 8-neighbours; with `open` (whole_frontier on a bounded field), whether one is an unreached
  // frontier cell, so that the cluster may go on beyond the field.
  void scanNeighbours(const TeamView& view, bool wall_gaps, bool open);
  // Short enough, and (with a wall-gap fraction above 0) beside a gap in a seen wall.
  bool isRemnant(int root, double remnant_length, double res, double wall_gap) const;
  // A weighted frontier cell outside cluster `root`, farther than the term at position
  // `nearest_term` of terms_cells_ and within collect_alone of the direction of the path to it:
  // the robot passes the remnant again.
  bool frontierBeyond(const TeamView& view, int root, int nearest_term);

  DisCoverageStrategy paper_;
  bool whole_frontier_;
  double judge_range_;
  double remnant_length_;
  double collect_range_;
  bool handover_;
  double wall_gap_;
  double collect_behind_;
  double collect_alone_;
  double collect_length_;
  double sigma_ = 0.0;     // of the last classify() [m]
  HeadingChoice choice_;  // the objective's, of the last classify()
  Decision steer_;        // toward `nearest`, of the last classify() (Collect, Handover)
  std::vector<HeadingTerm> terms_;
  std::vector<int> terms_cells_;
  std::vector<int> cluster_cells_;  // whole_frontier: the robot's frontier cells but its own
  std::vector<int> term_pos_;       // whole_frontier: each terms_cells_ entry's position there
  std::vector<int> parent_;        // union-find over clustered() positions
  std::vector<int> cluster_size_;  // by root position
  std::vector<int> gap_unknown_;   // by root position (scanNeighbours)
  std::vector<int> gap_touching_;  // by root position
  std::vector<std::uint8_t> open_;  // by root position (scanNeighbours)
  bool undecided_ = false;          // some robot of the last decide() was Rule::Undecided
  CoverageScratch coverage_;
  std::vector<std::uint8_t> needs_coverage_;
  bool seek_frontier_;
  SeekOptions seek_;
  SeekScratch seek_scratch_;
  std::vector<std::uint8_t> sought_;  // by robot, of the last decide() (seeks)
  ParameterValues values_;
};

}  // namespace dc
