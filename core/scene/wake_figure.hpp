// The wake figure, after the paper's Fig. 5 ("Forced-wing: wake development after one wing beat cycle
// (front underside view)"): the state after one wing beat, its wings (plain) and the shed wake lattice
// coloured by circulation, seen from ahead and below, with the case's panel rows. The run that gives the
// state is the caller's (app/figure_wake.cpp).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/aero/snapshot.hpp"
#include "core/scene/scene.hpp"

namespace flapsim::scene {

// For an image of width_px x height_px; `freestream` is V_inf in {i}, m/s (the arrow).
Scene wake_figure_scene(const AeroSnapshot& after_one_beat, const Vec3& freestream,
                        std::vector<std::pair<std::string, std::string>> panel_rows, int width_px, int height_px);

}  // namespace flapsim::scene
