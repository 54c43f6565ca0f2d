// `roots` (Fig. 4): the shipped Manduca sexta kinematics, assets/kinematics/manduca_22hz.toml.
#include "app/figure_scenes.hpp"
#include "core/case/input/kinematics_file.hpp"
#include "core/io/shipped_data.hpp"
#include "core/scene/roots_figure.hpp"

namespace flapsim::app {

scene::PlotFigure roots_figure(const FigureOptions&) {
  const KinematicsFile kinematics = load_kinematics_toml(asset_path("kinematics/manduca_22hz.toml"));
  return scene::roots_plot(kinematics.name, kinematics.angles, kinematics.frequency_hz);
}

}  // namespace flapsim::app
