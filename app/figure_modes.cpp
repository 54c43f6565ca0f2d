// `modes` (Fig. 3): the first four natural modes of the shipped moth model, as `flapsim modes` finds them.
#include "app/figure_scenes.hpp"
#include "core/case/modes_job.hpp"
#include "core/scene/modes_figure.hpp"

namespace flapsim::app {

scene::Scene modes_figure(const FigureOptions&) {
  ModesJob job;
  job.modes = 4;
  const ModesResult result = find_modes(job);
  return scene::modes_figure_scene(result.model, result.modes);
}

}  // namespace flapsim::app
