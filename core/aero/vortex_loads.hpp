// Kutta-Joukowski forces on a wing's bound vortex segments, its leading-edge suction and what the
// leading-edge treatment does with it (docs/aero.md, Loads).
//
// The bound segments are those of the ring lattice (lattice.hpp): the spanwise segment of ring (i, j), its
// leading segment ring_corners (i, j) -> (i, j+1) on the panel's quarter line, carries Gamma_ij - Gamma_i-1,j;
// the chordwise segment (i, j) -> (i+1, j) carries Gamma_i,j-1 - Gamma_ij (rings outside the lattice zero).
// The shed row's spanwise segment belongs to the wake (it is the vorticity shed during the step).
//
// Leading-edge suction. The Kutta-Joukowski force rho G (V x l) of a spanwise segment (Katz & Plotkin 2001,
// sec. 12.3, per bound vortex; here with the full local velocity V at its midpoint) has a part normal to its
// panel, from the tangential flow, and a part in the panel's plane, normal to the segment, rho G (V . n)
// (n x l), from the flow through the panel at the vortex (the boundary condition cancels it only at the
// control point). On a flat plate the pressure force is normal to it and that in-plane part is all the
// suction: summed over a chordwise strip of the lumped-vortex lattice it equals thin-airfoil theory's
// pi rho U^2 c sin^2 alpha exactly in 2-D, for any number of panels, 80 to 90 % of it on the leading panel.
// In 3-D it carries the downwash's share (a finite wing's suction is reduced by the induced drag, as in
// Polhamus' K_v = (K_p - K_p^2 K_i) / cos(Lambda_LE)). A strip's suction is the sum of its panels' parts.
#pragma once

#include <span>
#include <vector>

#include "core/aero/aero_config.hpp"
#include "core/common/types.hpp"
#include "core/geometry/lattice.hpp"

namespace flapsim {

// Appends the midpoints of the spanwise segments, (n_chord x n_span), and with `chordwise` then those of the
// chordwise segments, (n_chord x (n_span + 1)): where the forces below take the velocity.
void append_bound_segment_midpoints(const Lattice& lattice, bool chordwise, std::vector<Vec3>& out);

// The flow a wing's bound segments see, all in {i}.
struct BoundFlow {
  const Lattice& lattice;                      // placed, with its ring corners
  std::span<const double> circulation;         // (n_chord x n_span), m^2/s
  std::span<const Vec3> ring_corner_velocity;  // (n_chord+1) x (n_span+1), material velocity, m/s
  Vec3 freestream;                             // m/s
  double density;                              // kg/m^3
};

// rho G (V x l) on every spanwise segment, (n_chord x n_span), V = freestream - segment velocity + induced,
// `induced` at the segment midpoints (n_chord x n_span).
void spanwise_segment_forces(const BoundFlow& flow, std::span<const Vec3> induced, std::span<Vec3> out);

// Adds the force on every chordwise segment, `induced` at their midpoints (n_chord x (n_span + 1)), to the
// panels on either side, half each (an edge segment wholly to its one panel). With `shared_root` the
// j = 0 segments are shared with the mirror image, where their strengths cancel: they carry nothing.
void add_chordwise_segment_forces(const BoundFlow& flow, std::span<const Vec3> induced, bool shared_root,
                                  std::span<Vec3> panel_force);

// Splits each panel's spanwise-segment force, (n_chord x n_span), into its part in the panel's plane (the
// suction), which stays in `force`, and its normal part, which is added to `normal` unless that is empty.
void split_suction(const Lattice& lattice, std::span<Vec3> force, std::span<Vec3> normal);

// Each chordwise strip's suction, (n_span): the sum of its panels' in-plane parts (n_chord x n_span).
void strip_suction(const Lattice& lattice, std::span<const Vec3> panel_suction, std::span<Vec3> out);

// Adds what the leading-edge treatment makes of the suction to panel forces that carry none: attached adds
// each panel's in-plane part back; none adds nothing; polhamus turns each strip's suction normal to the
// surface (Polhamus 1966, NASA TN D-3767: the force to keep the flow attached around the edge is the force
// the separated edge vortex exerts, normal to the wing): |S_j| along the strip's leading panel's normal,
// on the side of the leading ring's circulation (the side the edge vortex forms on), at its force point.
void apply_leading_edge(LeadingEdge edge, const Lattice& lattice, std::span<const double> circulation,
                        std::span<const Vec3> panel_suction, std::span<const Vec3> strips,
                        std::span<Vec3> panel_force);

}  // namespace flapsim
