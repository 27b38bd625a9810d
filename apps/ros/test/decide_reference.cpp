// What dc::Controller decides for one map and one set of poses, read as text from stdin: the
// integration test (fake_world.py) compares the node's ~decisions with this, so the node is shown
// to pass maps and poses through unchanged. Input (whitespace separated):
//   sensor_range speed turn_rate heading_tolerance gain   [m, m/iteration, rad/iteration, rad, 1]
//   width height resolution origin_x origin_y              [cells, cells, m, m, m]
//   width*height cells (-1 or 0..100, row-major from the lower-left cell)
//   n, then n poses x y yaw                                [m, m, rad]
// Output: one line per robot "mode heading goal_distance goal_x goal_y forward turn" (unicycle,
// per iteration), 17 significant digits.
#include <cstdio>
#include <iostream>
#include <vector>

#include "discoverage/control/controller.hpp"

int main() {
  dc::ControllerConfig config;
  config.dynamics = dc::DynamicsKind::Unicycle;
  dc::GridGeometry g;
  if (!(std::cin >> config.sensor_range >> config.speed >> config.unicycle.turn_rate >>
        config.unicycle.heading_tolerance >> config.unicycle.gain >> g.width >> g.height >>
        g.resolution >> g.origin.x >> g.origin.y)) {
    std::cerr << "decide_reference: bad header\n";
    return 2;
  }
  std::vector<std::int8_t> cells(static_cast<std::size_t>(g.cellCount()));
  for (std::int8_t& c : cells) {
    int v = 0;
    if (!(std::cin >> v)) {
      std::cerr << "decide_reference: too few cells\n";
      return 2;
    }
    c = static_cast<std::int8_t>(v);
  }
  std::size_t n = 0;
  std::cin >> n;
  std::vector<dc::Pose> poses(n);
  for (dc::Pose& p : poses) std::cin >> p.position.x >> p.position.y >> p.heading;
  if (!std::cin) {
    std::cerr << "decide_reference: bad poses\n";
    return 2;
  }
  auto made = dc::Controller::make(config);
  if (!made) {
    std::cerr << made.error().message << '\n';
    return 1;
  }
  dc::Controller& c = made.value();
  if (dc::Status s = c.setMap({g, cells}); !s) {
    std::cerr << s.error().message << '\n';
    return 1;
  }
  auto decided = c.decide(poses);
  if (!decided) {
    std::cerr << decided.error().message << '\n';
    return 1;
  }
  for (const dc::RobotCommand& r : decided.value())
    std::printf("%d %.17g %.17g %.17g %.17g %.17g %.17g\n", static_cast<int>(r.decision.mode),
                r.decision.heading, r.decision.goal_distance, r.goal.x, r.goal.y,
                r.unicycle.turning ? 0.0 : r.unicycle.forward,
                r.unicycle.turning ? r.unicycle.turn : 0.0);
  return 0;
}
