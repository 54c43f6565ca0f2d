#include "core/aero/wing_overlap.hpp"

#include <algorithm>

#include "core/common/errors.hpp"
#include "core/common/format.hpp"
#include "core/geometry/lattice_overlap.hpp"

namespace flapsim {
namespace {

Lattice placed(const Lattice& l, const WingPose& pose) {
  Lattice out = l;
  for (Vec3& c : out.corners) c = pose.origin + pose.T_ia * c;
  update_lattice_geometry(out);
  return out;
}


}  // namespace

void check_wings_apart(const AeroConfig& c) {
  std::vector<Lattice> lattices;
  for (const AeroWing& w : c.wings) {
    if (!w.motion) throw InputError("[aero] " + wing_label(w, static_cast<int>(lattices.size())), 0, "has no motion");
    lattices.push_back(placed(w.lattice, w.motion->pose(c.start_time)));
  }
  for (std::size_t a = 0; a < lattices.size(); ++a)
    for (std::size_t b = a + 1; b < lattices.size(); ++b) {
      const double tolerance =
          std::min(default_core_radius(c.wings[a].lattice), default_core_radius(c.wings[b].lattice));
      if (const auto o = find_overlap(lattices[a], lattices[b], tolerance)) {
        const Vec3& p = o->point;
        throw InputError("[aero] wings", 0,
                         wing_label(c.wings[a], static_cast<int>(a)) + " and " +
                             wing_label(c.wings[b], static_cast<int>(b)) + " overlap at t = " +
                             format_number(c.start_time) +
                             " s: " + panel_label(lattices[a], o->panel_a) + " of the first meets " +
                             panel_label(lattices[b], o->panel_b) + " of the second near (" + format_number(p.x()) +
                             ", " + format_number(p.y()) + ", " + format_number(p.z()) + ") m");
      }
    }
}

}  // namespace flapsim
