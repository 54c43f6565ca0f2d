#include "app/view/mode_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/view/session_scene.hpp"
#include "core/common/errors.hpp"
#include "core/scene/mesh_figure.hpp"

namespace flapsim::view {

ModeSet find_modes(const WingModel& wing, const StructureOptions& options) {
  ModeSet set{assemble_fe_model(wing, options), {}};
  set.modes = modal_analysis(set.model, {options.modes, 0.0});
  return set;
}

std::string mode_title(const Mode& mode) {
  char text[64];
  std::snprintf(text, sizeof text, "%s, %.1f Hz", mode.label().c_str(), mode.frequency_hz);
  return text;
}

std::vector<double> normalised_w(const FeModel& model, const Mode& mode) {
  std::vector<double> w(model.wing.nodes.size(), 0.0);
  double largest = 0;
  for (std::size_t n = 0; n < w.size(); ++n) {
    const int dof = model.dofs.index(static_cast<int>(n), Dof::W);
    if (dof >= 0) w[n] = mode.shape[dof];
    largest = std::max(largest, std::abs(w[n]));
  }
  if (largest > 0)
    for (double& v : w) v /= largest;
  return w;
}

scene::Scene mode_view_scene(const ModeSet& set, const UiState& state, double phase, double aspect) {
  const int k = state.draw.mode;
  if (k < 0 || k >= static_cast<int>(set.modes.size()))
    throw InputError("mode", 0, "expected a mode from 0 to " + std::to_string(set.modes.size() - 1));
  const Mode& mode = set.modes[k];
  const WingModel& wing = set.model.wing;
  double span = 0;
  for (const StructNode& n : wing.nodes) span = std::max(span, n.xy.y());
  const std::vector<double> w = normalised_w(set.model, mode);
  const double amplitude = state.draw.mode_scale * span * std::sin(2 * M_PI * phase);
  auto at = [&](int node) { return Vec3(wing.nodes[node].xy.x(), wing.nodes[node].xy.y(), amplitude * w[node]); };

  scene::Scene s;
  s.background = {0.97f, 0.97f, 0.98f, 1};
  for (const StructElement& e : wing.elements) {
    if (e.is_beam()) {
      const bool leading = wing.beam_sections[e.section].vein_type == 1;
      s.segments.push_back({at(e.nodes[0]), at(e.nodes[1]),
                            leading ? scene::mesh_style::leading_edge_vein : scene::mesh_style::other_vein,
                            leading ? scene::mesh_style::leading_edge_vein_px : scene::mesh_style::other_vein_px});
    } else if (e.shape == ElementShape::Tri3) {
      scene::add_triangle(s, at(e.nodes[0]), at(e.nodes[1]), at(e.nodes[2]), scene::mesh_style::skin);
    } else {
      scene::add_quad(s, at(e.nodes[0]), at(e.nodes[1]), at(e.nodes[2]), at(e.nodes[3]), scene::mesh_style::skin);
    }
  }
  for (std::size_t n = 0; n < wing.nodes.size(); ++n)
    s.points.push_back({at(static_cast<int>(n)),
                        wing.nodes[n].clamped ? scene::mesh_style::clamped_node : scene::mesh_style::free_node,
                        wing.nodes[n].clamped ? scene::mesh_style::clamped_node_px : scene::mesh_style::free_node_px,
                        wing.nodes[n].clamped ? scene::Marker::Square : scene::Marker::Disc});

  scene::Bounds flat;
  for (const StructNode& n : wing.nodes) flat.add(Vec3(n.xy.x(), n.xy.y(), 0));
  s.camera = scene::orbit_camera(state.orbit, flat, aspect, {kPanelWidthFraction, 0, 1, 1});
  char frequency[48];
  std::snprintf(frequency, sizeof frequency, "%.2f Hz", mode.frequency_hz);
  s.panel.emplace();
  s.panel->title = "mode " + std::to_string(k + 1) + ": " + mode.label();
  s.panel->rows = {{"frequency", frequency}, {"shown at", "1 cycle / s"}};
  return s;
}

}  // namespace flapsim::view
