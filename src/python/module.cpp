/// navbed._core: the compiled half of the Python package `navbed` (python/navbed/ is the
/// other). Users import `navbed`, not this.

#include <pybind11/pybind11.h>

#include "python/common.hpp"

namespace navbed::python {

void Raise(const InputError& error, const char* kind) {
  py::list problems;
  for (const Problem& p : error.problems()) {
    problems.append(py::make_tuple(p.where.file, p.where.line, p.where.column, p.field, p.value,
                                   p.rule));
  }
  const py::object type = py::module_::import("navbed.errors").attr(kind);
  const py::object instance = type(error.what(), problems);
  PyErr_SetObject(type.ptr(), instance.ptr());
  throw py::error_already_set();
}

}  // namespace navbed::python

PYBIND11_MODULE(_core, m) {
  m.doc() = "navbed's compiled core; use the package `navbed`.";
  m.attr("__version__") = NAVBED_VERSION;
  navbed::python::BindScenario(m);
  navbed::python::BindEnv(m);
}
