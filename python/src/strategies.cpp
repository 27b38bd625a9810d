// The strategy registry from Python: list it, and register a Python callable or class as a
// strategy that runs inside the C++ loop (Simulation, Controller, batch sweeps).

#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <optional>

#include "common.hpp"
#include "discoverage/explore/coverage_fallback.hpp"
#include "discoverage/explore/frontier_targets.hpp"
#include "discoverage/explore/registry.hpp"

namespace dcpy {
namespace {

/// What a Python strategy sees of one robot in one iteration (copies, valid after the call).
struct RobotView {
  int robot = 0;
  int robot_count = 0;
  py::object position, cells, distances, transformed, headings, parameters, origin;
  double heading = 0.0, speed = 0.0, sensor_range = 0.0, resolution = 0.0;
  int width = 0, height = 0;
};

py::dict parameterDict(std::span<const dc::ParameterSpec> specs,
                       const dc::ParameterValues& values) {
  py::dict d;
  for (std::size_t i = 0; i < specs.size(); ++i) d[py::str(std::string(specs[i].name))] = values[i];
  return d;
}

class PythonStrategy final : public dc::Strategy {
 public:
  PythonStrategy(std::string_view name, std::span<const dc::ParameterSpec> specs,
                 dc::ParameterValues values, dc::FieldDemand demand, py::object decider)
      : name_(name),
        specs_(specs),
        values_(std::move(values)),
        demand_(demand),
        decider_(std::move(decider)) {}
  ~PythonStrategy() override {
    const py::gil_scoped_acquire gil;  // batch workers destroy their strategies without the GIL
    decider_ = py::object();
    parameters_ = py::object();
  }
  std::string_view name() const override { return name_; }
  std::span<const dc::ParameterSpec> parameters() const override { return specs_; }
  dc::ParameterValues parameterValues() const override { return values_; }
  dc::FieldDemand fieldDemand(const dc::GridGeometry&, int) const override { return demand_; }

  void decide(const dc::TeamView& view, std::span<dc::Decision> decisions) override {
    const int n = view.robotCount();
    needs_coverage_.assign(static_cast<std::size_t>(n), 0);
    {
      const py::gil_scoped_acquire gil;  // stepping released it
      if (!parameters_) parameters_ = parameterDict(specs_, values_);
      for (int i = 0; i < n; ++i) {
        dc::frontierTargets(view, i, targets_);
        const py::object answer = decider_(makeView(view, i));
        if (!apply(view, i, answer, decisions[static_cast<std::size_t>(i)]))
          needs_coverage_[static_cast<std::size_t>(i)] = 1;
      }
    }
    dc::coverageDecisions(view, needs_coverage_, 0.5 * view.speed, decisions, coverage_);
  }

 private:
  RobotView makeView(const dc::TeamView& view, int i) const {
    TargetColumns columns = targetColumns(targets_);
    const dc::Vec2 p = view.positions[static_cast<std::size_t>(i)];
    RobotView v;
    v.robot = i;
    v.robot_count = view.robotCount();
    v.position = py::make_tuple(p.x, p.y);
    v.cells = std::move(columns.cells);
    v.distances = std::move(columns.distances);
    v.transformed = std::move(columns.transformed);
    v.headings = std::move(columns.headings);
    v.parameters = parameters_;
    v.origin = py::make_tuple(view.geometry.origin.x, view.geometry.origin.y);
    v.heading = view.headings[static_cast<std::size_t>(i)];
    v.speed = view.speed;
    v.sensor_range = view.sensor_range;
    v.resolution = view.geometry.resolution;
    v.width = view.geometry.width;
    v.height = view.geometry.height;
    return v;
  }

  // False: the robot falls back to coverage.
  bool apply(const dc::TeamView& view, int i, const py::object& answer, dc::Decision& out) const {
    if (answer.is_none()) return false;
    if (py::hasattr(answer, "__index__") && !py::isinstance<py::bool_>(answer)) {
      const long long q = answer.cast<long long>();
      if (q < 0 || q >= view.geometry.cellCount() || view.field.owner[static_cast<int>(q)] < 0)
        throw py::value_error(name_ + ": goal cell " + std::to_string(q) + " of robot " +
                              std::to_string(i) + " is not a cell the geodesic field reached");
      return dc::steerToward(view, i, static_cast<int>(q), out);
    }
    double heading = 0.0, goal_distance = view.sensor_range;
    if (py::isinstance<py::tuple>(answer) || py::isinstance<py::list>(answer)) {
      const py::sequence pair = answer;
      if (pair.size() != 2)
        throw py::value_error(name_ + ": expected (heading, goal_distance), got " +
                              std::string(py::repr(answer)));
      heading = pair[0].cast<double>();
      goal_distance = pair[1].cast<double>();
    } else {
      heading = answer.cast<double>();
    }
    if (!std::isfinite(heading) || !std::isfinite(goal_distance) || goal_distance < 0.0)
      throw py::value_error(name_ + ": robot " + std::to_string(i) + " got heading " +
                            std::to_string(heading) + " and goal distance " +
                            std::to_string(goal_distance) + " (finite, distance >= 0)");
    out = {dc::RobotMode::Explore, heading, goal_distance};
    return true;
  }

  std::string name_;
  std::span<const dc::ParameterSpec> specs_;  // the registry's, valid for ever
  dc::ParameterValues values_;
  dc::FieldDemand demand_;
  py::object decider_;
  mutable py::object parameters_;
  std::vector<dc::FrontierTarget> targets_;
  std::vector<std::uint8_t> needs_coverage_;
  dc::CoverageScratch coverage_;
};

dc::ParameterDeclaration declaration(const py::handle& item) {
  if (py::isinstance<py::dict>(item)) {
    const py::dict d = py::reinterpret_borrow<py::dict>(item);
    auto get = [&](const char* key, py::object fallback) {
      return d.contains(key) ? d[key] : fallback;
    };
    return {get("name", py::str("")).cast<std::string>(),
            get("default", py::float_(0.0)).cast<double>(),
            get("min", py::float_(0.0)).cast<double>(),
            get("max", py::float_(0.0)).cast<double>(),
            get("unit", py::str("-")).cast<std::string>(),
            get("doc", py::str("")).cast<std::string>()};
  }
  const py::sequence s = py::reinterpret_borrow<py::sequence>(item);
  if (s.size() < 4 || s.size() > 6)
    throw py::value_error(
        "a parameter is (name, default, min, max[, unit[, doc]]) or a dict, got " +
        std::string(py::repr(item)));
  return {s[0].cast<std::string>(),
          s[1].cast<double>(),
          s[2].cast<double>(),
          s[3].cast<double>(),
          s.size() > 4 ? s[4].cast<std::string>() : std::string("-"),
          s.size() > 5 ? s[5].cast<std::string>() : std::string()};
}

void registerPython(const std::string& name, const py::object& strategy,
                    const std::string& citation, const py::iterable& parameters,
                    std::optional<std::pair<double, double>> field_demand) {
  if (!PyCallable_Check(strategy.ptr()))
    throw py::type_error("strategy must be a callable or a class");
  dc::StrategyRegistration r;
  r.name = name;
  r.citation = citation.empty() ? "Python strategy" : citation;
  for (const py::handle item : parameters) r.parameters.push_back(declaration(item));
  const dc::FieldDemand demand =
      field_demand ? dc::FieldDemand{field_demand->first, field_demand->second} : dc::FieldDemand{};
  // The registry keeps its entries until the program ends, after the interpreter is gone, so the
  // Python object it refers to must never be released by a C++ destructor: it is kept for ever.
  auto* target = new py::object(strategy);
  const bool is_class = py::isinstance<py::type>(strategy);
  r.factory = [name, target, is_class,
               demand](const dc::ParameterValues& values) -> std::unique_ptr<dc::Strategy> {
    const py::gil_scoped_acquire gil;  // batch workers build strategies without the GIL
    const std::span<const dc::ParameterSpec> specs = dc::findStrategy(name)->parameters;
    py::object decider = *target;
    if (is_class) {
      py::dict kwargs = parameterDict(specs, values);
      const py::object instance = (*target)(**kwargs);
      decider = py::hasattr(instance, "decide") ? instance.attr("decide") : instance;
    }
    return std::make_unique<PythonStrategy>(name, specs, values, demand, std::move(decider));
  };
  if (const dc::Status s = dc::registerStrategy(std::move(r)); !s) {
    delete target;
    throw py::value_error("strategy: " + s.error().message);
  }
}

}  // namespace

void bindStrategies(py::module_& m) {
  py::class_<RobotView>(m, "RobotView", R"doc(
What a Python strategy is given for one robot in one iteration (all copies): `cells` (int64 cell
indices y*width+x of the reachable frontier cells of the robot's geodesic Voronoi cell, its own cell
left out, sorted), `distances` (geodesic [m]), `transformed` ((n, 2) star-transformed points
T_p(q) [m]), `headings` (first path segment toward each cell [rad], NaN if none), `position`
(x, y) [m], `heading` (previous commanded heading [rad]), `speed` [m/iteration], `sensor_range`
[m], `robot`, `robot_count`, `parameters` {name: value}, grid `width`, `height`, `resolution`
[m], `origin` (x, y) [m].)doc")
      .def_readonly("robot", &RobotView::robot, "index of this robot in the team")
      .def_readonly("robot_count", &RobotView::robot_count, "team size")
      .def_readonly("position", &RobotView::position, "(x, y) [m] where the robot decides")
      .def_readonly("cells", &RobotView::cells,
                    "int64 cell indices y*width+x of its reachable frontier cells (own cell left "
                    "out), sorted")
      .def_readonly("distances", &RobotView::distances,
                    "float64 geodesic distances d_g(p, q) [m] of `cells`")
      .def_readonly("transformed", &RobotView::transformed,
                    "(n, 2) star-transformed points T_p(q) [m] of `cells`")
      .def_readonly("headings", &RobotView::headings,
                    "first path segment toward each of `cells` [rad], NaN if none")
      .def_readonly("parameters", &RobotView::parameters, "the strategy's tunables {name: value}")
      .def_readonly("origin", &RobotView::origin,
                    "(x, y) [m] of the lower-left corner of cell (0, 0)")
      .def_readonly("heading", &RobotView::heading, "previous commanded heading [rad]")
      .def_readonly("speed", &RobotView::speed, "v [m/iteration]")
      .def_readonly("sensor_range", &RobotView::sensor_range, "r [m]")
      .def_readonly("resolution", &RobotView::resolution, "cell edge [m]")
      .def_readonly("width", &RobotView::width, "grid columns")
      .def_readonly("height", &RobotView::height, "grid rows");

  m.def(
      "strategies",
      [] {
        py::list out;
        for (const dc::StrategyInfo& s : dc::strategies()) {
          py::list params;
          for (const dc::ParameterSpec& p : s.parameters) {
            py::dict d;
            d["name"] = std::string(p.name);
            d["default"] = p.default_value;
            d["min"] = p.min_value;
            d["max"] = p.max_value;
            d["unit"] = std::string(p.unit);
            d["doc"] = std::string(p.doc);
            params.append(d);
          }
          py::dict d;
          d["name"] = std::string(s.name);
          d["citation"] = std::string(s.citation);
          d["parameters"] = params;
          out.append(d);
        }
        return out;
      },
      "strategies() -> list of dict: every registered strategy (name, citation, parameters: list "
      "of "
      "{name, default, min, max, unit, doc}), built-in ones first, as `discoverage strategies` "
      "lists them.");
  m.def("register_strategy", &registerPython, py::arg("name"), py::arg("strategy"), py::kw_only(),
        py::arg("citation") = "", py::arg("parameters") = py::list(),
        py::arg("field_demand") = py::none(),
        R"doc(register_strategy(name, strategy, *, citation="", parameters=(), field_demand=None)

Adds a strategy written in Python to the registry; from then on `name` works wherever a built-in
strategy does (Simulation(strategy=name), Scenario, Controller, batch sweeps).

strategy: a callable f(robot: RobotView), or a class, instantiated once per run with the
parameters as keywords, whose instances are callable or have decide(robot). It returns, per robot
and iteration: a heading [rad] (float; goal distance = sensor_range), (heading, goal_distance
[m]), a goal cell index (int; steered along its geodesic path exactly as MinDist steers), or None
(the built-in geodesic Voronoi coverage fallback). parameters: (name, default, min, max[, unit[,
doc]]) tuples or dicts; values arrive range-checked. field_demand: (factor, margin [m]) to let the
geodesic search stop early (see Strategy::fieldDemand); None = the complete field. It is called
with the GIL held; exceptions propagate out of step() (the simulation is then unusable).
ValueError for a taken or malformed name or a bad parameter spec.)doc");
}

}  // namespace dcpy
