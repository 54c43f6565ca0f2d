// A Python dict of dotted case keys to values ({"flow.speed": 4.0}) as the core's CaseOverrides
// (core/case/input/case_overrides.hpp): bool, int, float, str, and lists or dicts of them become the TOML
// values a case file would hold, and the case file's own rules then check them.
#pragma once

#include <pybind11/pybind11.h>

#include "core/case/input/case_overrides.hpp"

namespace flapsim::python {

namespace py = pybind11;

// Throws InputError "<file>: override <key>: ..." for a value no case file could hold (None, an object),
// TypeError for a key that is not a string.
CaseOverrides case_overrides(const py::dict& overrides, const std::string& file);

}  // namespace flapsim::python
