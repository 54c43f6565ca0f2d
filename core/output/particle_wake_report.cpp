#include "core/output/particle_wake_report.hpp"

namespace flapsim {

nlohmann::ordered_json particle_wake_json(const ParticleWakeReport& r) {
  using json = nlohmann::ordered_json;
  const auto vec = [](const Vec3& v) { return json::array({v.x() + 0.0, v.y() + 0.0, v.z() + 0.0}); };  // no -0
  return {{"particles", r.end.particles},
          {"lattice_rows", r.lattice_rows},
          {"tree_theta", r.tree_theta},
          {"viscosity", r.viscosity},
          {"total_vorticity", vec(r.end.total_vorticity)},
          {"vorticity_drift", vec(r.end.vorticity_drift)},
          {"linear_impulse", vec(r.end.linear_impulse)},
          {"impulse_change", {{"first_step", r.window_first_step},
                              {"last_step", r.window_last_step},
                              {"value", vec(r.impulse_change)}}},
          {"pair_evaluations", r.end.pair_evaluations},
          {"cell_evaluations", r.end.cell_evaluations}};
}

}  // namespace flapsim
