// The C++20 side of the adapter: translates plain numbers to dc::Controller calls and back. No
// decisions are made here; everything is the controller's.
#include "explore_adapter.hpp"

#include <cassert>
#include <sstream>

#include "discoverage/control/controller.hpp"
#include "discoverage/control/look_ahead.hpp"
#include "discoverage/explore/registry.hpp"

namespace dc_ros {

struct ExploreAdapter::Impl {
  explicit Impl(dc::Controller c) : controller(std::move(c)) {}
  /// Engine commands to the adapter's, with the look-ahead goals pulled into known free space.
  void convert(std::span<const dc::RobotCommand> from, std::vector<Command>& commands) const;
  dc::Controller controller;
  std::vector<dc::Pose> poses;
  std::vector<dc::Vec2> goals;
  std::vector<dc::Vec2> blacklist;
  double blacklist_radius = 0.5;
};

const char* modeName(Mode mode) {
  switch (mode) {
    case Mode::Explore:
      return "explore";
    case Mode::Cover:
      return "cover";
    case Mode::Idle:
      return "idle";
  }
  return "idle";
}

ExploreAdapter::ExploreAdapter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ExploreAdapter::~ExploreAdapter() = default;

std::unique_ptr<ExploreAdapter> ExploreAdapter::make(const AdapterConfig& a, std::string& error) {
  dc::ControllerConfig c;
  c.strategy = a.strategy;
  c.strategy_parameters = a.strategy_parameters;
  c.sensor_range = a.sensor_range;
  c.speed = a.speed;
  c.robot_radius = a.robot_radius;
  c.distance_mode = a.any_angle ? dc::DistanceMode::AnyAngle : dc::DistanceMode::Octile;
  c.dynamics = a.unicycle ? dc::DynamicsKind::Unicycle : dc::DynamicsKind::Integrator;
  c.unicycle.turn_rate = a.turn_rate;
  c.unicycle.heading_tolerance = a.heading_tolerance;
  c.unicycle.gain = a.gain;
  c.thresholds = {a.free_max, a.occupied_min};
  c.min_frontier_size = a.min_frontier_size;
  if (!(a.blacklist_radius > 0.0)) {
    error = "configuration: blacklist_radius must be > 0 m";
    return nullptr;
  }
  dc::Result<dc::Controller> made = dc::Controller::make(c);
  if (!made) {
    error = made.error().where + ": " + made.error().message;
    return nullptr;
  }
  auto impl = std::make_unique<Impl>(std::move(made).value());
  impl->blacklist_radius = a.blacklist_radius;
  return std::unique_ptr<ExploreAdapter>(new ExploreAdapter(std::move(impl)));
}

bool ExploreAdapter::setMap(const GridInfo& info, const std::int8_t* cells, std::size_t count,
                            std::string& error) {
  const dc::GridGeometry g{.width = info.width,
                           .height = info.height,
                           .resolution = info.resolution,
                           .origin = {info.origin_x, info.origin_y}};
  dc::Status s = impl_->controller.setMap({g, std::span<const std::int8_t>(cells, count)});
  if (!s) error = s.error().where + ": " + s.error().message;
  return static_cast<bool>(s);
}

bool ExploreAdapter::updateMap(int x0, int y0, int width, int height, const std::int8_t* cells,
                               std::size_t count, std::string& error) {
  dc::Status s = impl_->controller.updateMap(
      {x0, y0, width, height, std::span<const std::int8_t>(cells, count)});
  if (!s) error = s.error().where + ": " + s.error().message;
  return static_cast<bool>(s);
}

bool ExploreAdapter::hasMap() const {
  return impl_->controller.hasMap();
}

GridInfo ExploreAdapter::grid() const {
  const dc::GridGeometry& g = impl_->controller.belief().geometry();
  return {g.width, g.height, g.resolution, g.origin.x, g.origin.y};
}

bool ExploreAdapter::decide(const std::vector<Pose2D>& poses, std::vector<Command>& commands,
                            std::string& error) {
  impl_->poses.clear();
  for (const Pose2D& p : poses) impl_->poses.push_back({{p.x, p.y}, p.yaw});
  auto decided = impl_->controller.decide(impl_->poses);
  if (!decided) {
    error = decided.error().where + ": " + decided.error().message;
    return false;
  }
  impl_->convert(decided.value(), commands);
  return true;
}

bool ExploreAdapter::commandsToward(const std::vector<Pose2D>& poses,
                                    const std::vector<std::pair<double, double>>& goals,
                                    double arrive_tolerance, std::vector<Command>& commands,
                                    std::string& error) {
  impl_->poses.clear();
  for (const Pose2D& p : poses) impl_->poses.push_back({{p.x, p.y}, p.yaw});
  impl_->goals.clear();
  for (const auto& [x, y] : goals) impl_->goals.push_back({x, y});
  auto made = impl_->controller.commandsToward(impl_->poses, impl_->goals, arrive_tolerance);
  if (!made) {
    error = made.error().where + ": " + made.error().message;
    return false;
  }
  impl_->convert(made.value(), commands);
  return true;
}

void ExploreAdapter::Impl::convert(std::span<const dc::RobotCommand> from,
                                   std::vector<Command>& commands) const {
  commands.clear();
  for (const dc::RobotCommand& rc : from) {
    Command c;
    c.mode = rc.decision.mode == dc::RobotMode::Explore ? Mode::Explore
             : rc.decision.mode == dc::RobotMode::Cover ? Mode::Cover
                                                        : Mode::Idle;
    c.heading = rc.decision.heading;
    c.goal_distance = rc.decision.goal_distance;
    c.goal_x = rc.goal.x;
    c.goal_y = rc.goal.y;
    const dc::Vec2 clear = dc::clearLookAhead(controller.planner().blocking(),
                                              controller.belief().geometry(),
                                              poses[commands.size()].position, rc.goal);
    c.clear_goal_x = clear.x;
    c.clear_goal_y = clear.y;
    c.step = rc.step;
    c.turning = rc.unicycle.turning;
    c.forward = rc.unicycle.forward;
    c.turn = rc.unicycle.turn;
    commands.push_back(c);
  }
}

bool ExploreAdapter::explorationComplete() const {
  return impl_->controller.explorationComplete();
}

std::vector<std::pair<double, double>> ExploreAdapter::frontierCells(int robot) const {
  std::vector<std::pair<double, double>> out;
  const dc::FrontierPartition& part = impl_->controller.planner().frontierPartition();
  if (robot < 0 || part.offsets.size() < 2 ||
      static_cast<std::size_t>(robot) + 1 >= part.offsets.size())
    return out;
  const dc::GridGeometry& g = impl_->controller.belief().geometry();
  for (int cell : part.of(robot)) {
    const dc::Vec2 c = g.cellCentre(cell);
    out.emplace_back(c.x, c.y);
  }
  return out;
}

std::vector<std::int32_t> ExploreAdapter::owners() const {
  const dc::Grid<std::int16_t>& owner = impl_->controller.planner().field().owner;
  std::vector<std::int32_t> out;
  if (!hasMap()) return out;
  const dc::GridGeometry& g = impl_->controller.belief().geometry();
  out.assign(static_cast<std::size_t>(g.cellCount()), -1);
  // Before the first decide() the field has no cells yet.
  if (owner.width() != g.width || owner.height() != g.height) return out;
  for (int i = 0; i < g.cellCount(); ++i) out[static_cast<std::size_t>(i)] = owner[i];
  return out;
}

bool ExploreAdapter::addToBlacklist(double x, double y) {
  impl_->blacklist.push_back({x, y});
  if (impl_->controller.setBlacklist(impl_->blacklist, impl_->blacklist_radius)) return true;
  impl_->blacklist.pop_back();  // a non-finite point: the controller kept the old blacklist
  return false;
}

void ExploreAdapter::clearBlacklist() {
  impl_->blacklist.clear();
  // The radius was checked by make() and an empty list has no bad centre.
  [[maybe_unused]] const dc::Status s =
      impl_->controller.setBlacklist(impl_->blacklist, impl_->blacklist_radius);
  assert(s);
}

std::vector<std::pair<double, double>> ExploreAdapter::blacklist() const {
  std::vector<std::pair<double, double>> out;
  for (const dc::Vec2& p : impl_->blacklist) out.emplace_back(p.x, p.y);
  return out;
}

std::string ExploreAdapter::describeStrategy() const {
  std::ostringstream s;
  s << impl_->controller.config().strategy << " (";
  bool first = true;
  for (const auto& [name, value] : impl_->controller.config().strategy_parameters) {
    s << (first ? "" : ", ") << name << " = " << value;
    first = false;
  }
  s << ")";
  return s.str();
}

std::string ExploreAdapter::strategyNames() {
  std::string out;
  for (const dc::StrategyInfo& info : dc::strategies()) {
    if (!out.empty()) out += ", ";
    out += info.name;
  }
  return out;
}

}  // namespace dc_ros
