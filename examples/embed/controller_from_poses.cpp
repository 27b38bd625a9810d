// The robot-in-the-loop Controller without any simulator: a hand-built occupancy grid in the ROS
// convention (nav_msgs/OccupancyGrid: int8, row-major from cell (0, 0) at the lower left, -1
// unknown, 0..100 percent occupied) and hand-typed poses go in, one command per robot comes out.
// Then a SLAM-style map update arrives and the team decides again. Links discoverage::control.
#include <cstdint>
#include <iostream>
#include <numbers>
#include <span>
#include <vector>

#include "discoverage/control/controller.hpp"

template <class R>
bool ok(const R& r, const char* what) {  // r: a dc::Status or a dc::Result<T>
  if (!r) std::cerr << what << " (" << r.error().where << "): " << r.error().message << '\n';
  return static_cast<bool>(r);
}

// Integrator robots travel `step` along the heading; unicycle robots turn in place or drive.
void print(const char* title, const dc::Controller& controller,
           std::span<const dc::RobotCommand> commands) {
  std::cout << title << '\n';
  for (const dc::RobotCommand& c : commands) {
    std::cout << "  " << dc::toString(c.decision.mode) << " heading " << c.decision.heading
              << " rad, goal (" << c.goal.x << ", " << c.goal.y << ") m, ";
    if (controller.config().dynamics == dc::DynamicsKind::Integrator)
      std::cout << "step " << c.step << " m\n";
    else if (c.unicycle.turning)
      std::cout << "turn " << c.unicycle.turn << " rad\n";
    else
      std::cout << "forward " << c.unicycle.forward << " m\n";
  }
}

int main() {
  // 3 m x 1.2 m at 0.1 m cells. Known so far: the walls and free floor of the left metre.
  const dc::GridGeometry geometry{.width = 30, .height = 12, .resolution = 0.1, .origin = {0, 0}};
  std::vector<std::int8_t> map(geometry.cellCount(), -1);
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 10; ++x) map[geometry.index({x, y})] = (x == 0 || y % 11 == 0) ? 100 : 0;

  dc::ControllerConfig config;  // DisCoverage, integrator robots, map_server thresholds
  config.sensor_range = 0.5;    // [m] the range the strategy assumes the robots sense
  config.speed = 0.05;          // [m/iteration]
  auto made = dc::Controller::make(config);
  if (!ok(made, "Controller::make") || !ok(made.value().setMap({geometry, map}), "setMap"))
    return 1;
  dc::Controller& controller = made.value();

  // Poses in the map frame [m, rad], e.g. from a tracker or localisation.
  std::vector<dc::Pose> poses = {{{0.35, 0.55}, 0.0}, {{0.55, 0.25}, 0.0}};
  auto first = controller.decide(poses);
  if (!ok(first, "decide")) return 1;
  print("first decision:", controller, first.value());
  for (std::size_t i = 0; i < poses.size(); ++i) {  // integrator robots move `step` along heading
    const dc::RobotCommand& c = first.value()[i];
    poses[i] = {poses[i].position + c.step * dc::unitVector(c.decision.heading),
                c.decision.heading};
  }

  // SLAM saw the next metre: the window x 10..19 of all rows, a wall at x = 15 with a door.
  std::vector<std::int8_t> window;
  for (int y = 0; y < 12; ++y)
    for (int x = 10; x < 20; ++x)
      window.push_back((y % 11 == 0 || (x == 15 && (y < 5 || y > 7))) ? 100 : 0);
  if (!ok(controller.updateMap({10, 0, 10, 12, window}), "updateMap")) return 1;
  // Robot 1 is nearer to all of the new frontier: robot 0 has none left in its Voronoi cell and
  // falls back to coverage. (The span of `first` is not valid any more after this call.)
  auto second = controller.decide(poses);
  if (!ok(second, "decide")) return 1;
  print("after the map update:", controller, second.value());

  // Unicycle robots facing +y on the first map: the bang-bang rule turns them toward the heading.
  config.dynamics = dc::DynamicsKind::Unicycle;
  auto uni = dc::Controller::make(config);
  if (!ok(uni, "Controller::make") || !ok(uni.value().setMap({geometry, map}), "setMap")) return 1;
  for (dc::Pose& p : poses) p.heading = std::numbers::pi / 2;
  auto third = uni.value().decide(poses);
  if (!ok(third, "decide")) return 1;
  print("unicycle robots facing +y:", uni.value(), third.value());
  return controller.explorationComplete() ? 1 : 0;  // frontier is left: the team must explore
}
