// Overlapping wings as bad input: two wings of a configuration that meet where they start.
#pragma once

#include "core/aero/aero_config.hpp"

namespace flapsim {

// Throws InputError naming both wings when two of the configuration's wings, their undeformed lattices
// placed by their motions at start_time, overlap (lattice_overlap.hpp): a panel edge of one passes through
// a panel of the other, or a control point of one lies within the smaller of their default core radii of
// the other's surface, i.e. inside its bound vortex cores, where the boundary condition loses its meaning.
// Mirror images are not checked: a symmetric wing shares its root chord with its image by design.
void check_wings_apart(const AeroConfig& config);

}  // namespace flapsim
