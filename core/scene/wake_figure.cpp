#include "core/scene/wake_figure.hpp"

#include <cmath>

#include "core/aero/aero_solver.hpp"
#include "core/case/case_model.hpp"
#include "core/case/case_run.hpp"
#include "core/common/errors.hpp"
#include "core/scene/case_panel.hpp"
#include "core/scene/wing_scene.hpp"

namespace flapsim::scene {

AeroSnapshot after_one_beat(CaseSpec spec) {
  if (!spec.motion.periodic()) throw InputError(spec.file.string(), 0, "the wake figure needs a periodic motion");
  spec.time.steps = static_cast<int>(std::lround(spec.motion.period() / spec.time.dt)) + 1;
  AeroSolver solver(aero_config(spec, build_case_model(spec)));
  AeroSnapshot snapshot;
  for (int k = 0; k < spec.time.steps; ++k) {
    solver.solve();
    solver.commit(&snapshot);
  }
  return snapshot;
}

Scene wake_figure_scene(const CaseSpec& spec, double aspect) {
  const AeroSnapshot snapshot = after_one_beat(spec);
  WingSceneOptions options;
  options.field = WingField::None;
  options.camera = camera_preset("front_underside", "wake figure");
  options.aspect = aspect;
  options.freestream = Freestream{spec.flow.speed, spec.flow.alpha, spec.flow.beta}.velocity();
  options.panel = Panel{"Fig. 5: wake after one wing beat (front underside view)", case_panel_rows(spec), {}, {}};
  WingSceneScaler scaler(options.field);
  scaler.add(snapshot);
  return wing_scene(snapshot, options, scaler.scales());
}

}  // namespace flapsim::scene
