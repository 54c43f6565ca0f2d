// The aerodynamic state at one step as plain arrays: what the renderer draws and the writers write.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/aero/loads.hpp"
#include "core/aero/particles/particle_field.hpp"
#include "core/common/types.hpp"

namespace flapsim {

// Where a wing's axes {a} are in {i} at the step: r_i = origin + T_ia r_a. A mirror image's T_ia has the
// reflection y -> -y folded in (determinant -1), so a point given in the real wing's {a} lands on the image.
struct WingPlacement {
  Mat3 T_ia = Mat3::Identity();
  Vec3 origin = Vec3::Zero();  // m

  Vec3 to_inertial(const Vec3& r_a) const { return origin + T_ia * r_a; }
};

// A wing's structural model as drawn: its nodes at rest and its veins (the beam elements).
struct WingStructure {
  std::vector<Vec3> nodes;                 // at rest in {a}, m, (n_nodes)
  std::vector<std::array<int, 2>> veins;   // indices into nodes, (n_veins)
};

struct WingSnapshot {
  std::string name;
  bool image = false;  // the mirror image (y -> -y) of wing `source`
  int source = 0;      // index of the real wing (itself when not an image)
  int n_chord = 0, n_span = 0, wake_rows = 0;
  std::vector<Vec3> corners;             // panel corners in {i}, (n_chord+1) x (n_span+1)
  std::vector<double> circulation;       // ring strengths, (n_chord x n_span), m^2/s; positive: lift of the
                                         // right wing in a +x freestream (images: the same sense, mirrored)
  std::vector<double> delta_cp;          // (n_chord x n_span): (p_lower - p_upper) / q_ref
  std::vector<double> deflection;        // (n_chord+1) x (n_span+1): elastic displacement of the corners
                                         // along the wing's normal (z_a), m; empty for a rigid wing
  WingPlacement placement;               // of {a} at this step (identity in files written before it)
  std::shared_ptr<const WingStructure> structure;  // null without a structure model
  std::vector<Vec3> node_displacement;   // of structure->nodes in {a}, (n_nodes), m: elastic (free wing) or
                                         // the prescribed twist; empty when the nodes stay at rest
  std::vector<Vec3> wake_nodes;          // in {i}, (wake_rows+1) x (n_span+1); row 0 is the shed row behind
                                         // the trailing edge, then the wake from newest to oldest
  std::vector<double> wake_circulation;  // (wake_rows x n_span), row 0 newest
  std::vector<Vec3> strip_suction;       // (n_span), N, in {i}: each chordwise strip's attached-flow
                                         // leading-edge suction; empty when the loads compute none
  WingLoads loads;
  std::vector<std::string> part_names;   // (n_parts): the wing's parts (AeroWing::parts), "(mirror)" added for
                                         // an image; empty when the wing is one part
  std::vector<WingLoads> part_loads;     // (n_parts): their shares of loads
};

struct AeroSnapshot {
  double time = 0;  // s
  int step = 0;
  std::vector<WingSnapshot> wings;  // the real wings, then (symmetric) their images in the same order
  ParticleField particles;          // of the particle wake (none for the other wake models), in {i}; with
                                    // mirror-image wings their images (mirror_images()) are in the flow too
  TotalLoads totals;
};

}  // namespace flapsim
