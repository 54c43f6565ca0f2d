// `modes` (Fig. 3): the first four natural modes of the shipped moth model, as `flapsim modes` finds them.
#include "app/figure_scenes.hpp"
#include "core/case/input/wing_model_file.hpp"
#include "core/case/modes_job.hpp"
#include "core/scene/modes_figure.hpp"

namespace flapsim::app {

scene::Scene modes_figure(const FigureOptions&) {
  ModesJob job;
  job.modes = 4;
  const StructureOptions options = modes_job_options(job);
  const FeModel model = assemble_fe_model(load_wing_model(options.model), options);
  return scene::modes_figure_scene(model, modal_analysis(model, {.modes = options.modes}));
}

}  // namespace flapsim::app
