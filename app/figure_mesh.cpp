// `mesh` (Fig. 2): the shipped moth model, or the model a case names, and a lattice of the requested
// panels (the case's by default) on its planform.
#include "app/figure_scenes.hpp"
#include "core/case/input/wing_model_file.hpp"
#include "core/common/errors.hpp"
#include "core/geometry/lattice.hpp"
#include "core/io/shipped_data.hpp"
#include "core/model/mass_properties.hpp"
#include "core/scene/mesh_figure.hpp"

namespace flapsim::app {

std::filesystem::path case_wing_model(const CaseSpec& spec) {
  return spec.structure ? spec.structure->model_or_moth() : spec.wing.model;
}

std::string mesh_unavailable(const FigureSource& source) {
  if (source.spec && case_wing_model(*source.spec).empty())
    return "the case names no wing model (a [structure] section, or [wing] planform = \"moth\")";
  return "";
}

scene::Scene mesh_figure(const FigureOptions& options) {
  const auto& spec = options.source.spec;
  const WingModel model = load_wing_model(spec ? case_wing_model(*spec) : asset_path("moth/model.toml"));
  if (!model.planform)  // a bare structure: no surface to put a lattice on
    throw InputError(model.source.string(), 0, "outline: missing; the mesh figure draws a lattice on the model's outline");
  const Lattice lattice = make_lattice(*model.planform, options.lattice);
  return scene::mesh_figure_scene(model, lattice, mass_properties(model).mass);
}

}  // namespace flapsim::app
