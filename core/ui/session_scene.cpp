#include "core/ui/session_scene.hpp"

#include <algorithm>
#include <cmath>

#include "core/case/case_model.hpp"

namespace flapsim::ui {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kFovY = 0.7;  // rad
constexpr double kFitMargin = 1.25;
constexpr int kFrameSamples = 32;  // poses over a beat for the camera's frame
const scene::Colour kEdge{0.25f, 0.25f, 0.30f, 1.0f};

const char* field_title(Field field) {
  switch (field) {
    case Field::DeltaCp: return "delta Cp";
    case Field::Circulation: return "circulation (m^2/s)";
    case Field::Deflection: return "deflection (mm)";
  }
  return "";
}

std::size_t corner(const WingSnapshot& w, int i, int j) { return static_cast<std::size_t>(i) * (w.n_span + 1) + j; }

}  // namespace

SceneFrame scene_frame(const CaseSpec& spec) {
  const CaseModel model = build_case_model(spec);
  const double period = model.motion->period();
  const int samples = std::isfinite(period) ? kFrameSamples : 1;
  scene::Bounds b;
  for (int k = 0; k < samples; ++k) {
    const WingPose pose = model.motion->pose(std::isfinite(period) ? period * k / samples : 0.0);
    for (const Vec3& r_a : model.lattice.corners) {
      const Vec3 p = pose.origin + pose.T_ia * r_a;  // the undeformed wing: twist and deflection left out
      b.add(p);
      if (spec.wing.symmetric) b.add(Vec3(p.x(), -p.y(), p.z()));
    }
  }
  return {b.centre(), std::max(0.5 * b.size().norm(), 1e-6)};
}

scene::Camera orbit_camera(const Orbit& orbit, const SceneFrame& frame) {
  const double az = orbit.azimuth_deg * kDeg, el = orbit.elevation_deg * kDeg;
  // From the target toward the eye: azimuth 0 is in front of the moth (-x_i), 90 deg on its right (+y_i).
  const Vec3 towards_eye(-std::cos(az) * std::cos(el), std::sin(az) * std::cos(el), std::sin(el));
  const double distance = kFitMargin * frame.radius / std::sin(0.5 * kFovY) / orbit.zoom;
  scene::Camera c;
  c.projection = scene::Projection::Perspective;
  c.target = frame.target;
  c.eye = frame.target + distance * towards_eye;
  c.up = Vec3(0, 0, 1);
  c.fov_y = kFovY;
  c.viewport = {kPanelWidthFraction, 0, 1, 1};
  return c;
}

scene::Colour diverging_colour(double value, double limit) {
  const double s = limit > 0 ? std::clamp(value / limit, -1.0, 1.0) : 0.0;
  // White at zero, toward (0.23, 0.30, 0.75) below and (0.71, 0.02, 0.15) above (Moreland's cool-warm ends).
  const float t = static_cast<float>(std::abs(s));
  const scene::Colour end = s < 0 ? scene::Colour{0.23f, 0.30f, 0.75f} : scene::Colour{0.71f, 0.02f, 0.15f};
  return {1 + t * (end.r - 1), 1 + t * (end.g - 1), 1 + t * (end.b - 1), 1};
}

double panel_field(const WingSnapshot& w, Field field, int i, int j) {
  const std::size_t panel = static_cast<std::size_t>(i) * w.n_span + j;
  switch (field) {
    case Field::DeltaCp: return w.delta_cp.empty() ? 0.0 : w.delta_cp[panel];
    case Field::Circulation: return w.circulation.empty() ? 0.0 : w.circulation[panel];
    case Field::Deflection:
      if (w.deflection.empty()) return 0.0;
      return 1e3 * 0.25 * (w.deflection[corner(w, i, j)] + w.deflection[corner(w, i + 1, j)] +
                           w.deflection[corner(w, i, j + 1)] + w.deflection[corner(w, i + 1, j + 1)]);
  }
  return 0.0;
}

scene::Scene session_scene(const AeroSnapshot& snapshot, const UiState& state, const SceneFrame& frame) {
  scene::Scene s;
  s.background = {0.97f, 0.97f, 0.98f, 1};
  s.camera = orbit_camera(state.orbit, frame);
  s.time = snapshot.time;

  double field_limit = 0;
  for (const WingSnapshot& w : snapshot.wings)
    for (int i = 0; i < w.n_chord; ++i)
      for (int j = 0; j < w.n_span; ++j) field_limit = std::max(field_limit, std::abs(panel_field(w, state.draw.field, i, j)));
  for (const WingSnapshot& w : snapshot.wings) {
    for (int i = 0; i < w.n_chord; ++i)
      for (int j = 0; j < w.n_span; ++j)
        scene::add_quad(s, w.corners[corner(w, i, j)], w.corners[corner(w, i, j + 1)],
                        w.corners[corner(w, i + 1, j + 1)], w.corners[corner(w, i + 1, j)],
                        diverging_colour(panel_field(w, state.draw.field, i, j), field_limit));
    if (state.draw.panel_edges) {
      for (int i = 0; i <= w.n_chord; ++i)
        for (int j = 0; j < w.n_span; ++j) s.segments.push_back({w.corners[corner(w, i, j)], w.corners[corner(w, i, j + 1)], kEdge, 1});
      for (int i = 0; i < w.n_chord; ++i)
        for (int j = 0; j <= w.n_span; ++j) s.segments.push_back({w.corners[corner(w, i, j)], w.corners[corner(w, i + 1, j)], kEdge, 1});
    }
  }
  s.colour_bar = scene::ColourBar{field_title(state.draw.field), -field_limit, field_limit,
                                  {diverging_colour(-1, 1), diverging_colour(0, 1), diverging_colour(1, 1)}};

  if (!state.draw.wake) return s;
  double wake_limit = 0;
  for (const WingSnapshot& w : snapshot.wings)
    for (double g : w.wake_circulation) wake_limit = std::max(wake_limit, std::abs(g));
  for (const WingSnapshot& w : snapshot.wings) {
    // Each wake node row r (0: the shed row) joined spanwise, and rows joined streamwise; a segment takes
    // the circulation of the ring it borders (the older one on a spanwise line).
    auto node = [&](int r, int j) { return w.wake_nodes[static_cast<std::size_t>(r) * (w.n_span + 1) + j]; };
    auto ring = [&](int r, int j) { return w.wake_circulation[static_cast<std::size_t>(r) * w.n_span + j]; };
    for (int r = 0; r < w.wake_rows; ++r) {
      for (int j = 0; j < w.n_span; ++j)
        s.segments.push_back({node(r + 1, j), node(r + 1, j + 1), diverging_colour(ring(r, j), wake_limit), 1});
      for (int j = 0; j <= w.n_span; ++j) {
        const double g = ring(r, std::min(j, w.n_span - 1));
        s.segments.push_back({node(r, j), node(r + 1, j), diverging_colour(g, wake_limit), 1});
      }
    }
  }
  return s;
}

}  // namespace flapsim::ui
