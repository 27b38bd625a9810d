// The extension module discoverage._discoverage; the package discoverage re-exports it.

#include <pybind11/pybind11.h>

#include "common.hpp"
#include "discoverage/io/errors.hpp"

PYBIND11_MODULE(_discoverage, m) {
  m.doc() =
      "DisCoverage multi-robot exploration: maps, scenarios, simulations, the controller, "
      "strategies and batch sweeps (units: metres, radians, iterations).";
  // The messages are those `discoverage` prints after "discoverage: error: ".
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const dc::io::InputError& e) {
      if (e.message() == "file does not exist")
        PyErr_SetString(PyExc_FileNotFoundError, e.what());
      else
        PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const dc::io::OutputError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });
  dcpy::bindMaps(m);
  dcpy::bindScenario(m);
  dcpy::bindStrategies(m);
  dcpy::bindSimulation(m);
  dcpy::bindController(m);
  dcpy::bindBatch(m);
}
