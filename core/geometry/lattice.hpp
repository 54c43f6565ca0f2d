// The aerodynamic lattice: n_chord x n_span quadrilateral panels over a planform, with the vortex-ring
// geometry of Katz & Plotkin (2001), sec. 12.3: each ring's leading segment on its panel's quarter-chord
// line, its control point at the panel's three-quarter chord.
#pragma once

#include <string>
#include <vector>

#include "core/common/enum_names.hpp"
#include "core/common/types.hpp"
#include "core/geometry/camber_line.hpp"
#include "core/geometry/planform.hpp"
#include "core/geometry/wing_sections.hpp"

namespace flapsim {

// Uniform: equal steps. Cosine, chordwise: x = (1 - cos(pi i / n)) / 2, clustered at both edges.
// Cosine, spanwise: y = span sin(pi j / (2 n)), clustered at the tip (the root is a hinge or a mirror plane).
enum class Spacing { Uniform, Cosine };
inline constexpr EnumNames<Spacing, 2> kSpacingNames{{{"uniform", Spacing::Uniform}, {"cosine", Spacing::Cosine}}};

// Panels along one side of a lattice, at most: a bound on what is allocated before a case's cost is
// estimated (core/case/run_cost.hpp), which then bounds the product.
inline constexpr int kMaxPanelsPerSide = 1000;

struct LatticeSpec {
  int n_chord = 4;
  int n_span = 8;
  Spacing chordwise = Spacing::Uniform;
  Spacing spanwise = Spacing::Uniform;
};

// Node index (i, j) with i = 0..n_chord from the leading edge and j = 0..n_span from the root is stored at
// i * (n_span + 1) + j; panel (i, j) at i * n_span + j. All points are in wing axes {a}, on z = 0 when flat.
struct Lattice {
  int n_chord = 0;
  int n_span = 0;
  std::vector<Vec3> corners;         // panel corners, (n_chord+1) x (n_span+1)
  std::vector<Vec3> ring_corners;    // vortex-ring corners, (n_chord+1) x (n_span+1): each corner moved aft
                                     // by a quarter of the local panel chord (last row: behind the trailing edge)
  std::vector<Vec3> control_points;  // (n_chord x n_span): panel's three-quarter chord, mid-span
  std::vector<Vec3> normals;         // (n_chord x n_span): unit, from the panel's diagonals' cross product
  std::vector<double> areas;         // (n_chord x n_span): m^2

  int node(int i, int j) const { return i * (n_span + 1) + j; }
  int panel(int i, int j) const { return i * n_span + j; }
  int panels() const { return n_chord * n_span; }
};

// For messages: "panel (chordwise 2, spanwise 5)" (counted from 1) of panel index q.
std::string panel_label(const Lattice& lattice, int q);

// Fractions in [0, 1] for n steps; the first is 0 and the last 1.
std::vector<double> spacing_fractions(int n, Spacing spacing, bool cluster_at_end_only);

// Throws InputError if n_chord or n_span is outside [1, kMaxPanelsPerSide] or a panel has zero area (within
// 1e-14 of the planform area). The chords lie along x_a; with a camber line the nodes follow it
// (z = c z/c(x/c)), flat by default.
Lattice make_lattice(const Planform& planform, const LatticeSpec& spec, const CamberLine& camber = {});

// The lattice on a sectioned wing's mean surface (dihedral, twist and camber make it non-planar). The
// stations follow the spanwise spacing, with the station nearest each inner section moved onto it so
// that a kink between sections falls on a panel edge; InputError as above, or if two sections would share
// a station.
Lattice make_lattice(const SectionedWing& wing, const LatticeSpec& spec);

// Recomputes ring corners, control points, normals and areas from `corners` (after a deformation).
void update_lattice_geometry(Lattice& lattice);

}  // namespace flapsim
