#include "app/view/session_scene.hpp"

#include <cmath>

#include "core/case/case_model.hpp"

namespace flapsim::view {
namespace {
constexpr int kReachSamples = 32;
}  // namespace

scene::Bounds wing_reach(const CaseSpec& spec) {
  const CaseModel model = build_case_model(spec);
  scene::Bounds b;
  for (const AeroWing& wing : model.aero_wings()) {
    const double period = wing.motion->period();
    const int samples = std::isfinite(period) ? kReachSamples : 1;
    for (int k = 0; k < samples; ++k) {
      const WingPose pose = wing.motion->pose(std::isfinite(period) ? period * k / samples : 0.0);
      for (const Vec3& r_a : wing.lattice.corners) {
        const Vec3 p = pose.origin + pose.T_ia * r_a;
        b.add(p);
        if (spec.wing.symmetric) b.add(Vec3(p.x(), -p.y(), p.z()));
      }
    }
  }
  return b;
}

scene::Scene session_scene(const AeroSnapshot& snapshot, const UiState& state, const scene::WingSceneScales& scales,
                           const Vec3& freestream, double aspect, double right) {
  scene::WingSceneOptions o;
  o.freestream = freestream;
  o.field = state.draw.field;
  o.wake = o.particles = state.draw.wake;
  o.wake_style = state.draw.wake_style;
  o.wireframe = state.draw.panel_edges;
  o.veins = o.nodes = state.draw.veins;
  o.camera = state.orbit;
  // No panel in the scene (the session's ImGui panels are drawn over it): only the image's aspect matters.
  o.height_px = 1000;
  o.width_px = static_cast<int>(std::lround(1000 * aspect));
  o.viewport = scene::Viewport{kPanelWidthFraction, 0, right, 1};
  return scene::wing_scene(snapshot, o, scales);
}

}  // namespace flapsim::view
