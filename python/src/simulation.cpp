// Simulation from Python: built as `discoverage run` builds it, stepped with the GIL released,
// its state as small NumPy copies and its grids as read-only views that keep it alive.

#include <pybind11/stl.h>

#include <chrono>
#include <memory>

#include "common.hpp"
#include "discoverage/explore/frontier_targets.hpp"
#include "discoverage/explore/registry.hpp"
#include "discoverage/io/errors.hpp"
#include "discoverage/io/map_loader.hpp"
#include "discoverage/io/memory_budget.hpp"
#include "discoverage/io/run_output.hpp"
#include "discoverage/sim/experiment.hpp"
#include "maps.hpp"

namespace dcpy {
namespace {

// run() gives Python a chance to handle signals (Ctrl-C) after this many steps.
constexpr int kStepsPerChunk = 64;

struct PySimulation {
  std::unique_ptr<dc::Simulation> sim;
  std::filesystem::path map_path;  // as summary.json records it
  double wall_time_s = 0.0;        // time spent in step(), as `discoverage run` measures its loop
};

PySimulation& simOf(const py::object& self) {
  return self.cast<PySimulation&>();
}

// The fields exist once a step (or currentView) computed them; before the first step they are
// computed for the starts, which the run recomputes anyway (no effect on it).
const dc::Simulation& withFields(PySimulation& s) {
  if (s.sim->field().distance.size() != s.sim->truth().geometry.cellCount()) s.sim->currentView();
  return *s.sim;
}

bool stepOnce(PySimulation& s) {
  const py::gil_scoped_release release;  // a Python strategy takes it back while it decides
  const auto t0 = std::chrono::steady_clock::now();
  const bool more = s.sim->step();
  s.wall_time_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return more;
}

PySimulation makeSim(const py::object& scenario, const py::object& map, const py::kwargs& given_options) {
  py::dict options;  // the run options; memory_limit is this constructor's own
  py::object memory_limit = py::none();
  for (const auto& [name, value] : given_options) {
    if (py::str(name).cast<std::string>() == "memory_limit")
      memory_limit = py::reinterpret_borrow<py::object>(value);
    else
      options[name] = value;
  }
  dc::io::Scenario s = baseScenario(scenario, !map.is_none());
  const Map* given = nullptr;
  if (py::isinstance<Map>(map)) {
    given = &map.cast<const Map&>();
    s.map_path = given->path;
  } else if (!map.is_none()) {
    s.map_path = toPath(map);
  }
  applyRunOptions(s, options);
  // From here on as apps/discoverage/run_command.cpp, with the same messages.
  if (!given && s.map_path.empty())
    throw dc::io::InputError(
        scenario.is_none() ? std::string("scenario") : std::string(py::str(scenario)),
        "no map given (add 'map:' to the scenario or pass --map)");
  const dc::SimConfig& c = s.config;
  if (const dc::Status st = dc::validateConfig(c); !st)
    throw dc::io::InputError("configuration", st.error().message);
  dc::Result<std::unique_ptr<dc::Strategy>> strategy =
      dc::makeStrategy(c.strategy, c.strategy_parameters);
  if (!strategy) throw dc::io::InputError("strategy", strategy.error().message);
  // Checked against the memory budget as `discoverage run --memory-limit` checks.
  const std::uint64_t budget = memoryBudget(memory_limit);
  dc::TruthMap truth;
  if (given) {
    dc::io::checkRunMemory(given->map.geometry, c, *strategy.value(), budget, 1, s.map_path.string(),
                           "memory_limit=", given->map.freeArea());
    truth = given->map;
  } else {
    truth = dc::io::loadMapWithinBudget(s.map_path, c, *strategy.value(), budget, "memory_limit=");
  }
  auto made = dc::makeSimulation(std::move(truth), c, std::move(strategy).value());
  if (!made) {
    const dc::Error& e = made.error();
    throw dc::io::InputError(e.where == "starts" ? s.map_path.string() : e.where, e.message);
  }
  return PySimulation{std::move(made).value(), s.map_path, 0.0};
}

py::array_t<double> points(std::size_t n) {
  return py::array_t<double>({static_cast<py::ssize_t>(n), py::ssize_t{2}});
}

py::list modeNames(auto&& range) {
  py::list out;
  for (const auto& x : range) out.append(std::string(dc::toString(x.mode)));
  return out;
}

py::dict robotsDict(const dc::Simulation& sim) {
  const auto robots = sim.robots();
  auto pos = points(robots.size());
  py::array_t<double> heading(static_cast<py::ssize_t>(robots.size())),
      path(static_cast<py::ssize_t>(robots.size()));
  auto p = pos.mutable_unchecked<2>();
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const auto k = static_cast<py::ssize_t>(i);
    p(k, 0) = robots[i].position.x;
    p(k, 1) = robots[i].position.y;
    heading.mutable_at(k) = robots[i].heading;
    path.mutable_at(k) = robots[i].path_length;
  }
  py::dict d;
  d["position"] = pos;
  d["heading"] = heading;
  d["path_length"] = path;
  d["mode"] = modeNames(robots);
  return d;
}

py::dict decisionsDict(const dc::Simulation& sim) {
  const auto decisions = sim.decisions();
  const auto from = sim.decisionPositions();
  const std::size_t n = decisions.size();
  auto position = points(n), goal = points(n);
  py::array_t<double> heading(static_cast<py::ssize_t>(n)), distance(static_cast<py::ssize_t>(n));
  auto p = position.mutable_unchecked<2>();
  auto g = goal.mutable_unchecked<2>();
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<py::ssize_t>(i);
    const dc::Vec2 at = i < from.size() ? from[i] : sim.robots()[i].position;
    const dc::Vec2 to = dc::goalPoint(at, decisions[i]);
    p(k, 0) = at.x;
    p(k, 1) = at.y;
    g(k, 0) = to.x;
    g(k, 1) = to.y;
    heading.mutable_at(k) = decisions[i].heading;
    distance.mutable_at(k) = decisions[i].goal_distance;
  }
  py::dict d;
  d["mode"] = modeNames(decisions);
  d["heading"] = heading;
  d["goal_distance"] = distance;
  d["position"] = position;
  d["goal"] = goal;
  return d;
}

template <class T, class F>
py::array_t<T> column(const std::vector<dc::IterationMetrics>& rows, F get) {
  py::array_t<T> out(static_cast<py::ssize_t>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i)
    out.mutable_at(static_cast<py::ssize_t>(i)) = static_cast<T>(get(rows[i]));
  return out;
}

py::dict metricsDict(const dc::Simulation& sim) {
  using M = dc::IterationMetrics;
  const auto& h = sim.history();
  py::dict d;  // the columns of metrics.csv
  d["iteration"] = column<std::int64_t>(h, [](const M& m) { return m.iteration; });
  d["explored_m2"] = column<double>(h, [](const M& m) { return m.explored_m2; });
  d["explored_fraction"] = column<double>(h, [](const M& m) { return m.explored_fraction; });
  d["optimum_m2"] = column<double>(h, [](const M& m) { return m.optimum_m2; });
  d["frontier_cells"] = column<std::int64_t>(h, [](const M& m) { return m.frontier_cells; });
  d["unemployed_robots"] = column<std::int64_t>(h, [](const M& m) { return m.unemployed_robots; });
  d["path_length_m"] = column<double>(h, [](const M& m) { return m.path_length_m; });
  return d;
}

py::dict trajectoryDict(const dc::Simulation& sim) {
  const auto& t = sim.trajectory();
  const auto n = static_cast<std::size_t>(sim.robotCount());
  const auto rows = static_cast<py::ssize_t>(t.size());
  py::array_t<std::int64_t> iteration(rows), robot(rows);
  py::array_t<double> x(rows), y(rows), heading(rows);
  py::list mode;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const auto k = static_cast<py::ssize_t>(i);
    iteration.mutable_at(k) = static_cast<std::int64_t>(i / n);
    robot.mutable_at(k) = static_cast<std::int64_t>(i % n);
    x.mutable_at(k) = t[i].position.x;
    y.mutable_at(k) = t[i].position.y;
    heading.mutable_at(k) = t[i].heading;
    mode.append(std::string(dc::toString(t[i].mode)));
  }
  py::dict d;  // the columns of trajectories.csv
  d["iteration"] = iteration;
  d["robot"] = robot;
  d["x"] = x;
  d["y"] = y;
  d["heading"] = heading;
  d["mode"] = mode;
  return d;
}

py::dict targetsDict(PySimulation& s, int robot) {
  const dc::Simulation& sim = withFields(s);
  if (robot < 0 || robot >= sim.robotCount())
    throw py::index_error("robot " + std::to_string(robot) + " of " +
                          std::to_string(sim.robotCount()));
  std::vector<dc::FrontierTarget> targets;
  const auto r = static_cast<std::size_t>(robot);
  dc::frontierTargets(sim.truth().geometry, sim.decisionPositions()[r], sim.field(),
                      sim.directions(), sim.frontierPartition().of(robot), targets);
  TargetColumns columns = targetColumns(targets);
  py::dict d;
  d["cell"] = std::move(columns.cells);
  d["distance"] = std::move(columns.distances);
  d["transformed"] = std::move(columns.transformed);
  d["heading"] = std::move(columns.headings);
  return d;
}

}  // namespace

TargetColumns targetColumns(std::span<const dc::FrontierTarget> targets) {
  const auto n = static_cast<py::ssize_t>(targets.size());
  TargetColumns c{py::array_t<std::int64_t>(n), py::array_t<double>(n), py::array_t<double>(n),
                  py::array_t<double>({n, py::ssize_t{2}})};
  auto tp = c.transformed.mutable_unchecked<2>();
  for (py::ssize_t k = 0; k < n; ++k) {
    const dc::FrontierTarget& t = targets[static_cast<std::size_t>(k)];
    c.cells.mutable_at(k) = t.cell;
    c.distances.mutable_at(k) = t.distance;
    c.headings.mutable_at(k) = t.heading;
    tp(k, 0) = t.transformed.x;
    tp(k, 1) = t.transformed.y;
  }
  return c;
}

namespace {

// A read-only view of one of the simulation's grids (see gridView); `fields`: a grid of the last
// step's fields, computed for the starts when no step has run yet.
template <class Get>
auto viewProperty(Get get, bool fields) {
  return [get, fields](const py::object& self) {
    PySimulation& s = simOf(self);
    const dc::Simulation& sim = fields ? withFields(s) : *s.sim;
    return gridView(get(sim), self);
  };
}

constexpr const char* kViewNote =
    " Read-only view [y, x] (row 0 at the bottom) of the simulation's own storage, no copy: it "
    "keeps the simulation alive while it exists and shows the new values after every step().";

}  // namespace

void bindSimulation(py::module_& m) {
  py::class_<PySimulation>(m, "Simulation", R"doc(
One exploration run, built and stepped exactly as `discoverage run` does (same scenario and seed,
same metrics.csv and trajectories.csv bit for bit). Not thread-safe: use it from one thread.

Array properties (truth, belief, frontier_mask, traversable, distance, owner, first_corner,
visible) are read-only NumPy views of the simulation's own grids without copying; each view holds
a reference to the simulation, so it stays valid (and the simulation alive) as long as the view
exists, even after `del sim`; its values change with every step(). Copy (np.array(view)) to keep a
snapshot. Dict properties (robots, decisions, metrics, trajectory) are fresh copies.)doc")
      .def(py::init(&makeSim), py::arg("scenario") = py::none(), py::kw_only(),
           py::arg("map") = py::none(),
           R"doc(Simulation(scenario=None, *, map=None, **options)

scenario: a Scenario, a scenario file (YAML or a run's summary.json) or None (the bundled office
when no map is given). map: a map file or a Map. options: the keywords of discoverage.Scenario
(the options of `discoverage run`: strategy, robots, start, range [m], speed [m/iteration],
robot_radius [m], dynamics, theta [rad], sigma [m]|"auto", geodesic, seed, max_iterations,
stall_iterations, coverage_iterations, params={...}, set={...}) and memory_limit ("4G", "512M",
...; default 75 % of physical memory, as `discoverage run --memory-limit`: a run estimated to need
more raises ValueError before anything large is allocated). Returns the run at iteration 0,
after every robot has sensed once. ValueError/FileNotFoundError carry the CLI's messages.)doc")
      .def(
          "step", [](const py::object& self) { return stepOnce(simOf(self)); },
          "step() -> bool: runs one iteration (GIL released); False once the run has ended.")
      .def(
          "run",
          [](const py::object& self, std::optional<long long> max_iterations,
             const py::object& callback) {
            PySimulation& s = simOf(self);
            long long done = 0;
            if (callback.is_none()) {
              // Chunks of steps without the GIL, with a look for Ctrl-C in between.
              bool more = true;
              while (more && (!max_iterations || done < *max_iterations)) {
                {
                  const py::gil_scoped_release release;
                  const auto t0 = std::chrono::steady_clock::now();
                  for (int k = 0; k < kStepsPerChunk && (!max_iterations || done < *max_iterations);
                       ++k) {
                    if (!(more = s.sim->step())) break;
                    ++done;
                  }
                  s.wall_time_s +=
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                }
                if (PyErr_CheckSignals() != 0) throw py::error_already_set();
              }
            } else {
              while ((!max_iterations || done < *max_iterations) && stepOnce(s)) {
                ++done;
                const py::object answer = callback(self);
                if (py::isinstance<py::bool_>(answer) && !answer.cast<bool>()) break;
              }
            }
            return std::string(dc::toString(s.sim->status()));
          },
          py::arg("max_iterations") = py::none(), py::arg("callback") = py::none(),
          R"doc(run(max_iterations=None, callback=None) -> str

Steps until the run ends, or at most max_iterations steps of this call (the scenario's
limits.max_iterations still ends the run). callback(sim) is called after every step that did not
end the run; returning False stops. Returns status.)doc")
      .def_property_readonly(
          "status",
          [](const py::object& self) {
            return std::string(dc::toString(simOf(self).sim->status()));
          },
          "'running', 'complete', 'max_iterations' or 'stalled'")
      .def_property_readonly(
          "iteration", [](const py::object& self) { return simOf(self).sim->iteration(); },
          "iterations run so far (0 after construction)")
      .def_property_readonly(
          "completed_at", [](const py::object& self) { return simOf(self).sim->completedAt(); },
          "iteration at which no reachable frontier was left, or -1")
      .def_property_readonly(
          "robot_count", [](const py::object& self) { return simOf(self).sim->robotCount(); },
          "number of robots")
      .def_property_readonly(
          "reachable_free_area",
          [](const py::object& self) { return simOf(self).sim->reachableFreeArea(); },
          "free area reachable from the starts by a point robot [m^2]")
      .def_property_readonly(
          "explorable_area",
          [](const py::object& self) { return simOf(self).sim->explorableArea(); },
          "area this team of its radius can explore [m^2]: what explored_fraction is of")
      .def_property_readonly(
          "iteration_cap", [](const py::object& self) { return simOf(self).sim->iterationCap(); },
          "the iteration cap in use: limits.max_iterations, or when that is 0 the automatic one "
          "(50 times the optimum bound's iterations for explorable_area, at least 20000)")
      .def_property_readonly(
          "wall_time_s", [](const py::object& self) { return simOf(self).wall_time_s; },
          "time spent stepping so far [s] (written to summary.json)")
      .def_property_readonly(
          "strategy",
          [](const py::object& self) { return std::string(simOf(self).sim->strategy().name()); },
          "name of the strategy deciding this run")
      .def_property_readonly(
          "parameters",
          [](const py::object& self) {
            py::dict d;
            for (const auto& [name, value] : dc::namedParameterValues(simOf(self).sim->strategy()))
              d[py::str(name)] = value;
            return d;
          },
          "the strategy's tunables {name: value} as this run uses them")
      .def_property_readonly(
          "scenario",
          [](const py::object& self) {
            const PySimulation& s = simOf(self);
            return dc::io::Scenario{s.map_path, s.sim->config(), std::nullopt};
          },
          "the resolved configuration of this run as a Scenario (its starts, strategy and "
          "tunables as summary.json records them); save() it to repeat the run")
      .def_property_readonly(
          "resolution",
          [](const py::object& self) { return simOf(self).sim->truth().geometry.resolution; },
          "cell edge [m]")
      .def_property_readonly(
          "origin",
          [](const py::object& self) {
            const dc::Vec2 o = simOf(self).sim->truth().geometry.origin;
            return std::pair<double, double>{o.x, o.y};
          },
          "world position (x, y) [m] of the lower-left corner of cell (0, 0)")
      .def_property_readonly(
          "shape",
          [](const py::object& self) {
            const dc::GridGeometry& g = simOf(self).sim->truth().geometry;
            return std::pair<int, int>{g.height, g.width};
          },
          "(rows, columns) of every grid")
      .def_property_readonly(
          "robots", [](const py::object& self) { return robotsDict(*simOf(self).sim); },
          "dict: position (n, 2) [m], heading (n,) [rad], path_length (n,) [m], mode (list of "
          "'explore'|'cover'|'idle'); state after the last move")
      .def_property_readonly(
          "decisions", [](const py::object& self) { return decisionsDict(*simOf(self).sim); },
          "dict of the last step's decisions: mode, heading [rad], goal_distance [m], position "
          "(n, 2) [m] where each robot decided, goal (n, 2) [m] its intermediate goal point")
      .def_property_readonly(
          "metrics", [](const py::object& self) { return metricsDict(*simOf(self).sim); },
          "dict of arrays, the columns of metrics.csv, one entry per iteration so far")
      .def_property_readonly(
          "trajectory", [](const py::object& self) { return trajectoryDict(*simOf(self).sim); },
          "dict of arrays, the columns of trajectories.csv (iteration, robot, x, y [m], heading "
          "[rad], mode)")
      .def(
          "frontier_targets",
          [](const py::object& self, int robot) { return targetsDict(simOf(self), robot); },
          py::arg("robot"),
          "frontier_targets(robot) -> dict: the reachable frontier cells of the robot's geodesic "
          "Voronoi cell at "
          "the last step (its own cell left out): cell (index y*width+x), distance (geodesic [m]), "
          "transformed "
          "(n, 2) the star-transformed points T_p(q) [m], heading (first path segment [rad], NaN "
          "if none). Copies.")
      .def(
          "write_outputs",
          [](const py::object& self, const py::object& dir, std::optional<double> wall_time_s) {
            PySimulation& s = simOf(self);
            dc::io::writeRunOutputs(toPath(dir), *s.sim,
                                    {s.map_path, wall_time_s.value_or(s.wall_time_s)});
          },
          py::arg("dir"), py::arg("wall_time_s") = py::none(),
          "write_outputs(dir, wall_time_s=None): writes metrics.csv, trajectories.csv and "
          "summary.json as "
          "`discoverage run` does (wall time: the time spent stepping unless given).")
      .def_property_readonly(
          "truth",
          viewProperty(
              [](const dc::Simulation& s) -> auto& { return s.truth().cells; }, false),
          (std::string("uint8 ground truth (FREE 0, OBSTACLE 1, VOID 2).") + kViewNote).c_str())
      .def_property_readonly(
          "belief",
          viewProperty(
              [](const dc::Simulation& s) -> auto& { return s.belief().knowledge(); }, false),
          (std::string("uint8 shared belief (UNKNOWN 0, KNOWN_FREE 1, KNOWN_OBSTACLE 2).") +
           kViewNote)
              .c_str())
      .def_property_readonly(
          "frontier_mask",
          viewProperty(
              [](const dc::Simulation& s) -> auto& { return s.belief().frontierMask(); }, false),
          (std::string("uint8, 1 on the belief's frontier cells.") + kViewNote).c_str())
      .def_property_readonly(
          "traversable",
          viewProperty(
              [](const dc::Simulation& s) -> auto& { return s.belief().traversable(); }, false),
          (std::string("uint8, 1 where a robot centre may be (known free, not inflated).") +
           kViewNote)
              .c_str())
      .def_property_readonly(
          "distance",
          viewProperty(
              [](const dc::Simulation& s) -> auto& { return s.field().distance; }, true),
          (std::string("float32 geodesic distance [m] from the nearest robot, inf where unreached "
                       "(the last step's field, which may be bounded, see field_complete).") +
           kViewNote)
              .c_str())
      .def_property_readonly(
          "owner",
          viewProperty(
              [](const dc::Simulation& s) -> auto& { return s.field().owner; }, true),
          (std::string("int16 geodesic Voronoi owner (robot index), -1 where unreached.") +
           kViewNote)
              .c_str())
      .def_property_readonly(
          "first_corner",
          viewProperty(
              [](const dc::Simulation& s) -> auto& { return s.directions().first_corner; }, true),
          (std::string("int32 cell index of the first corner of each cell's geodesic path from its "
                       "owner (first-segment direction = toward its centre), -1 where unreached.") +
           kViewNote)
              .c_str())
      .def_property_readonly(
          "visible",
          viewProperty(
              [](const dc::Simulation& s) -> auto& { return s.directions().visible; }, true),
          (std::string("uint8, 1 where the cell is visible from its owner.") + kViewNote).c_str())
      .def_property_readonly(
          "field_complete",
          [](const py::object& self) { return withFields(simOf(self)).field().complete; },
          "False when the last step computed the geodesic field only as far as the strategy needed")
      .def("__repr__", [](const py::object& self) {
        const dc::Simulation& sim = *simOf(self).sim;
        return "<discoverage.Simulation " + std::string(sim.strategy().name()) +
               " robots=" + std::to_string(sim.robotCount()) +
               " iteration=" + std::to_string(sim.iteration()) + " " +
               std::string(dc::toString(sim.status())) + ">";
      });
}

}  // namespace dcpy
