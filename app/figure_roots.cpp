// `roots` (Fig. 4): the shipped Manduca sexta kinematics, assets/kinematics/manduca_22hz.toml, or the root
// angles of a case.
#include "app/figure_scenes.hpp"
#include "core/case/input/kinematics_file.hpp"
#include "core/io/shipped_data.hpp"
#include "core/scene/roots_figure.hpp"

namespace flapsim::app {

std::string roots_unavailable(const FigureSource& source) {
  if (source.spec && source.spec->motion.kind != MotionKind::RootAngles)
    return std::string("the case's motion is ") + name_of(kMotionKindNames, source.spec->motion.kind) +
           ", not root angles";
  return "";
}

scene::PlotFigure roots_figure(const FigureOptions& options) {
  if (const auto& spec = options.source.spec)
    return scene::roots_plot(spec->name, spec->motion.angles, spec->motion.frequency_hz);
  const KinematicsFile kinematics = load_kinematics_toml(asset_path("kinematics/manduca_22hz.toml"));
  return scene::roots_plot(kinematics.name, kinematics.angles, kinematics.frequency_hz);
}

}  // namespace flapsim::app
