// `wake` (Fig. 5): the shipped forced moth run for one wing beat through the run loop, in memory, and its
// last step drawn from ahead and below.
#include <cmath>

#include "app/figure_scenes.hpp"
#include "core/case/case_panel.hpp"
#include "core/case/case_run.hpp"
#include "core/common/errors.hpp"
#include "core/io/shipped_data.hpp"
#include "core/scene/wake_figure.hpp"

namespace flapsim::app {

scene::Scene wake_figure_scene(const CaseSpec& spec, int width_px, int height_px) {
  if (!spec.motion.periodic()) throw InputError(spec.file.string(), 0, "the wake figure needs a periodic motion");
  CaseSpec one_beat = spec;  // steps round(T / dt) + 1: the last at t = T
  one_beat.time.steps = static_cast<int>(std::lround(spec.motion.period() / spec.time.dt)) + 1;
  AeroSnapshot last;
  run_steps(one_beat, [&](const CaseStep& step) {
    if (step.index + 1 == one_beat.time.steps) last = step.snapshot;
    return true;
  });
  const Vec3 freestream = Freestream{spec.flow.speed, spec.flow.alpha, spec.flow.beta}.velocity();
  return scene::wake_figure_scene(last, freestream, case_panel_rows(spec), width_px, height_px);
}

scene::Scene wake_figure(const FigureOptions& options) {
  return wake_figure_scene(load_case(asset_path("cases/manduca_forced.toml")), options.width_px, options.height_px);
}

}  // namespace flapsim::app
