// Whether two lattices placed in one frame overlap: a panel edge of one meets the surface of the other
// away from its outline (they cross, or one ends on the other), or a control point of one lies within a
// tolerance of the other's surface (coincident or stacked wings). Touching along the outline (a left/right
// pair joined at the root, tandem wings edge to edge) is not an overlap.
#pragma once

#include <optional>

#include "core/common/types.hpp"
#include "core/geometry/lattice.hpp"

namespace flapsim {

struct LatticeOverlap {
  int panel_a = 0, panel_b = 0;  // a panel of each lattice where they meet
  Vec3 point = Vec3::Zero();     // a point where they meet, in the lattices' frame
};

// The first overlap found (panels of `a` in order), or none.
std::optional<LatticeOverlap> find_overlap(const Lattice& a, const Lattice& b, double tolerance);

}  // namespace flapsim
