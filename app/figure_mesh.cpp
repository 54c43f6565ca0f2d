// `mesh` (Fig. 2): the shipped moth model and a lattice of the requested panels on its planform.
#include "app/figure_scenes.hpp"
#include "core/case/input/wing_model_file.hpp"
#include "core/geometry/lattice.hpp"
#include "core/io/shipped_data.hpp"
#include "core/model/mass_properties.hpp"
#include "core/scene/mesh_figure.hpp"

namespace flapsim::app {

scene::Scene mesh_figure(const FigureOptions& options) {
  const WingModel model = load_wing_model(asset_path("moth/model.toml"));
  const Lattice lattice = make_lattice(*model.planform, {options.lattice_chordwise, options.lattice_spanwise});
  return scene::mesh_figure_scene(model, lattice, mass_properties(model).mass);
}

}  // namespace flapsim::app
