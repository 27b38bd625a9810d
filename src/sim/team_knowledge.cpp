#include "discoverage/sim/team_knowledge.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstring>

#include "discoverage/core/line_of_sight.hpp"

namespace dc {
namespace {

constexpr std::uint64_t kHashPrime = 0x100000001b3ULL;

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

}  // namespace

TeamKnowledge::TeamKnowledge(const GridGeometry& geometry, double inflation_radius,
                             const CommConfig& config, int robots, std::uint64_t seed,
                             PlannerSettings settings)
    : config_(config), loss_rng_(commGeneratorSeed(seed)), found_by_(geometry.width, geometry.height, 0) {
  assert(robots > 0 && robots < 32768);
  const auto n = static_cast<std::size_t>(robots);
  maps_.reserve(n);
  for (std::size_t r = 0; r < n; ++r) maps_.emplace_back(geometry, inflation_radius);
  logs_.resize(n);
  hashes_.assign(n, 0xcbf29ce484222325ULL);
  cursors_.assign(n * n, 0);
  heard_.assign(n * n, HeardPose{});
  direct_.assign(n * n, 0);
  contact_.assign(n * n, 0);
  inbox_.resize(n);
  planners_.assign(n, TeamPlanner(settings));
  planned_by_.assign(n, -1);
  view_ids_.resize(n);
  view_positions_.resize(n);
  view_headings_.resize(n);
  view_decisions_.resize(n);
  computed_.assign(n, 0);
  found_.assign(n, 0);
  counted_free_.assign(n, 0);
  forget_after_ = forgetAfter(config, settings.sensor_range, settings.speed);
}

const Grid<std::uint8_t>& TeamKnowledge::motionMask(int robot) const {
  const int by = planned_by_[static_cast<std::size_t>(robot)];
  return planners_[static_cast<std::size_t>(by < 0 ? robot : by)].blocking();
}

double TeamKnowledge::uniform() {
  // 53 random bits: exact and the same on every standard library.
  return static_cast<double>(loss_rng_() >> 11) * 0x1.0p-53;
}

void TeamKnowledge::recordCell(int robot, int cell, Knowledge k, int via) {
  const auto r = static_cast<std::size_t>(robot);
  logs_[r].push_back(LogEntry{cell, static_cast<std::int16_t>(via), k});
  hashes_[r] = (hashes_[r] ^ static_cast<std::uint64_t>(cell)) * kHashPrime;
  if (counted_ && !(*counted_)[cell]) return;
  if (k == Knowledge::Free) ++counted_free_[r];
  if (via == robot) {
    ++found_[r];
    std::uint8_t& found = found_by_[cell];
    if (found == 1) ++overlap_cells_;
    if (found < 2) ++found;
  }
}

void TeamKnowledge::logChanges(int robot, std::size_t begin, int via) {
  const BeliefMap& map = maps_[static_cast<std::size_t>(robot)];
  const std::vector<int>& changed = map.changedCells();
  for (std::size_t k = begin; k < changed.size(); ++k) recordCell(robot, changed[k], map.at(changed[k]), via);
}

void TeamKnowledge::computeLinks(const TruthMap& truth, BlockingView truth_blocking,
                                 std::span<const RobotState> robots) {
  const int n = robotCount();
  const double range2 = config_.range * config_.range;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      const Vec2 pa = robots[static_cast<std::size_t>(a)].position;
      const Vec2 pb = robots[static_cast<std::size_t>(b)].position;
      const double dx = pa.x - pb.x, dy = pa.y - pb.y;
      bool link = std::isinf(config_.range) || dx * dx + dy * dy <= range2;
      if (link && config_.line_of_sight) link = segmentClear(truth_blocking, truth.geometry, pa, pb);
      direct_[pair(a, b)] = direct_[pair(b, a)] = link ? 1 : 0;
    }
  if (!config_.relay) {
    contact_ = direct_;
    return;
  }
  // Connected components of the direct links: every robot of a component reaches every other.
  component_.assign(static_cast<std::size_t>(n), -1);
  for (int s = 0; s < n; ++s) {
    if (component_[static_cast<std::size_t>(s)] >= 0) continue;
    component_[static_cast<std::size_t>(s)] = s;
    stack_.assign(1, s);
    while (!stack_.empty()) {
      const int a = stack_.back();
      stack_.pop_back();
      for (int b = 0; b < n; ++b)
        if (direct_[pair(a, b)] && component_[static_cast<std::size_t>(b)] < 0) {
          component_[static_cast<std::size_t>(b)] = s;
          stack_.push_back(b);
        }
    }
  }
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      contact_[pair(a, b)] = a != b && component_[static_cast<std::size_t>(a)] == component_[static_cast<std::size_t>(b)];
}

void TeamKnowledge::deliver(int robot, int iteration, bool lower) {
  std::vector<Message>& inbox = inbox_[static_cast<std::size_t>(robot)];
  BeliefMap& map = maps_[static_cast<std::size_t>(robot)];
  std::size_t kept = 0;
  for (std::size_t m = 0; m < inbox.size(); ++m) {
    Message& msg = inbox[m];
    if (msg.due > iteration || (msg.from < robot) != lower) {
      if (kept != m) std::swap(inbox[kept], msg);
      ++kept;
      continue;
    }
    for (const auto& [cell, k] : msg.cells)
      if (map.observe(cell, k)) recordCell(robot, cell, k, msg.from);
    HeardPose& pose = heard_[pair(robot, msg.from)];
    if (msg.beacon.sent_at > pose.sent_at) pose = msg.beacon;
    msg.cells.clear();
    spare_cells_.push_back(std::move(msg.cells));
  }
  inbox.resize(kept);
}

void TeamKnowledge::send(int from, int to, const RobotState& state, int iteration) {
  Message m;
  if (!spare_cells_.empty()) {
    m.cells = std::move(spare_cells_.back());
    spare_cells_.pop_back();
  }
  m.due = iteration + config_.latency;
  m.from = from;
  m.beacon = HeardPose{state.position, state.heading, iteration};
  const std::vector<LogEntry>& log = logs_[static_cast<std::size_t>(from)];
  std::size_t& cursor = cursors_[pair(from, to)];
  std::size_t next = cursor;
  const std::size_t limit = config_.bandwidth > 0 ? static_cast<std::size_t>(config_.bandwidth) : log.size();
  for (; next < log.size() && m.cells.size() < limit; ++next)
    if (log[next].via != to) m.cells.emplace_back(log[next].cell, log[next].knowledge);
  ++counters_.messages_sent;
  counters_.cells_sent += m.cells.size();
  if (config_.loss > 0.0 && uniform() < config_.loss) {
    ++counters_.messages_lost;  // offered again next time
    m.cells.clear();
    spare_cells_.push_back(std::move(m.cells));
    return;
  }
  cursor = next;
  inbox_[static_cast<std::size_t>(to)].push_back(std::move(m));
}

void TeamKnowledge::exchange(const TruthMap& truth, BlockingView truth_blocking,
                             std::span<const RobotState> robots, double sensor_range, int iteration,
                             SensorScratch& scratch) {
  assert(static_cast<int>(robots.size()) == robotCount());
  const int n = robotCount();
  now_ = iteration;
  computeLinks(truth, truth_blocking, robots);
  for (int r = 0; r < n; ++r) {
    deliver(r, iteration, true);
    const std::size_t before = maps_[static_cast<std::size_t>(r)].changedCells().size();
    sense(truth, truth_blocking, robots[static_cast<std::size_t>(r)].position, sensor_range,
          maps_[static_cast<std::size_t>(r)], scratch);
    logChanges(r, before, r);
    for (int to = 0; to < n; ++to)
      if (contact_[pair(r, to)]) send(r, to, robots[static_cast<std::size_t>(r)], iteration);
  }
  for (int r = 0; r < n; ++r) deliver(r, iteration, false);
}

bool TeamKnowledge::sameKnowledge(int a, int b) const {
  const BeliefMap& ma = maps_[static_cast<std::size_t>(a)];
  const BeliefMap& mb = maps_[static_cast<std::size_t>(b)];
  if (ma.revision() != mb.revision() || hashes_[static_cast<std::size_t>(a)] != hashes_[static_cast<std::size_t>(b)])
    return false;
  // Exact, not only by hash: the planner reads the knowledge and the frontier list's order.
  const Grid<Knowledge>& ka = ma.knowledge();
  const Grid<Knowledge>& kb = mb.knowledge();
  return std::memcmp(ka.data(), kb.data(), static_cast<std::size_t>(ka.size()) * sizeof(Knowledge)) == 0 &&
         ma.frontierCells() == mb.frontierCells();
}

void TeamKnowledge::decide(std::span<const RobotState> robots, std::span<const std::uint8_t> due,
                           Strategy& strategy, std::span<Decision> decisions) {
  const int n = robotCount();
  assert(static_cast<int>(robots.size()) == n && static_cast<int>(due.size()) == n &&
         static_cast<int>(decisions.size()) == n);
  std::fill(computed_.begin(), computed_.end(), 0);
  planner_rounds_ = 0;
  for (int r = 0; r < n; ++r) {
    const auto ru = static_cast<std::size_t>(r);
    if (!due[ru]) continue;
    std::vector<int>& ids = view_ids_[ru];
    std::vector<Vec2>& positions = view_positions_[ru];
    std::vector<double>& headings = view_headings_[ru];
    ids.clear();
    positions.clear();
    headings.clear();
    std::size_t self = 0;
    for (int o = 0; o < n; ++o) {
      const HeardPose own{robots[static_cast<std::size_t>(o)].position, robots[static_cast<std::size_t>(o)].heading, 0};
      const HeardPose& p = o == r ? own : heard_[pair(r, o)];
      if (p.sent_at < 0) continue;
      if (o != r && now_ - p.sent_at > forget_after_) continue;  // may be far from there by now
      if (o == r) self = ids.size();
      ids.push_back(o);
      positions.push_back(p.position);
      headings.push_back(p.heading);
    }
    int source = r;
    for (int g = 0; g < r; ++g) {
      const auto gu = static_cast<std::size_t>(g);
      if (computed_[gu] && sameBits(view_ids_[gu], ids) && sameBits(view_positions_[gu], positions) &&
          sameBits(view_headings_[gu], headings) && sameKnowledge(g, r)) {
        source = g;
        break;
      }
    }
    if (source == r) {
      TeamPlanner& planner = planners_[ru];
      planner.computeFields(maps_[ru], positions, headings, strategy, true);
      view_decisions_[ru].assign(ids.size(), Decision{});
      planner.decide(strategy, view_decisions_[ru], nullptr, ids);
      // The planner has taken the changes into its masks; the next round starts a new list.
      maps_[ru].clearChanges();
      computed_[ru] = 1;
      ++planner_rounds_;
    }
    planned_by_[ru] = source;
    decisions[ru] = view_decisions_[static_cast<std::size_t>(source)][self];
  }
}

std::size_t TeamKnowledge::memoryBytes() const {
  std::size_t bytes = capacityBytes(maps_) + capacityBytes(logs_) + capacityBytes(hashes_) +
                      capacityBytes(cursors_) + capacityBytes(heard_) + capacityBytes(direct_) +
                      capacityBytes(contact_) + capacityBytes(inbox_) + capacityBytes(spare_cells_) +
                      found_by_.capacityBytes() + capacityBytes(found_) + capacityBytes(planners_) +
                      capacityBytes(planned_by_) + capacityBytes(computed_) +
                      capacityBytes(component_) + capacityBytes(stack_);
  for (const BeliefMap& m : maps_) bytes += m.memoryBytes();
  for (const auto& log : logs_) bytes += capacityBytes(log);
  for (const auto& inbox : inbox_) {
    bytes += capacityBytes(inbox);
    for (const Message& m : inbox) bytes += capacityBytes(m.cells);
  }
  for (const auto& cells : spare_cells_) bytes += capacityBytes(cells);
  for (const TeamPlanner& p : planners_) bytes += p.memoryBytes();
  for (std::size_t r = 0; r < maps_.size(); ++r)
    bytes += capacityBytes(view_ids_[r]) + capacityBytes(view_positions_[r]) +
             capacityBytes(view_headings_[r]) + capacityBytes(view_decisions_[r]);
  return bytes;
}

std::size_t TeamKnowledge::estimateMemoryBytes(const GridGeometry& geometry, int robots,
                                               const CommConfig& config,
                                               std::size_t cells_per_message, DistanceMode mode) {
  const auto n = static_cast<std::size_t>(geometry.cellCount());
  const auto team = static_cast<std::size_t>(std::max(robots, 1));
  // Lists grown by push_back hold up to twice their size.
  const auto grown = [](std::size_t size) { return size == 0 ? std::size_t{0} : std::bit_ceil(size); };
  std::size_t per_message = std::min(n, cells_per_message);
  if (config.bandwidth > 0) per_message = std::min(per_message, static_cast<std::size_t>(config.bandwidth));
  const std::size_t messages = (team - 1) * (static_cast<std::size_t>(std::max(config.latency, 0)) + 1);
  const std::size_t per_robot =
      BeliefMap::estimateMemoryBytes(geometry, n) + grown(n) * sizeof(LogEntry) +
      messages * (sizeof(Message) + grown(per_message) * sizeof(std::pair<std::int32_t, Knowledge>)) +
      sizeof(BeliefMap) + sizeof(TeamPlanner) + TeamPlanner::estimateMemoryBytes(geometry, robots, mode) +
      team * (sizeof(std::size_t) + sizeof(HeardPose) + 2) +
      2 * team * (sizeof(int) + sizeof(Vec2) + sizeof(double) + sizeof(Decision));
  return n + team * per_robot;
}

}  // namespace dc
