// The pieces of the _flapsim extension module (python/flapsim/__init__.py is its face): each adds its
// functions and classes to the module.
#pragma once

#include <pybind11/pybind11.h>

#include "core/case/case_spec.hpp"
#include "core/case/input/case_overrides.hpp"

namespace flapsim::python {

namespace py = pybind11;

// A case as load_case() read it, with the overrides it was read with (to read it again with more).
struct Case {
  CaseSpec spec;
  py::dict overrides;
};

// load_case(path, overrides) or, for a Case and new overrides, its file read again with both.
Case load_case(const py::object& case_or_path, const py::dict& overrides);

void add_case(py::module_& m);   // Case, load_case
void add_run(py::module_& m);    // run, Result
void add_modes(py::module_& m);  // modes

}  // namespace flapsim::python
