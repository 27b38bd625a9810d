// Scenarios from Python: load, parse, set keys, save; and the keyword options of `discoverage run`.

#include <pybind11/stl.h>

#include <cmath>
#include <cstdlib>
#include <iterator>
#include <string_view>

#include "common.hpp"
#include "discoverage/io/errors.hpp"
#include "discoverage/io/memory_budget.hpp"
#include "discoverage/io/run_options.hpp"

namespace dcpy {
namespace {

std::string keywordList() {
  std::string out;
  for (const dc::io::RunOption& o : dc::io::runOptions())
    out += (out.empty() ? "" : ", ") + dc::io::keywordOf(o);
  return out + ", params, set";
}

}  // namespace

std::filesystem::path toPath(const py::handle& value) {
  return std::filesystem::path(
      py::str(py::module_::import("os").attr("fspath")(value)).cast<std::string>());
}

std::string yamlText(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::hasattr(value, "__index__"))
    return py::str(py::int_(py::reinterpret_borrow<py::object>(value)));
  if (py::isinstance<py::float_>(value) || py::hasattr(value, "__float__"))
    return py::repr(py::float_(py::reinterpret_borrow<py::object>(value)));  // shortest round trip
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value) ||
      py::hasattr(value, "tolist")) {
    const py::object items = py::hasattr(value, "tolist")
                                 ? value.attr("tolist")()
                                 : py::reinterpret_borrow<py::object>(value);
    std::string out = "[";
    for (const py::handle item : items) out += (out.size() > 1 ? ", " : "") + yamlText(item);
    return out + "]";
  }
  throw py::type_error("cannot use a value of type " +
                       py::str(py::type::of(value).attr("__name__")).cast<std::string>() +
                       " as a scenario value (expected bool, int, float, str or a list)");
}

std::filesystem::path dataDirectory() {
  if (const char* env = std::getenv("DISCOVERAGE_DATA_DIR")) return env;
  return DISCOVERAGE_DATA_DIR;
}

void applyRunOptions(dc::io::Scenario& scenario, const py::dict& options) {
  for (const auto& [name, value] : options) {
    const std::string n = py::str(name);
    bool known = n == "params" || n == "set";
    for (const dc::io::RunOption& o : dc::io::runOptions()) known = known || n == dc::io::keywordOf(o);
    if (!known) throw py::type_error("unknown option '" + n + "' (options: " + keywordList() + ")");
  }
  // The CLI's named options as keywords, applied in the CLI's order.
  for (const dc::io::RunOption& o : dc::io::runOptions()) {
    const std::string name = dc::io::keywordOf(o);
    if (!options.contains(name)) continue;
    const py::object value = options[name.c_str()];
    const bool start_text = o.flag == "--start" && py::isinstance<py::str>(value);
    const std::string text =
        start_text ? dc::io::startListYaml(value.cast<std::string>()) : yamlText(value);
    dc::io::setScenarioKey(scenario, o.key, text, o.flag);
  }
  if (options.contains("params"))
    for (const auto& [name, value] : options["params"].cast<py::dict>())
      dc::io::setScenarioKey(scenario, "strategy." + py::str(name).cast<std::string>(),
                             yamlText(value), "--param");
  if (options.contains("set"))
    for (const auto& [key, value] : options["set"].cast<py::dict>())
      dc::io::setScenarioKey(scenario, py::str(key).cast<std::string>(), yamlText(value), "--set",
                             std::filesystem::current_path());
}

std::uint64_t memoryBudget(const py::handle& memory_limit) {
  if (memory_limit.is_none()) return dc::io::defaultMemoryBudget();
  return dc::io::parseMemorySize(py::str(memory_limit).cast<std::string>(), "memory_limit");
}

dc::io::Scenario baseScenario(const py::object& scenario, bool map_given) {
  if (py::isinstance<dc::io::Scenario>(scenario)) return scenario.cast<dc::io::Scenario>();
  if (!scenario.is_none()) return dc::io::loadScenario(toPath(scenario));
  if (!map_given) return dc::io::loadScenario(dataDirectory() / "scenarios" / "office.yaml");
  return {};
}

void bindScenario(py::module_& m) {
  py::class_<dc::io::Scenario>(m, "Scenario", R"doc(
A run's configuration: map, robots, strategy and tunables, seed, limits (the scenario file format,
include/discoverage/io/scenario.hpp). Every key is set through the file reader, so values and error
messages are those of a scenario file or a `discoverage run` flag.)doc")
      .def(py::init([](const py::object& path, const py::object& map, const py::kwargs& options) {
             dc::io::Scenario s = baseScenario(path, !map.is_none());
             if (!map.is_none()) s.map_path = toPath(map);
             applyRunOptions(s, options);
             return s;
           }),
           py::arg("path") = py::none(), py::kw_only(), py::arg("map") = py::none(),
           R"doc(Scenario(path=None, *, map=None, **options)

Reads `path` (a scenario YAML or a run's summary.json); without path and map the bundled office
scenario. `map` replaces the map file. `options` are the options of `discoverage run` as keywords:
strategy, robots (count), start ("x,y;x,y" or [[x, y], [x, y, heading]] in m/rad), range [m],
speed [m/iteration], robot_radius [m], dynamics, theta [rad], sigma [m] or "auto", geodesic, seed,
max_iterations, stall_iterations, coverage_iterations, params={name: value} (strategy tunables)
and set={"robots.unicycle.turn_rate": 0.8} (any key). Raises ValueError with the CLI's message.)doc")
      .def(
          "set",
          [](dc::io::Scenario& s, const std::string& key, const py::object& value) {
            dc::io::setScenarioKey(s, key, yamlText(value), "--set",
                                   std::filesystem::current_path());
          },
          py::arg("key"), py::arg("value"),
          "set(key, value): sets one key by its dotted name (e.g. 'robots.range', 3.0) with the "
          "scenario file's checks; ValueError leaves the scenario unchanged.")
      .def(
          "save",
          [](const dc::io::Scenario& s, const py::object& path) {
            dc::io::saveScenario(toPath(path), s);
          },
          py::arg("path"),
          "save(path): writes the scenario as YAML (atomically; map path relative to the file).")
      .def(
          "to_yaml", [](const dc::io::Scenario& s) { return dc::io::formatScenario(s); },
          "to_yaml() -> str: every key as YAML; parse_scenario of it gives the same configuration.")
      .def_property(
          "map_path", [](const dc::io::Scenario& s) { return s.map_path.string(); },
          [](dc::io::Scenario& s, const py::object& p) { s.map_path = toPath(p); },
          "map file (str), resolved against the scenario's directory")
      .def_property_readonly(
          "strategy", [](const dc::io::Scenario& s) { return s.config.strategy; }, "strategy name")
      .def_property_readonly(
          "seed", [](const dc::io::Scenario& s) { return s.config.seed; }, "seed")
      .def_property_readonly(
          "robot_count", [](const dc::io::Scenario& s) { return s.config.robot_count; },
          "number of robots")
      .def_property_readonly(
          "sensor_range", [](const dc::io::Scenario& s) { return s.config.sensor_range; },
          "sensing radius r [m]")
      .def_property_readonly(
          "speed", [](const dc::io::Scenario& s) { return s.config.speed; },
          "speed v [m/iteration]")
      .def_property_readonly(
          "max_iterations", [](const dc::io::Scenario& s) { return s.config.max_iterations; },
          "iteration cap")
      .def("__repr__", [](const dc::io::Scenario& s) {
        return "<discoverage.Scenario map='" + s.map_path.string() +
               "' strategy=" + s.config.strategy +
               " robots=" + std::to_string(s.config.robot_count) + ">";
      });

  m.def(
      "load_scenario", [](const py::object& path) { return dc::io::loadScenario(toPath(path)); },
      py::arg("path"),
      "load_scenario(path) -> Scenario: reads a scenario YAML or a run's summary.json.");
  m.def(
      "parse_scenario",
      [](const std::string& text, const std::string& name, const py::object& base_dir) {
        return dc::io::parseScenario(
            text, name, base_dir.is_none() ? std::filesystem::current_path() : toPath(base_dir));
      },
      py::arg("text"), py::arg("name") = "<string>", py::arg("base_dir") = py::none(),
      "parse_scenario(text, name='<string>', base_dir=None) -> Scenario: parses scenario YAML; "
      "relative paths resolve against base_dir (default: the working directory).");
}

}  // namespace dcpy
