// Where a wing's structural nodes are at one step, for everything that draws or exports them.
#pragma once

#include <vector>

#include "core/aero/snapshot.hpp"

namespace flapsim {

// Each node of the wing's structure at rest plus its displacement, placed in {i} as the lattice is
// (WingSnapshot::placement); empty without a structure. Throws std::invalid_argument if the displacements
// do not match the nodes.
std::vector<Vec3> structure_positions(const WingSnapshot& wing);

}  // namespace flapsim
