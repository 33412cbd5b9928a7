// The extension hvg._hvg: hvg's exceptions as Python ones, then the grid and planning parts.
// The public module is python/hvg/__init__.py (docs/python.md).
#include <pybind11/pybind11.h>

#include "convert.h"
#include "module.h"

namespace py = pybind11;

namespace {

// hvg::Error -> hvg.Error(ValueError); ParseError -> hvg.ParseError(hvg.Error) with .file and
// .line; the module's ArrayError -> hvg.ArrayError(hvg.Error).
void registerErrors(py::module_& m) {
  static py::exception<hvg::Error> error(m, "Error", PyExc_ValueError);
  static py::exception<hvg::ParseError> parseError(m, "ParseError", error.ptr());
  static py::exception<hvg::python::ArrayError> arrayError(m, "ArrayError", error.ptr());
  error.doc() = "An error hvg reports for bad input; the message says what and where.";
  parseError.doc() =
      "A file that could not be read or parsed; .file and .line (0: the whole "
      "file) say where.";
  arrayError.doc() = "A numpy argument of the wrong shape, type or values.";
  // By value: pybind11's translator type is void (*)(std::exception_ptr).
  py::register_exception_translator(
      [](std::exception_ptr p) {  // NOLINT(performance-unnecessary-value-param)
        try {
          if (p) std::rethrow_exception(p);
        } catch (const hvg::ParseError& e) {
          py::object type = py::reinterpret_borrow<py::object>(parseError.ptr());
          py::object instance = type(e.what());
          instance.attr("file") = e.file();
          instance.attr("line") = e.line();
          PyErr_SetObject(parseError.ptr(), instance.ptr());
        } catch (const hvg::python::ArrayError& e) {
          arrayError(e.what());
        } catch (const hvg::Error& e) {
          error(e.what());
        }
      });
}

}  // namespace

PYBIND11_MODULE(_hvg, m) {
  m.doc() = "hvg's C++ engine; use the package hvg (docs/python.md).";
  registerErrors(m);
  hvg::python::bindGrid(m);
  hvg::python::bindPlanning(m);
}
