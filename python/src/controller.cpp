// The robot-in-the-loop controller from Python: ROS occupancy grids and poses in, commands out.

#include "discoverage/control/controller.hpp"

#include <pybind11/stl.h>

#include <memory>

#include "common.hpp"
#include "discoverage/io/errors.hpp"
#include "discoverage/sim/config.hpp"

namespace dcpy {
namespace {

struct PyController {
  std::unique_ptr<dc::Controller> controller;
};

[[noreturn]] void fail(const dc::Error& e) {
  throw py::value_error(e.where + ": " + e.message);
}

py::array_t<std::int8_t, py::array::c_style | py::array::forcecast> grid(const py::array& cells) {
  auto out = py::array_t<std::int8_t, py::array::c_style | py::array::forcecast>::ensure(cells);
  if (!out || out.ndim() != 2)
    throw py::value_error("expected a 2-D int8 array [y, x] (row 0 at the bottom)");
  return out;
}

PyController make(const py::object& scenario, const py::kwargs& options) {
  dc::io::Scenario s = baseScenario(scenario, true);
  applyRunOptions(s, options);
  auto made = dc::Controller::make(dc::controllerConfig(s.config));
  if (!made) throw dc::io::InputError(made.error().where, made.error().message);
  return PyController{std::make_unique<dc::Controller>(std::move(made).value())};
}

py::dict commands(std::span<const dc::RobotCommand> c) {
  const auto n = static_cast<py::ssize_t>(c.size());
  py::array_t<double> heading(n), goal_distance(n), goal({n, py::ssize_t{2}}), step(n), forward(n),
      turn(n);
  py::array_t<bool> turning(n);
  py::list mode;
  auto g = goal.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const dc::RobotCommand& r = c[static_cast<std::size_t>(i)];
    mode.append(std::string(dc::toString(r.decision.mode)));
    heading.mutable_at(i) = r.decision.heading;
    goal_distance.mutable_at(i) = r.decision.goal_distance;
    g(i, 0) = r.goal.x;
    g(i, 1) = r.goal.y;
    step.mutable_at(i) = r.step;
    turning.mutable_at(i) = r.unicycle.turning;
    forward.mutable_at(i) = r.unicycle.forward;
    turn.mutable_at(i) = r.unicycle.turn;
  }
  py::dict d;
  d["mode"] = mode;
  d["heading"] = heading;
  d["goal_distance"] = goal_distance;
  d["goal"] = goal;
  d["step"] = step;
  d["turning"] = turning;
  d["forward"] = forward;
  d["turn"] = turn;
  return d;
}

}  // namespace

void bindController(py::module_& m) {
  py::class_<PyController>(m, "Controller", R"doc(
The robot-in-the-loop controller (include/discoverage/control/controller.hpp): feed it the team's
occupancy grid in the ROS convention and the robots' poses, get every robot's command. No ground
truth, no simulator; the same belief and poses give the simulation's decisions bit for bit.)doc")
      .def(py::init(&make), py::arg("scenario") = py::none(),
           R"doc(Controller(scenario=None, **options)

Decides as a simulation of that scenario would (strategy and tunables, range [m], speed
[m/iteration], robot_radius [m], geodesic, dynamics, unicycle): the same keywords as Simulation;
without a scenario the defaults (DisCoverage, r = 2 m, v = 0.1 m/iteration).)doc")
      .def(
          "set_map",
          [](PyController& c, const py::array& cells, double resolution,
             std::pair<double, double> origin) {
            const auto g = grid(cells);
            const dc::GridGeometry geometry{static_cast<int>(g.shape(1)),
                                            static_cast<int>(g.shape(0)),
                                            resolution,
                                            {origin.first, origin.second}};
            const dc::Status s =
                c.controller->setMap({geometry, std::span<const std::int8_t>(
                                                    g.data(), static_cast<std::size_t>(g.size()))});
            if (!s) fail(s.error());
          },
          py::arg("cells"), py::arg("resolution"),
          py::arg("origin") = std::pair<double, double>{0.0, 0.0},
          "set_map(cells, resolution, origin=(0, 0)): the whole grid, int8 [y, x] row 0 at the "
          "bottom, -1 "
          "unknown, 0..100 percent occupied (nav_msgs/OccupancyGrid); resolution [m], origin [m] "
          "of the "
          "lower-left corner. ValueError leaves the controller unchanged.")
      .def(
          "update_map",
          [](PyController& c, int x0, int y0, const py::array& cells) {
            const auto g = grid(cells);
            const dc::Status s = c.controller->updateMap(
                {x0, y0, static_cast<int>(g.shape(1)), static_cast<int>(g.shape(0)),
                 std::span<const std::int8_t>(g.data(), static_cast<std::size_t>(g.size()))});
            if (!s) fail(s.error());
          },
          py::arg("x0"), py::arg("y0"), py::arg("cells"),
          "update_map(x0, y0, cells): overwrites the window whose lower-left cell is (x0, y0) "
          "(map_msgs/OccupancyGridUpdate).")
      .def(
          "decide",
          [](PyController& c, const py::array& poses) {
            const auto p =
                py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(poses);
            if (!p || p.ndim() != 2 || (p.shape(1) != 2 && p.shape(1) != 3))
              throw py::value_error(
                  "expected poses as an (n, 3) array of x [m], y [m], heading [rad] (or (n, 2))");
            std::vector<dc::Pose> list;
            auto r = p.unchecked<2>();
            for (py::ssize_t i = 0; i < p.shape(0); ++i)
              list.push_back({{r(i, 0), r(i, 1)}, p.shape(1) == 3 ? r(i, 2) : 0.0});
            dc::Result<std::span<const dc::RobotCommand>> out = [&] {
              const py::gil_scoped_release release;
              return c.controller->decide(list);
            }();
            if (!out) fail(out.error());
            return commands(out.value());
          },
          py::arg("poses"),
          "decide(poses) -> dict: poses (n, 3) x, y [m], heading [rad] (for integrator robots the "
          "previous "
          "commanded heading). Returns mode, heading [rad], goal_distance [m], goal (n, 2) [m], "
          "step [m] "
          "(integrator), turning, forward [m/iteration], turn [rad/iteration] (unicycle).")
      .def_property_readonly(
          "exploration_complete",
          [](const PyController& c) { return c.controller->explorationComplete(); },
          "True when the last decide() found no reachable frontier for any robot")
      .def_property_readonly(
          "has_map", [](const PyController& c) { return c.controller->hasMap(); },
          "whether set_map ran")
      .def_property_readonly(
          "belief",
          [](const py::object& self) {
            // A copy: a SLAM rebuild replaces the controller's belief storage.
            return gridView(self.cast<const PyController&>().controller->belief().knowledge(), self)
                .attr("copy")();
          },
          "uint8 copy [y, x] of the belief built from the map (UNKNOWN 0, KNOWN_FREE 1, "
          "KNOWN_OBSTACLE 2)");
}

}  // namespace dcpy
