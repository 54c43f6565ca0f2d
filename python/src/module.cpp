// _flapsim: the solver's core for Python (docs/python.md). Errors keep their kind: a bad case or override
// is flapsim.InputError (a ValueError) with the case file's one-line message, a numerical failure
// flapsim.NumericalError (an ArithmeticError).
#include "core/common/errors.hpp"
#include "core/io/shipped_data.hpp"
#include "python/src/bindings.hpp"

PYBIND11_MODULE(_flapsim, m) {
  namespace py = pybind11;
  m.doc() = "flapsim's solver core: load and run cases, find the wing's natural modes";
  m.attr("__version__") = FLAPSIM_VERSION;
  py::register_exception<flapsim::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<flapsim::NumericalError>(m, "NumericalError", PyExc_ArithmeticError);
  m.def("data_dir", [] { return flapsim::data_root().string(); },
        "The directory of the shipped data (cases, moth, kinematics, demos) the module reads");
  flapsim::python::add_case(m);
  flapsim::python::add_run(m);
  flapsim::python::add_modes(m);
}
