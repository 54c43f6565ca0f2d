// A wing described by sections, linear between them, as AVL, VortexLattice.jl and PteraSoftware describe
// wings: taper (chord), sweep (x_le), dihedral (z_le) and twist, with a camber line. Everything in the
// wing axes {a} (docs/conventions.md): x aft, y from the root, z up.
//
// Each section lies in the plane y = const (VortexLattice.jl's convention with no section roll): its chord
// line runs from the leading edge (x_le, y, z_le) at the twist angle, turned about the axis through the
// leading edge parallel to y_a, nose up positive (trailing edge down), as the root angle theta and the
// spanwise twist turn it; its mean line follows the camber line, normal to the chord toward +z_a.
#pragma once

#include <string>
#include <vector>

#include "core/common/types.hpp"
#include "core/geometry/camber_line.hpp"
#include "core/geometry/planform.hpp"

namespace flapsim {

struct WingSection {
  double y = 0;      // spanwise station, m: the first is the root, y = 0
  double x_le = 0;   // leading edge, m (aft positive: a tip behind the root sweeps the wing back)
  double z_le = 0;   // leading edge, m (up positive: dihedral)
  double chord = 0;  // m, > 0
  double twist = 0;  // rad, about the leading edge, nose up positive
};

class SectionedWing {
 public:
  // Checks the sections (InputError naming `source` and the section): at least two, finite, the first at
  // y = 0, y strictly increasing, every chord positive.
  SectionedWing(std::vector<WingSection> sections, CamberLine camber, const std::string& source);

  const std::vector<WingSection>& sections() const { return sections_; }
  const CamberLine& camber() const { return camber_; }
  double span() const { return sections_.back().y; }  // tip y, m

  WingSection at(double y) const;                    // linear between the sections; y clamped to [0, span]
  Vec3 point(double y, double chord_fraction) const;  // on the mean surface, in {a}

  // The planform: leading edges (x_le, y) and trailing edges (x_le + chord, y) of the sections, so that its
  // area is the integral of the chord over the span, as AVL's and the usual reference area.
  Planform planform() const;

 private:
  std::vector<WingSection> sections_;
  CamberLine camber_;
};

// The point at chord fraction f of a section whose leading edge is `leading_edge`: chord along
// (cos t, 0, -sin t), the mean line's z/c along (sin t, 0, cos t), t the twist.
Vec3 section_point(const Vec3& leading_edge, double chord, double twist, const CamberLine& camber, double f);

}  // namespace flapsim
