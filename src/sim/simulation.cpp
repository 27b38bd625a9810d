#include "discoverage/sim/simulation.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <sstream>

#include "discoverage/sim/explorable.hpp"

namespace dc {
namespace {

// Labels 4-connected components of cells with mask != 0; returns the label grid (-1 elsewhere)
// and writes each component's size.
Grid<std::int32_t> labelComponents(const Grid<std::uint8_t>& mask, std::vector<int>& sizes) {
  Grid<std::int32_t> label(mask.width(), mask.height(), -1);
  std::vector<int> stack;
  sizes.clear();
  for (int start = 0; start < mask.size(); ++start) {
    if (!mask[start] || label[start] >= 0) continue;
    const int id = static_cast<int>(sizes.size());
    int size = 0;
    stack.push_back(start);
    label[start] = id;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      ++size;
      const Cell c = mask.cellOf(i);
      const Cell nb[4] = {{c.x + 1, c.y}, {c.x - 1, c.y}, {c.x, c.y + 1}, {c.x, c.y - 1}};
      for (Cell n : nb) {
        if (!mask.contains(n)) continue;
        const int j = mask.index(n);
        if (mask[j] && label[j] < 0) {
          label[j] = id;
          stack.push_back(j);
        }
      }
    }
    sizes.push_back(size);
  }
  return label;
}

// Under limited communication the union map serves only to judge completion: the nearest frontier
// of each robot is as far as the field needs to go (with none reachable it covers everything).
class NearestFrontierDemand final : public Strategy {
 public:
  FieldDemand fieldDemand(const GridGeometry&, int) const override { return {1.0, 0.0}; }
  std::string_view name() const override { return "nearest-frontier"; }
  void decide(const TeamView&, std::span<Decision>) override { assert(false); }
};

const NearestFrontierDemand kNearestFrontier;

}  // namespace

Grid<std::uint8_t> reachableFreeCells(const TruthMap& truth, std::span<const Vec2> starts) {
  return connectedCells(configurationSpace(truth, 0.0), truth.geometry, starts);
}

Status checkStarts(const TruthMap& truth, std::span<const Vec2> starts, double robot_radius) {
  const GridGeometry& geo = truth.geometry;
  const Grid<std::uint8_t> space = configurationSpace(truth, robot_radius);
  std::vector<int> sizes;
  const Grid<std::int32_t> label = labelComponents(space, sizes);
  const int largest = sizes.empty() ? 0 : *std::max_element(sizes.begin(), sizes.end());
  for (std::size_t r = 0; r < starts.size(); ++r) {
    const Vec2 p = starts[r];
    const Cell c = geo.cellAt(p);
    std::ostringstream where;
    where << "robot " << r << " start (" << p.x << ", " << p.y << ")";
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !geo.contains(c)) {
      std::ostringstream m;
      m << where.str() << " is outside the map [" << geo.origin.x << ", "
        << geo.origin.x + geo.widthMetres() << "] x [" << geo.origin.y << ", "
        << geo.origin.y + geo.heightMetres() << "] m";
      return Error{"starts", m.str()};
    }
    if (truth.cells.at(c) != Truth::Free) {
      return Error{"starts", where.str() + (truth.cells.at(c) == Truth::Void
                                                ? " is outside the environment (unknown cell)"
                                                : " is inside an obstacle")};
    }
    if (!space.at(c)) {
      std::ostringstream m;
      m << where.str() << " is closer than the robot radius " << robot_radius
        << " m to an obstacle or the map border";
      return Error{"starts", m.str()};
    }
    const int size = sizes[label.at(c)];
    if (size * 20 < largest) {
      std::ostringstream m;
      m << where.str() << " is in a closed pocket of " << size << " cells, cut off from the main free space ("
        << largest << " cells)";
      return Error{"starts", m.str()};
    }
    for (std::size_t o = 0; o < r; ++o) {
      if (starts[o] == p) {
        std::ostringstream m;
        m << where.str() << " coincides with robot " << o << "'s start";
        return Error{"starts", m.str()};
      }
    }
  }
  return {};
}

std::vector<Vec2> randomStarts(const TruthMap& truth, int count, double robot_radius,
                               std::mt19937_64& rng) {
  const Grid<std::uint8_t> space = configurationSpace(truth, robot_radius);
  std::vector<int> sizes;
  const Grid<std::int32_t> label = labelComponents(space, sizes);
  if (sizes.empty() || count <= 0) return {};
  const int largest = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  std::vector<int> candidates;
  for (int i = 0; i < label.size(); ++i)
    if (label[i] == largest) candidates.push_back(i);
  if (static_cast<int>(candidates.size()) < count) return {};
  // Partial Fisher-Yates with explicit index arithmetic: std::shuffle and the std distributions
  // other than the engine are not bit-identical across standard libraries.
  std::vector<Vec2> out;
  for (int k = 0; k < count; ++k) {
    const std::uint64_t span = candidates.size() - static_cast<std::size_t>(k);
    const std::size_t pick = static_cast<std::size_t>(k) + static_cast<std::size_t>(rng() % span);
    std::swap(candidates[static_cast<std::size_t>(k)], candidates[pick]);
    out.push_back(truth.geometry.cellCentre(candidates[static_cast<std::size_t>(k)]));
  }
  return out;
}

Simulation::Simulation(TruthMap truth, SimConfig config, std::vector<Vec2> starts,
                       std::unique_ptr<Strategy> strategy)
    : truth_(std::move(truth)),
      config_(std::move(config)),
      strategy_(std::move(strategy)),
      belief_(truth_.geometry, config_.robot_radius),
      rng_(config_.seed),
      planner_(plannerSettings(config_)) {
  assert(strategy_ && !starts.empty());
  assert(validateConfig(config_).ok());
  assert(config_.start_headings.empty() || config_.start_headings.size() == starts.size());
  // One source for every fact: the robots are the starts, the strategy is the object.
  config_.starts = starts;
  config_.robot_count = static_cast<int>(starts.size());
  config_.strategy = std::string(strategy_->name());
  config_.strategy_parameters = namedParameterValues(*strategy_);
  for (std::size_t i = 0; i < starts.size(); ++i) {
    RobotState r;
    r.position = starts[i];
    r.heading = config_.start_headings.empty() ? 0.0 : config_.start_headings[i];
    robots_.push_back(r);
  }
  const Grid<std::uint8_t> reachable = reachableFreeCells(truth_, starts);
  for (std::uint8_t v : reachable) reachable_cells_ += v;
  explorable_ = CellBits(dc::explorableCells(truth_, starts, config_.robot_radius));
  explorable_cells_ = explorable_.count();
  stall_limit_ = effectiveStallLimit(config_, truth_.geometry.widthMetres(), truth_.geometry.heightMetres());
  iteration_cap_ = effectiveIterationCap(config_, explorableArea());
  decisions_.resize(robots_.size());
  for (const RobotState& r : robots_) positions_.push_back(r.position);
  periods_ = decisionPeriods(config_, robotCount());
  phases_ = decisionPhases(config_, robotCount());
  all_due_ = std::all_of(periods_.begin(), periods_.end(), [](int p) { return p == 1; });
  due_.assign(robots_.size(), 1);
  if (config_.comm.model == CommModel::Limited) {
    knowledge_ = std::make_unique<TeamKnowledge>(truth_.geometry, config_.robot_radius, config_.comm,
                                                 robotCount(), config_.seed, planner_.settings());
    knowledge_->countWithin(&explorable_);
    isolated_iterations_.assign(robots_.size(), 0);
  }
  senseAll();
  initial_explored_m2_ = belief_.knownFreeCount() * truth_.geometry.cellArea();
  last_known_free_ = belief_.knownFreeCount();
  record();
}

void Simulation::senseAll() {
  // The change report is not used here; clearing it keeps its memory bounded.
  belief_.clearChanges();
  for (const RobotState& r : robots_)
    sense(truth_, truth_.cells, r.position, config_.sensor_range, belief_, sensor_scratch_);
  for (const int i : belief_.changedCells())
    known_explorable_ += explorable_[i] && belief_.at(i) == Knowledge::Free;
  if (knowledge_)
    knowledge_->exchange(truth_, truth_.cells, robots_, config_.sensor_range, iteration_, sensor_scratch_);
}

void Simulation::decideAll() {
  if (!all_due_)
    for (std::size_t r = 0; r < robots_.size(); ++r)
      due_[r] = (iteration_ + phases_[r]) % periods_[r] == 0 ? 1 : 0;
  if (knowledge_) {
    knowledge_->decide(robots_, due_, *strategy_, decisions_);
    return;
  }
  if (all_due_) {
    planner_.decide(*strategy_, decisions_, profile_ ? &decide_times_ : nullptr);
    return;
  }
  team_decisions_.resize(decisions_.size());
  planner_.decide(*strategy_, team_decisions_, profile_ ? &decide_times_ : nullptr);
  for (std::size_t r = 0; r < robots_.size(); ++r)
    if (due_[r]) decisions_[r] = team_decisions_[r];
}

void Simulation::computeFields(bool bounded) {
  positions_.clear();
  headings_.clear();
  for (const RobotState& r : robots_) {
    positions_.push_back(r.position);
    headings_.push_back(r.heading);
  }
  const Strategy& demand = knowledge_ ? static_cast<const Strategy&>(kNearestFrontier) : *strategy_;
  planner_.computeFields(belief_, positions_, headings_, demand, bounded);
}

TeamView Simulation::currentView() {
  computeFields(false);
  return planner_.view(profile_ ? &decide_times_ : nullptr);
}

void Simulation::startPhases() {
  if (!profile_) return;
  *profile_ = PhaseTimes{};
  decide_times_ = DecideTimes{};
  planner_.resetTimes();
  phase_start_ = std::chrono::steady_clock::now();
}

void Simulation::absorbPlannerTimes(const Phase* within) {
  if (!profile_) return;
  static constexpr Phase kPhaseOf[kPlannerStageCount] = {Phase::Masks, Phase::Geodesic,
                                                         Phase::Directions, Phase::Partition};
  const PlannerTimes& t = planner_.times();
  for (std::size_t s = 0; s < kPlannerStageCount; ++s) (*profile_)[kPhaseOf[s]] += t.stage_s[s];
  if (within) (*profile_)[*within] -= t.total();
  planner_.resetTimes();
  phase_start_ = std::chrono::steady_clock::now();
}

void Simulation::endPhase(Phase phase) {
  if (!profile_) return;
  const auto now = std::chrono::steady_clock::now();
  (*profile_)[phase] += std::chrono::duration<double>(now - phase_start_).count();
  phase_start_ = now;
}

bool Simulation::step() {
  if (status_ != RunStatus::Running) return false;
  startPhases();
  computeFields(true);
  absorbPlannerTimes(nullptr);
  // A finished run leaves complete fields behind, for pictures of its last state.
  auto finish = [this](RunStatus status) {
    status_ = status;
    if (!planner_.field().complete) computeFields(false);
    return false;
  };
  if (planner_.frontierPartition().total() == 0) {
    if (completed_at_ < 0) completed_at_ = iteration_;
    if (iteration_ - completed_at_ >= config_.coverage_iterations) return finish(RunStatus::Complete);
  } else if (iteration_ - last_growth_iteration_ >= stall_limit_) {
    return finish(RunStatus::Stalled);
  }
  if (iteration_ >= iteration_cap_) return finish(RunStatus::MaxIterations);
  decideAll();
  if (profile_) {
    // decide() as a whole lands in Heading; its timed parts are moved to their own phases.
    endPhase(Phase::Heading);
    // A recomputation of the complete field inside decide() counts to the field phases.
    const Phase heading = Phase::Heading;
    absorbPlannerTimes(&heading);
    PhaseTimes& t = *profile_;
    t[Phase::Objective] = decide_times_.objective_s;
    t[Phase::Fallback] = decide_times_.fallback_s;
    t[Phase::Heading] -= decide_times_.objective_s + decide_times_.fallback_s;
  }
  for (std::size_t i = 0; i < robots_.size(); ++i)
    applyDynamics(config_, knowledge_ ? knowledge_->motionMask(static_cast<int>(i)) : planner_.blocking(),
                  truth_.geometry, decisions_[i], rng_, robots_[i]);
  endPhase(Phase::Motion);
  ++iteration_;
  senseAll();
  endPhase(Phase::Sensing);
  if (belief_.knownFreeCount() > last_known_free_) {
    last_known_free_ = belief_.knownFreeCount();
    last_growth_iteration_ = iteration_;
  }
  record();
  endPhase(Phase::Record);
  return true;
}

void Simulation::revealAll() {
  for (int i = 0; i < truth_.cells.size(); ++i)
    belief_.observe(i, truth_.cells[i] == Truth::Free ? Knowledge::Free : Knowledge::Obstacle);
  last_known_free_ = belief_.knownFreeCount();
  known_explorable_ = explorable_cells_;
}

void Simulation::run() {
  while (step()) {
  }
}

void Simulation::record() {
  const GridGeometry& geo = truth_.geometry;
  IterationMetrics m;
  m.iteration = iteration_;
  m.explored_m2 = belief_.knownFreeCount() * geo.cellArea();
  m.explored_fraction = explorable_cells_ > 0 ? static_cast<double>(known_explorable_) / explorable_cells_ : 1.0;
  const double rate = static_cast<double>(robots_.size()) * 2.0 * config_.speed * config_.sensor_range;
  m.optimum_m2 = std::min(initial_explored_m2_ + rate * iteration_, explorableArea());
  m.frontier_cells = static_cast<int>(belief_.frontierCells().size());
  for (const RobotState& r : robots_) {
    m.path_length_m += r.path_length;
    if (iteration_ > 0 && r.mode != RobotMode::Explore) ++m.unemployed_robots;
  }
  history_.push_back(m);
  trajectory_.insert(trajectory_.end(), robots_.begin(), robots_.end());
  if (knowledge_) recordComm();
}

void Simulation::recordComm() {
  const TeamKnowledge& k = *knowledge_;
  const int n = robotCount();
  CommMetrics c;
  c.min_own_fraction = 1.0;
  for (int r = 0; r < n; ++r) {
    const double own = explorable_cells_ > 0 ? static_cast<double>(k.countedFree(r)) / explorable_cells_ : 1.0;
    own_fraction_history_.push_back(own);
    c.min_own_fraction = std::min(c.min_own_fraction, own);
    bool alone = true;
    for (int o = 0; o < n; ++o) {
      if (o == r || !k.inContact(r, o)) continue;
      alone = false;
      if (o > r) ++c.links;
    }
    if (alone && n > 1) {
      ++c.isolated_robots;
      if (iteration_ > 0) ++isolated_iterations_[static_cast<std::size_t>(r)];
    }
  }
  c.overlap_fraction = explorable_cells_ > 0 ? static_cast<double>(k.overlapCells()) / explorable_cells_ : 0.0;
  if (explorable_cells_ > 0) {
    double sum = 0.0, sum2 = 0.0;
    for (int r = 0; r < n; ++r) {
      const double f = static_cast<double>(k.foundCells(r)) / explorable_cells_;
      sum += f;
      sum2 += f * f;
    }
    const double mean = sum / n;
    c.found_fraction_std = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
  }
  c.messages_sent = k.counters().messages_sent;
  c.messages_lost = k.counters().messages_lost;
  c.cells_sent = k.counters().cells_sent;
  comm_history_.push_back(c);
}

}  // namespace dc
