// ethoarena._core: FIVE, FRIQ and the in-process SST for Python (docs/python.md). The Python
// package `ethoarena` (python/ethoarena) wraps it with Gymnasium-style environments.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "ethoarena/common/error.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_core, m) {
  m.doc() = "ethoarena core libraries: five, friq, sst";
  // ethoarena::Error (bad input, I/O, ...) arrives as ethoarena.Error, a ValueError whose message
  // names the category and, for files, file:line:col.
  py::register_exception<ethoarena::Error>(m, "Error", PyExc_ValueError);
  auto five = m.def_submodule("five", "FIVE fuzzy rule interpolation");
  ethoarena::python::bind_five(five);
  auto friq = m.def_submodule("friq", "FRIQ-learning");
  ethoarena::python::bind_friq(friq);
  auto sst = m.def_submodule("sst", "Strange Situation Test, in process");
  ethoarena::python::bind_sst(sst);
}
