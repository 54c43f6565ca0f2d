// Uniform refinement of a wing model for convergence studies and benchmarks: every edge split into n,
// so beams become n segments and skin triangles and quads n^2 each (quads through their bilinear map).
// Nodes on shared edges are shared, so veins stay attached to the skin around them.
#pragma once

#include "core/model/wing_model.hpp"

namespace flapsim {

// Original nodes keep their index, id and root spring; new nodes get ids above the largest, and are clamped
// (rigidly, with no spring) when they lie on an edge between two clamped nodes (the root chord). Elements
// keep section, stiffness zone and source line.
WingModel refine_wing_model(const WingModel& wing, int n);

}  // namespace flapsim
