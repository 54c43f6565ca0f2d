// flapsim.Case and flapsim.load_case(path, overrides).
#include <pybind11/stl/filesystem.h>

#include "python/src/bindings.hpp"
#include "python/src/overrides.hpp"

namespace flapsim::python {

Case load_case(const py::object& case_or_path, const py::dict& overrides) {
  if (py::isinstance<Case>(case_or_path)) {
    const Case& base = case_or_path.cast<const Case&>();
    if (overrides.empty()) return base;
    py::dict all = base.overrides.attr("copy")();
    all.attr("update")(overrides);
    return load_case(py::cast(base.spec.file), all);
  }
  const auto file = case_or_path.cast<std::filesystem::path>();
  return {flapsim::load_case(file, case_overrides(overrides, file.string())), overrides.attr("copy")()};
}

void add_case(py::module_& m) {
  py::class_<Case>(m, "Case", "A case file read and validated, with the overrides it was read with")
      .def_property_readonly("name", [](const Case& c) { return c.spec.name; })
      .def_property_readonly("file", [](const Case& c) { return c.spec.file.string(); })
      .def_property_readonly("overrides", [](const Case& c) { return c.overrides.attr("copy")(); })
      .def_property_readonly("speed", [](const Case& c) { return c.spec.flow.speed; }, "U, m/s")
      .def_property_readonly("density", [](const Case& c) { return c.spec.flow.density; }, "rho, kg/m^3")
      .def_property_readonly(
          "frequency_hz",
          [](const Case& c) -> py::object {
            return c.spec.motion.periodic() ? py::cast(c.spec.motion.frequency_hz) : py::none();
          },
          "f of the motion, Hz; None for a fixed wing")
      .def_property_readonly("dt", [](const Case& c) { return c.spec.time.dt; }, "s")
      .def_property_readonly("steps", [](const Case& c) { return c.spec.time.steps; })
      .def_property_readonly("wings", [](const Case& c) { return c.spec.wing.wings(); }, "1, or 2 for a mirror pair")
      .def_property_readonly("lattice", [](const Case& c) { return py::make_tuple(c.spec.lattice.n_chord, c.spec.lattice.n_span); },
                             "(chordwise, spanwise) panels per wing")
      .def("__repr__", [](const Case& c) {
        return "<flapsim.Case '" + c.spec.name + "' from " + c.spec.file.string() + ", " +
               std::to_string(c.spec.time.steps) + " steps>";
      });
  m.def("load_case", &load_case, py::arg("case_or_path"), py::arg("overrides") = py::dict(),
        "Reads and validates a case file; overrides = {\"flow.speed\": 4.0, ...} set dotted case keys over the "
        "file's, checked by the same rules. Given a Case, reads its file again with its overrides and these.");
}

}  // namespace flapsim::python
