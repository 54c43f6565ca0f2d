// Small vortex-lattice set-ups shared by the aerodynamics and validation tests.
#pragma once

#include <cmath>
#include <exception>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/aero/aero_solver.hpp"
#include "core/aero/trefftz.hpp"

namespace flapsim::test {

constexpr double kDeg = M_PI / 180.0;

// A mirror-symmetric wing (half span `half_span`, root chord `chord`) in a unit-speed stream.
inline AeroConfig symmetric_wing(const Planform& planform, LatticeSpec spec, std::shared_ptr<const Motion> motion,
                                 double alpha, double dt, int steps, WakeModel wake) {
  AeroConfig c;
  c.wings.push_back({"wing", make_lattice(planform, spec), std::move(motion)});
  c.symmetric = true;
  c.freestream = {1.0, alpha, 0.0};
  c.density = 1.0;
  c.dt = dt;
  c.steps = steps;
  c.wake = wake;
  c.core_radius = default_core_radius(c.wings[0].lattice);
  return c;
}

// Runs every step; returns the solver for inspection.
// Trefftz-plane induced drag (N) of a symmetric solution of one wing: the trailing-edge row's circulation
// over the full span, the image mirrored.
inline double symmetric_trefftz_drag(const AeroSolution& s, double density) {
  const Lattice& l = s.wings[0].lattice;
  const auto& g = s.wings[0].circulation;
  const int nc = l.n_chord, ns = l.n_span;
  std::vector<double> y, gamma;
  for (int j = ns; j >= 1; --j) y.push_back(-l.ring_corners[l.node(nc, j)].y());
  for (int j = 0; j <= ns; ++j) y.push_back(l.ring_corners[l.node(nc, j)].y());
  for (int j = ns - 1; j >= 0; --j) gamma.push_back(g[l.panel(nc - 1, j)]);
  for (int j = 0; j < ns; ++j) gamma.push_back(g[l.panel(nc - 1, j)]);
  return trefftz_induced_drag(y, gamma, density);
}

inline void run(AeroSolver& solver) {
  while (solver.step() < solver.config().steps) {
    solver.solve();
    solver.commit();
  }
}

// The flapping plate of the peer case (bench/bench_peer_case.cpp), scaled: chord 1, half span `half_span`.
inline std::shared_ptr<const Motion> flap_about_root(double amplitude, double frequency) {
  return std::make_shared<RootAngleMotion>(
      RootAngleMotion::Angles{constant_signal(0.0), constant_signal(0.0), sine_signal(amplitude, frequency, 0.0)});
}

// The peer case's shape at unit chord and speed: AR 2 x 2.63, 30 deg flap, reduced frequency ~0.3.
inline AeroConfig flapping_plate(int steps, WakeModel wake) {
  return symmetric_wing(Planform::rectangle(2.63, 1.0), {4, 8}, flap_about_root(30 * kDeg, 0.1), 0.0, 0.5, steps,
                        wake);
}

// The message of what f throws; empty if it throws nothing.
inline std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace flapsim::test
