// summary.json's "particle_wake" (docs/outputs.md): the particle wake's settings, its particle count and
// the invariants of its field, total vorticity and linear impulse, with how far they drifted.
#pragma once

#include <nlohmann/json.hpp>

#include "core/aero/aero_solver.hpp"

namespace flapsim {

struct ParticleWakeReport {
  int lattice_rows = 0;
  double tree_theta = 0;
  double viscosity = 0;                      // m^2/s
  ParticleWakeSummary end;                   // after the last committed step
  int window_first_step = 0, window_last_step = 0;  // the statistics window (run_summary.hpp)
  Vec3 impulse_change = Vec3::Zero();        // linear impulse of the particles at the window's last step
                                             // minus at its first (snapshots), m^4/s
};

nlohmann::ordered_json particle_wake_json(const ParticleWakeReport& report);

}  // namespace flapsim
