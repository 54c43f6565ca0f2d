// The scene an interactive session draws from the snapshot under the time cursor and the UiState: the
// wing-and-wake scene of `flapsim render` (core/scene/wing_scene.hpp) with the field, wake and panel
// edges the state asks for, seen from the state's orbit, in the part of the image right of the panels.
// The camera frames the wings' reach over one beat of the prescribed motion, so it holds still while the
// wings beat and the wake grows (zoom out to follow the wake).
#pragma once

#include "app/view/ui_state.hpp"
#include "core/aero/snapshot.hpp"
#include "core/case/case_spec.hpp"
#include "core/scene/wing_scene.hpp"

namespace flapsim::view {

// Room on the left of the image for the panels: the 3-D view's viewport starts here (fraction of width).
inline constexpr double kPanelWidthFraction = 0.34;

// Bounds of the case's wings (and mirror images) over one beat of the prescribed motion (32 poses; the
// undeformed shape: twist and deflection left out).
scene::Bounds wing_reach(const CaseSpec& spec);

// `scales` are the run's colour ranges with the framing replaced by wing_reach(); `freestream` V_inf of
// the case in use, {i}, m/s (the arrow and its "U = ..." label); `aspect` is the image's width / height;
// `right` the viewport's right edge (fraction of width: less than 1 leaves room for a caption's panel).
scene::Scene session_scene(const AeroSnapshot& snapshot, const UiState& state, const scene::WingSceneScales& scales,
                           const Vec3& freestream, double aspect, double right = 1.0);

}  // namespace flapsim::view
