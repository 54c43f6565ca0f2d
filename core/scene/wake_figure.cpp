#include "core/scene/wake_figure.hpp"

#include "core/scene/wing_scene.hpp"

namespace flapsim::scene {

Scene wake_figure_scene(const AeroSnapshot& after_one_beat, const Vec3& freestream,
                        std::vector<std::pair<std::string, std::string>> panel_rows, int width_px, int height_px) {
  WingSceneOptions options;
  options.field = WingField::None;
  options.veins = options.nodes = false;  // the wake is the subject
  options.camera = camera_preset("front_underside", "wake figure");
  options.width_px = width_px, options.height_px = height_px;
  options.freestream = freestream;
  // After one beat the free lattice has not tangled yet, and its rings show the shed sheet and its
  // circulation as the paper's figure does; particles would show the same wake as a cloud of balls.
  options.panel = Panel{"Fig. 5: free lattice wake after one wing beat (front underside view)", std::move(panel_rows), {}, {}};
  WingSceneScaler scaler(options.field);
  scaler.add(after_one_beat);
  return wing_scene(after_one_beat, options, scaler.scales());
}

}  // namespace flapsim::scene
