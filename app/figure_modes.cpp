// `modes` (Fig. 3): the first four natural modes of the shipped moth model, or of the structure a case
// names ([structure], else its moth [wing] model), as `flapsim modes` finds them.
#include "app/figure_scenes.hpp"
#include "core/case/modes_job.hpp"
#include "core/scene/modes_figure.hpp"

namespace flapsim::app {

std::string modes_unavailable(const FigureSource& source) { return mesh_unavailable(source); }

scene::Scene modes_figure(const FigureOptions& figure) {
  const auto& spec = figure.source.spec;
  StructureOptions options = spec ? spec->structure.value_or(StructureOptions{}) : modes_job_options(ModesJob{});
  if (spec) options.model = case_wing_model(*spec);
  options.modes = 4;
  const ModesResult result = find_modes(options);
  return scene::modes_figure_scene(result.model, result.modes);
}

}  // namespace flapsim::app
