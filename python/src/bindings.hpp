#pragma once
// The parts of the `ethoarena._core` extension module (python/src/module.cpp): one function per
// library, each adding its submodule. Errors: ethoarena::Error becomes ethoarena.Error (a
// ValueError subclass carrying the category), registered in module.cpp.
#include <pybind11/pybind11.h>

namespace ethoarena::python {

void bind_five(pybind11::module_& m);
void bind_friq(pybind11::module_& m);
void bind_sst(pybind11::module_& m);

}  // namespace ethoarena::python
