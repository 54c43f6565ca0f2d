// Natural mode shapes, after the paper's Fig. 3: the wing's outline at rest and its structural mesh
// deflected by a mode, the skin coloured by the normalized deflection w / max|w| (blue down, red up).
// mode_scene draws one mode at a phase of its oscillation (an animation steps the phase); the figure
// draws the first four side by side with their frequencies and kinds.
//
// View: orthographic, from behind the trailing edge, outboard of the root and above (wing axes {a}: x aft,
// y span, z up), so a deflection along z reads as up and down in the image.
#pragma once

#include <vector>

#include "core/scene/scene.hpp"
#include "core/structure/fe_model.hpp"
#include "core/structure/modal_analysis.hpp"

namespace flapsim::scene {

// The mode's out-of-plane deflection per node scaled to max |w| = 1, (n_nodes). Throws InputError if
// the mode has no out-of-plane deflection (an in-plane mode).
std::vector<double> normalized_deflection(const FeModel& model, const Mode& mode);

// The deflected wing moved by `offset`: nodes at z = exaggeration cos(phase) w_hat, skin triangles (one per
// Tri3, two per Quad4) with per-vertex colours of the instantaneous w_hat cos(phase), the veins as segments
// and the planform outline at rest. `exaggeration` is the peak deflection drawn, m.
void add_mode_shape(Scene& scene, const FeModel& model, const Mode& mode, double exaggeration, double phase,
                    const Vec3& offset);

// One mode with its camera, colour bar and a panel (kind, frequency, exaggeration, phase).
Scene mode_scene(const FeModel& model, const Mode& mode, double exaggeration, double phase);

// The first four modes (fewer if fewer are given; at least one) in a 2 x 2 grid, each titled
// "Mode k: <kind>, <f> Hz", at phase 0 with a peak deflection of a quarter of the wing radius.
Scene modes_figure_scene(const FeModel& model, const std::vector<Mode>& modes);

}  // namespace flapsim::scene
