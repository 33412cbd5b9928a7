// The parts of the extension hvg._hvg, each adding its classes and functions to the module.
#pragma once

#include <pybind11/pybind11.h>

namespace hvg::python {

/// hvg.Grid and hvg.Frame (grid.cpp).
void bindGrid(pybind11::module_& m);
/// Searches, post-processors, validate and plan_many (planning.cpp).
void bindPlanning(pybind11::module_& m);

}  // namespace hvg::python
