// Overlapping wings as bad input: two wings of a configuration that meet where they start.
#pragma once

#include <optional>
#include <string>

#include "core/aero/aero_config.hpp"

namespace flapsim {

// Two overlapping wings of a configuration: their indices in AeroConfig::wings (first < second) and what
// meets where ("wing 1 'fore' and wing 2 'hind' overlap at t = 0 s: panel (...) of the first meets ...").
struct WingOverlap {
  int first = 0, second = 0;
  std::string what;
};

// The first pair of the configuration's wings, their undeformed lattices placed by their motions at
// start_time, that overlap (lattice_overlap.hpp): a panel edge of one passes through a panel of the other, or a
// control point of one lies within the smaller of their default core radii of the other's surface, i.e.
// inside its bound vortex cores, where the boundary condition loses its meaning. Mirror images are not
// checked: a symmetric wing shares its root chord with its image by design. InputError for a wing without
// a motion.
std::optional<WingOverlap> find_wing_overlap(const AeroConfig& config);

// Throws InputError "[aero] wings: <what>" naming both wings if find_wing_overlap() finds a pair.
void check_wings_apart(const AeroConfig& config);

}  // namespace flapsim
