// flapsim.modes(model_or_case, n): the wing structure's lowest natural modes, as `flapsim modes` finds them.
#include <optional>

#include <pybind11/numpy.h>

#include "core/case/modes_job.hpp"
#include "core/common/errors.hpp"
#include "python/src/bindings.hpp"
#include "python/src/numpy_arrays.hpp"

namespace flapsim::python {
namespace {

py::dict modes(const py::object& model_or_case, int n) {
  if (n < 1) throw InputError("n: expected a positive number of modes, got " + std::to_string(n));
  StructureOptions options;
  if (py::isinstance<Case>(model_or_case)) {
    options = case_structure_options(model_or_case.cast<const Case&>().spec);
  } else {
    ModesJob job;
    job.input = py::str(model_or_case);
    options = modes_job_options(job);
  }
  options.modes = n;
  std::optional<ModesResult> found;
  {
    py::gil_scoped_release release;
    found.emplace(find_modes(options));
  }
  const ModesResult& result = *found;
  const WingModel& wing = result.model.wing;
  const auto nodes = static_cast<py::ssize_t>(wing.nodes.size()), count = static_cast<py::ssize_t>(result.modes.size());
  std::vector<double> frequency, shapes, xy;
  py::list kind;
  std::vector<std::int64_t> ids;
  for (const Mode& mode : result.modes) {
    frequency.push_back(mode.frequency_hz);
    kind.append(mode.label());
    const NodalField q = result.model.dofs.scatter(mode.shape);  // (6 x n_nodes)
    for (py::ssize_t k = 0; k < nodes; ++k)
      for (int d = 0; d < kNodeDofs; ++d) shapes.push_back(q(d, k));
  }
  for (const auto& node : wing.nodes) {
    xy.insert(xy.end(), {node.xy.x(), node.xy.y()});
    ids.push_back(node.id);
  }
  py::dict d;
  d["frequency_hz"] = float_array(frequency, {count});
  d["kind"] = kind;
  d["node_id"] = py::array_t<std::int64_t>(nodes, ids.data());
  d["nodes"] = float_array(xy, {nodes, 2});
  d["shapes"] = float_array(shapes, {count, nodes, kNodeDofs});
  d["dofs"] = py::make_tuple("u", "v", "w", "theta_x", "theta_y", "theta_z");
  return d;
}

}  // namespace

void add_modes(py::module_& m) {
  m.def("modes", &modes, py::arg("model_or_case") = "moth", py::arg("n") = 4,
        "The n lowest natural modes of a wing structure: 'moth' (the shipped model), a model.toml, a case file "
        "or a Case (its [structure], else its moth wing). A dict: frequency_hz (n,), kind (labels), node_id and "
        "nodes (n_nodes, 2) at rest in wing axes, m, and shapes (n, n_nodes, 6), mass-normalised, per node the "
        "freedoms of dofs (u, v, w, theta_x, theta_y, theta_z) in wing axes");
}

}  // namespace flapsim::python
