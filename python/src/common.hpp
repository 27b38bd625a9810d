#pragma once
// Shared pieces of the Python binding: read-only NumPy views of grids, Python values as scenario
// text, and the entry points of each part of the module. Wiring only: every computation is the
// library's.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <type_traits>

#include "discoverage/core/grid.hpp"
#include "discoverage/explore/frontier_targets.hpp"
#include "discoverage/io/scenario.hpp"

namespace py = pybind11;

namespace dcpy {

template <class T, bool = std::is_enum_v<T>>
struct ValueOf {
  using type = T;
};
template <class T>
struct ValueOf<T, true> {
  using type = std::underlying_type_t<T>;
};

/// A read-only NumPy array of shape (height, width) over the storage of `grid` (index [y, x], row
/// 0 at the bottom), without copying. `owner` becomes the array's base, so the object that owns
/// the grid stays alive as long as the array does. Enum grids show as their underlying integers.
template <class T>
py::array gridView(const dc::Grid<T>& grid, py::handle owner) {
  using Value = typename ValueOf<T>::type;
  static_assert(sizeof(Value) == sizeof(T));
  const auto w = static_cast<py::ssize_t>(grid.width());
  const auto h = static_cast<py::ssize_t>(grid.height());
  const auto item = static_cast<py::ssize_t>(sizeof(Value));
  py::array_t<Value> view({h, w}, {w * item, item}, reinterpret_cast<const Value*>(grid.data()),
                          owner);
  view.attr("setflags")(py::arg("write") = false);
  return view;
}

/// A robot's frontier targets (dc::frontierTargets) as NumPy columns: cell indices, geodesic
/// distances [m], first-segment headings [rad] and transformed points T_p(q) [m] (shape (n, 2)).
struct TargetColumns {
  py::array_t<std::int64_t> cells;
  py::array_t<double> distances, headings, transformed;
};
TargetColumns targetColumns(std::span<const dc::FrontierTarget> targets);

/// A filesystem path from a str or os.PathLike.
std::filesystem::path toPath(const py::handle& value);
/// A Python value as YAML value text for io::setScenarioKey: bool -> true/false, int, float
/// (shortest round trip), str as is, list/tuple -> [a, b, ...]. TypeError otherwise.
std::string yamlText(const py::handle& value);
/// The directory of the bundled data (DISCOVERAGE_DATA_DIR, else the source tree's data/).
std::filesystem::path dataDirectory();
/// The memory budget [bytes] of a `memory_limit` keyword ("4G", "512M"; None: the CLI's default,
/// a share of physical memory); ValueError with the CLI's message for a bad size.
std::uint64_t memoryBudget(const py::handle& memory_limit);

/// Applies the keyword options of `discoverage run` (strategy, robots, start, range, speed,
/// robot_radius, dynamics, theta, sigma, geodesic, seed, max_iterations, stall_iterations,
/// coverage_iterations, params, set) to `scenario` in the CLI's order, through
/// io::setScenarioKey with the CLI's flag as the source, so errors read as the CLI's. A `map`
/// keyword must have been taken out by the caller. TypeError for an unknown keyword.
void applyRunOptions(dc::io::Scenario& scenario, const py::dict& options);
/// The scenario a Simulation or Controller starts from: `scenario` (None, a path or a Scenario),
/// else the bundled office when `map_given` is false, else an empty one.
dc::io::Scenario baseScenario(const py::object& scenario, bool map_given);

void bindMaps(py::module_& m);
void bindScenario(py::module_& m);
void bindSimulation(py::module_& m);
void bindStrategies(py::module_& m);
void bindController(py::module_& m);
void bindBatch(py::module_& m);

}  // namespace dcpy
