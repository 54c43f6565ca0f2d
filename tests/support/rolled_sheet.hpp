// A rolled-up trailing vortex sheet of vortex particles, the test field of the tree code
// (tests/core/test_validation_particles.cpp, bench/bench_particle_tree.cpp): the wake of an elliptically
// loaded wing of span 2 (Gamma(eta) = sqrt(1 - eta^2), |eta| <= 1), `stations` cross-sections along x in
// [0, 2], each with `per_half` particles on either half. Station point s = 1 - |eta| of a half lies on a
// spiral about its tip vortex at (x, +-0.8, 0): radius 0.8 s^(2/3), wound by pi (0.3 + x / 2) (s^(-1/3) - 1),
// which winds tighter towards the tips and further downstream. Particles carry the trailing vorticity
// between neighbouring points, (Gamma(eta_k) - Gamma(eta_k+1)) dx along x, plus a fifth of it across the
// spiral (so that the stretching term is not zero), with a core of 1.3 dx.
#pragma once

#include <cmath>

#include "core/aero/particles/particle_field.hpp"

namespace flapsim::test {

inline ParticleField rolled_sheet(int stations, int per_half) {
  ParticleField f;
  const double length = 2.0, dx = length / stations;
  auto gamma = [](double eta) { return std::sqrt(std::max(0.0, 1 - eta * eta)); };
  for (int i = 0; i < stations; ++i) {
    const double x = (i + 0.5) * dx, winding = M_PI * (0.3 + x / length);
    for (int side : {1, -1})
      for (int k = 0; k < per_half; ++k) {
        const double eta0 = double(k) / per_half, eta1 = double(k + 1) / per_half;
        const double s = 1 - 0.5 * (eta0 + eta1);
        const double radius = 0.8 * std::pow(s, 2.0 / 3.0), angle = winding * (std::pow(s, -1.0 / 3.0) - 1);
        const Vec3 position(x, side * (0.8 - radius * std::cos(angle)), radius * std::sin(angle));
        const double trailing = side * (gamma(eta0) - gamma(eta1)) * dx;
        f.add(position, trailing * Vec3(1, 0.2 * std::sin(angle), 0.2 * std::cos(angle)), 1.3 * dx);
      }
  }
  return f;
}

}  // namespace flapsim::test
