// Maps from Python: load (ROS YAML, PGM, PNG, text), build from NumPy arrays, save.

#include "maps.hpp"

#include <pybind11/stl.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "common.hpp"
#include "discoverage/io/errors.hpp"
#include "discoverage/io/map_loader.hpp"
#include "discoverage/io/map_writer.hpp"
#include "discoverage/io/pgm.hpp"
#include "discoverage/io/png.hpp"
#include "discoverage/io/ros_map.hpp"

namespace dcpy {
namespace {

std::string lowerExtension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

// A bare image is read as map_server would read it with this metadata (trinary thresholds).
dc::io::RosMapMetadata imageMetadata(double resolution, std::pair<double, double> origin,
                                     dc::io::RosMapMode mode) {
  dc::io::RosMapMetadata meta;
  meta.resolution = resolution;
  meta.origin = {origin.first, origin.second};
  meta.mode = mode;
  return meta;
}

void checkResolution(double resolution) {
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw py::value_error("resolution must be a finite number of metres > 0, got " +
                          std::to_string(resolution));
}

Map fromArray(const py::array& array, double resolution, std::pair<double, double> origin,
              const std::string& convention) {
  checkResolution(resolution);
  if (array.ndim() != 2)
    throw py::value_error("expected a 2-D array (rows, columns), row 0 at the bottom");
  const int h = static_cast<int>(array.shape(0));
  const int w = static_cast<int>(array.shape(1));
  if (w <= 0 || h <= 0) throw py::value_error("the map array is empty");
  Map out;
  if (convention == "ros") {
    // nav_msgs/OccupancyGrid values: -1 unknown, 0..100 percent, classified as map_server's raw
    // mode does (image rows run from the top, so the rows are flipped).
    const auto cells =
        py::array_t<std::int8_t, py::array::c_style | py::array::forcecast>::ensure(array);
    if (!cells) throw py::value_error("expected an int8 array in the ROS convention (-1, 0..100)");
    auto r = cells.unchecked<2>();
    dc::io::Image8 image{w, h, 1, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h)};
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const int v = r(y, x);
        if (v < -1 || v > 100)
          throw py::value_error("cell [" + std::to_string(y) + ", " + std::to_string(x) + "] is " +
                                std::to_string(v) +
                                ", expected -1 (unknown) or 0..100 (percent occupied)");
        image.pixels[static_cast<std::size_t>(h - 1 - y) * w + x] =
            static_cast<std::uint8_t>(v < 0 ? 255 : v);
      }
    out.map = dc::io::rosImageToTruthMap(
        image, imageMetadata(resolution, origin, dc::io::RosMapMode::Raw));
  } else if (convention == "cells") {
    const auto cells =
        py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(array);
    if (!cells)
      throw py::value_error(
          "expected an integer array of cell states (0 free, 1 obstacle, 2 void)");
    auto r = cells.unchecked<2>();
    out.map.geometry = dc::GridGeometry{w, h, resolution, {origin.first, origin.second}};
    out.map.cells = dc::Grid<dc::Truth>(w, h, dc::Truth::Free);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const int v = r(y, x);
        if (v > 2)
          throw py::value_error("cell [" + std::to_string(y) + ", " + std::to_string(x) + "] is " +
                                std::to_string(v) +
                                ", expected 0 (free), 1 (obstacle) or 2 (void)");
        out.map.cells.at(x, y) = static_cast<dc::Truth>(v);
      }
  } else {
    throw py::value_error("convention must be 'ros' or 'cells', got '" + convention + "'");
  }
  return out;
}

}  // namespace

Map loadAnyMap(const std::filesystem::path& path, std::optional<double> resolution,
               std::pair<double, double> origin) {
  const std::string ext = lowerExtension(path);
  Map out;
  out.path = path;
  if (ext == ".pgm" || ext == ".png") {
    if (!resolution) throw py::value_error("a bare image needs resolution= (metres per pixel)");
    checkResolution(*resolution);
    const dc::io::Image8 image =
        ext == ".pgm" ? dc::io::loadPgmFile(path) : dc::io::loadPngFile(path);
    out.map = dc::io::rosImageToTruthMap(
        image, imageMetadata(*resolution, origin, dc::io::RosMapMode::Trinary));
  } else {
    out.map = dc::io::loadMap(path);
  }
  return out;
}

void bindMaps(py::module_& m) {
  m.attr("FREE") = static_cast<int>(dc::Truth::Free);
  m.attr("OBSTACLE") = static_cast<int>(dc::Truth::Obstacle);
  m.attr("VOID") = static_cast<int>(dc::Truth::Void);
  m.attr("UNKNOWN") = static_cast<int>(dc::Knowledge::Unknown);
  m.attr("KNOWN_FREE") = static_cast<int>(dc::Knowledge::Free);
  m.attr("KNOWN_OBSTACLE") = static_cast<int>(dc::Knowledge::Obstacle);

  py::class_<Map>(m, "Map", R"doc(
A ground-truth map: cell states (FREE 0, OBSTACLE 1, VOID 2 = not part of the environment) on a
grid of `resolution` metres whose lower-left corner is `origin` [m]. Arrays are indexed [y, x]
with row 0 at the bottom (docs/conventions.md): plot with origin="lower".)doc")
      .def_static("from_array", &fromArray, py::arg("cells"), py::arg("resolution"),
                  py::arg("origin") = std::pair<double, double>{0.0, 0.0},
                  py::arg("convention") = "ros",
                  R"doc(from_array(cells, resolution, origin=(0, 0), convention="ros") -> Map

cells: 2-D array [y, x], row 0 at the bottom. convention "ros": int8 nav_msgs/OccupancyGrid
values, -1 unknown (void), 0..100 percent occupied, classified as ROS map_server does (> 65
obstacle, < 19.6 free, between void); "cells": 0 free, 1 obstacle, 2 void. resolution [m/cell],
origin [m] of the lower-left corner.)doc")
      .def_property_readonly(
          "width", [](const Map& map) { return map.map.geometry.width; }, "columns")
      .def_property_readonly(
          "height", [](const Map& map) { return map.map.geometry.height; }, "rows")
      .def_property_readonly(
          "resolution", [](const Map& map) { return map.map.geometry.resolution; }, "cell edge [m]")
      .def_property_readonly(
          "origin",
          [](const Map& map) {
            return std::pair<double, double>{map.map.geometry.origin.x, map.map.geometry.origin.y};
          },
          "world position (x, y) [m] of the lower-left corner of cell (0, 0)")
      .def_property_readonly(
          "path", [](const Map& map) { return map.path.string(); },
          "file it was loaded from ('' when built from an array)")
      .def_property_readonly(
          "free_cells", [](const Map& map) { return map.map.freeCellCount(); },
          "number of FREE cells")
      .def_property_readonly(
          "cells",
          [](py::object self) { return gridView(self.cast<const Map&>().map.cells, self); },
          "read-only uint8 view [y, x] of the cell states (valid while it exists)")
      .def(
          "save",
          [](const Map& map, const py::object& where) {
            const std::filesystem::path path = toPath(where);
            const std::string ext = lowerExtension(path);
            if (ext == ".yaml" || ext == ".yml")
              dc::io::saveRosMap(map.map, path);
            else if (ext == ".txt")
              dc::io::saveTextMap(map.map, path);
            else
              throw py::value_error(path.string() +
                                    ": expected a .yaml (map_server YAML + PGM) or .txt path");
          },
          py::arg("path"),
          "save(path): .yaml writes a map_server pair (YAML + PGM next to it), .txt a text map; "
          "atomic.")
      .def("__repr__", [](const Map& map) {
        return "<discoverage.Map " + std::to_string(map.map.geometry.width) + "x" +
               std::to_string(map.map.geometry.height) + " cells of " +
               py::repr(py::float_(map.map.geometry.resolution)).cast<std::string>() + " m>";
      });

  m.def(
      "load_map",
      [](const py::object& path, std::optional<double> resolution,
         std::pair<double, double> origin) { return loadAnyMap(toPath(path), resolution, origin); },
      py::arg("path"), py::arg("resolution") = py::none(),
      py::arg("origin") = std::pair<double, double>{0.0, 0.0},
      R"doc(load_map(path, resolution=None, origin=(0, 0)) -> Map

.yaml/.yml: ROS map_server map (PGM or PNG image); .txt: text map (docs/map-formats.md);
.pgm/.png: a bare image read with map_server's trinary thresholds, which needs resolution [m]
(origin [m] of its lower-left corner). FileNotFoundError / ValueError carry the CLI's message.)doc");
}

}  // namespace dcpy
