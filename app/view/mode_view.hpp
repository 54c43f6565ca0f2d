// The session's mode-shape view: the wing structure (skin, veins, nodes) deflected by one natural mode,
// w(t) = scale R sin(2 pi phase) phi_w / max |phi_w|, in wing axes {a}. The oscillation is shown slowed to
// one cycle per second of wall-clock time (the moth's modes are 20-200 Hz); the panel names the mode and
// its true frequency.
#pragma once

#include <string>
#include <vector>

#include "app/view/ui_state.hpp"
#include "core/scene/scene.hpp"
#include "core/structure/fe_model.hpp"
#include "core/structure/modal_analysis.hpp"

namespace flapsim::view {

// The lowest `count` modes of the case's clamped wing structure, with the model they belong to.
struct ModeSet {
  FeModel model;
  std::vector<Mode> modes;
};
ModeSet find_modes(const WingModel& wing, const StructureOptions& options);

// "1st bending, 19.3 Hz"
std::string mode_title(const Mode& mode);

// The out-of-plane displacement w of every node in `mode`, scaled so the largest |w| is 1 ((n_nodes);
// 0 at fixed freedoms).
std::vector<double> normalised_w(const FeModel& model, const Mode& mode);

// The deflected structure at `phase` (cycles), the orbit camera around the undeformed wing (in an image of
// width / height `aspect`, right of the panels), and a panel with the mode's name and frequency. Throws
// InputError if state.draw.mode is not a mode of `set`.
scene::Scene mode_view_scene(const ModeSet& set, const UiState& state, double phase, double aspect);

}  // namespace flapsim::view
