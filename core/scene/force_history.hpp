// The force history of a run as the plot of an animation's panel.
#pragma once

#include <vector>

#include "core/output/force_row.hpp"
#include "core/scene/scene.hpp"

namespace flapsim::scene {

// The vertical (+z_i, "F_z up") and horizontal (+x_i, "F_x aft"; thrust is negative) forces of all
// wings, mN, against t.
Plot force_history_plot(const std::vector<ForceRow>& rows);

}  // namespace flapsim::scene
