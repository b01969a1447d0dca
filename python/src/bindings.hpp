#pragma once
/// The parts of geomech._core, one function per component.
#include <pybind11/pybind11.h>

namespace geo::python {

void bind_models(pybind11::module_& m);
void bind_elementtest(pybind11::module_& m);

}  // namespace geo::python
