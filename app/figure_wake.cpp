#include "app/figure_scenes.hpp"
#include "core/case/case_spec.hpp"
#include "core/io/staged_output.hpp"
#include "core/scene/wake_figure.hpp"

namespace flapsim::app {

scene::Scene wake_figure(const FigureOptions&) {
  return scene::wake_figure_scene(load_case(asset_path("cases/manduca_forced.toml")), 16.0 / 9.0);
}

}  // namespace flapsim::app
