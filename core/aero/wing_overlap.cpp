#include "core/aero/wing_overlap.hpp"

#include <algorithm>

#include "core/common/errors.hpp"
#include "core/geometry/lattice_overlap.hpp"

namespace flapsim {
namespace {

Lattice placed(const Lattice& l, const WingPose& pose) {
  Lattice out = l;
  for (Vec3& c : out.corners) c = pose.origin + pose.T_ia * c;
  update_lattice_geometry(out);
  return out;
}

std::string wing_name(const AeroConfig& c, std::size_t w) {
  return "wing " + std::to_string(w + 1) + (c.wings[w].name.empty() ? "" : " '" + c.wings[w].name + "'");
}

std::string panel_name(const Lattice& l, int q) {
  return "panel (chordwise " + std::to_string(q / l.n_span + 1) + ", spanwise " + std::to_string(q % l.n_span + 1) + ")";
}

}  // namespace

void check_wings_apart(const AeroConfig& c) {
  std::vector<Lattice> lattices;
  for (const AeroWing& w : c.wings) {
    if (!w.motion) throw InputError("[aero] " + wing_name(c, lattices.size()), 0, "has no motion");
    lattices.push_back(placed(w.lattice, w.motion->pose(c.start_time)));
  }
  for (std::size_t a = 0; a < lattices.size(); ++a)
    for (std::size_t b = a + 1; b < lattices.size(); ++b) {
      const double tolerance = std::min(default_core_radius(c.wings[a].lattice), default_core_radius(c.wings[b].lattice));
      if (const auto o = find_overlap(lattices[a], lattices[b], tolerance)) {
        const Vec3& p = o->point;
        throw InputError("[aero] wings", 0,
                         wing_name(c, a) + " and " + wing_name(c, b) + " overlap at t = " + std::to_string(c.start_time) +
                             " s: " + panel_name(lattices[a], o->panel_a) + " of the first meets " +
                             panel_name(lattices[b], o->panel_b) + " of the second near (" + std::to_string(p.x()) +
                             ", " + std::to_string(p.y()) + ", " + std::to_string(p.z()) + ") m");
      }
    }
}

}  // namespace flapsim
