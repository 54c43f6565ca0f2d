// `modes` (Fig. 3): the first four natural modes of the shipped moth model, as `flapsim modes` finds them.
#include "app/figure_scenes.hpp"
#include "core/model/wing_model.hpp"
#include "core/scene/modes_figure.hpp"
#include "core/structure/modes_job.hpp"

namespace flapsim::app {

scene::Scene modes_figure(const FigureOptions&) {
  ModesJob job;
  job.modes = 4;
  const StructureOptions options = modes_job_options(job);
  const FeModel model = assemble_fe_model(load_wing_model(options.model), options);
  return scene::modes_figure_scene(model, modal_analysis(model, {.modes = options.modes}));
}

}  // namespace flapsim::app
