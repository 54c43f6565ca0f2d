// The wake figure, after the paper's Fig. 5 ("Forced-wing: wake development after one wing beat cycle
// (front underside view)"): the case run for one period, then its wings (plain) and the shed wake lattice
// coloured by circulation, seen from ahead and below, with the case's panel.
#pragma once

#include "core/aero/snapshot.hpp"
#include "core/case/case_spec.hpp"
#include "core/scene/scene.hpp"

namespace flapsim::scene {

// The state after one period of a periodic case (steps round(T / dt) + 1, the last at t = T), run in
// memory. Throws InputError naming the case file if its motion is not periodic; NumericalError from the
// solver.
AeroSnapshot after_one_beat(CaseSpec spec);

// `aspect`: the image's width / height.
Scene wake_figure_scene(const CaseSpec& spec, double aspect);

}  // namespace flapsim::scene
