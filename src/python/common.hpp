#pragma once
/// What the binding files share: navbed's InputError raised as the Python package's own
/// exceptions (navbed.errors: InputError, a ValueError, and ScenarioError for scenarios),
/// each carrying its problems as (file, line, column, field, value, rule) tuples.

#include <pybind11/pybind11.h>

#include <utility>

#include "core/error.hpp"

namespace navbed::python {

namespace py = pybind11;

/// Raises `error` as navbed.errors.<kind> ("InputError" or "ScenarioError").
[[noreturn]] void Raise(const InputError& error, const char* kind);

/// Calls f(), turning an InputError into navbed.errors.<kind>.
template <typename F>
auto Guarded(const char* kind, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const InputError& error) {
    Raise(error, kind);
  }
}

void BindScenario(py::module_& m);
void BindEnv(py::module_& m);

}  // namespace navbed::python
