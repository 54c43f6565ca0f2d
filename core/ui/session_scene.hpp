// The scene an interactive session draws from the snapshot under the time cursor and the UiState: each
// wing's surface coloured by the chosen field (with its colour bar), the panel edges, the shed wake as
// lines coloured by circulation, and the orbit camera.
#pragma once

#include "core/aero/snapshot.hpp"
#include "core/case/case_spec.hpp"
#include "core/scene/scene.hpp"
#include "core/ui/ui_state.hpp"

namespace flapsim::ui {

// Where the orbit camera looks and how big the subject is: the bounds of the case's wings (and mirror
// images) over one beat of the prescribed motion, so the camera holds still while the wings beat.
struct SceneFrame {
  Vec3 target{0, 0, 0};  // m, {i}: the centre of the bounds
  double radius = 1;     // m: half their diagonal
};
SceneFrame scene_frame(const CaseSpec& spec);

// Room on the left of the image for the panels: the 3-D view's viewport starts here (fraction of width).
inline constexpr double kPanelWidthFraction = 0.34;

// Perspective camera on the orbit around frame.target; at zoom 1 a sphere of 1.25 frame.radius fills the
// view's height.
scene::Camera orbit_camera(const Orbit& orbit, const SceneFrame& frame);

// Colour of `value` on a diverging blue-white-red map over [-limit, limit].
scene::Colour diverging_colour(double value, double limit);

// The field of panel (i, j) of `wing`, in the colour bar's unit (deflection in mm: the mean of its corners).
double panel_field(const WingSnapshot& wing, Field field, int i, int j);

scene::Scene session_scene(const AeroSnapshot& snapshot, const UiState& state, const SceneFrame& frame);

}  // namespace flapsim::ui
