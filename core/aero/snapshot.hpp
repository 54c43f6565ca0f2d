// The aerodynamic state at one step as plain arrays: what the renderer draws and the writers write.
#pragma once

#include <string>
#include <vector>

#include "core/aero/loads.hpp"
#include "core/common/types.hpp"

namespace flapsim {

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
  std::vector<Vec3> wake_nodes;          // in {i}, (wake_rows+1) x (n_span+1); row 0 is the shed row behind
                                         // the trailing edge, then the wake from newest to oldest
  std::vector<double> wake_circulation;  // (wake_rows x n_span), row 0 newest
  WingLoads loads;
};

struct AeroSnapshot {
  double time = 0;  // s
  int step = 0;
  std::vector<WingSnapshot> wings;  // the real wings, then (symmetric) their images in the same order
  TotalLoads totals;
};

}  // namespace flapsim
