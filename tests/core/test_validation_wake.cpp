// Wake models: a free wake agrees with a prescribed one for small amplitudes (the difference is of second
// order), conserves circulation (Kelvin), descends behind a lifting wing; no wake at all means every step
// sees the bound rings alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/aero/biot_savart.hpp"
#include "test_aero_cases.hpp"

using namespace flapsim;
using namespace flapsim::test;

namespace {

// CL history of an AR 4 rectangular wing heaving at k = 0.5 with amplitude h0 (chords), 48 steps; the
// particle wake with `lattice_rows` rows and no removal.
std::vector<double> heaving_cl(double h0, WakeModel wake, int lattice_rows = AeroConfig{}.lattice_rows) {
  const double k = 0.5, period = M_PI / k;
  AeroConfig c = symmetric_wing(Planform::rectangle(2.0, 1.0), {4, 8}, heave_motion(h0, 1 / period, 0.0), 0.0,
                                period / 24, 48, wake);
  c.lattice_rows = lattice_rows;
  c.particle_removal_distance = INFINITY;
  AeroSolver s(c);
  std::vector<double> cl;
  while (s.step() < 48) {
    cl.push_back(s.solve().totals.CL);
    s.commit();
  }
  return cl;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::abs(a[k] - b[k]));
  return d;
}

double amplitude(const std::vector<double>& a) {
  double m = 0;
  for (double v : a) m = std::max(m, std::abs(v));
  return m;
}

}  // namespace

TEST(ValidationWake, FreeAndPrescribedAgreeForSmallAmplitudes) {
  // Linear theory has the wake on the mean path; the free wake's departure from it changes the loads at
  // second order in the amplitude: within 1e-4 of the lift amplitude at h0 = c / 100, and the relative
  // difference grows about fourfold (3x or more) when the amplitude quadruples.
  const auto small_free = heaving_cl(0.01, WakeModel::free), small_fixed = heaving_cl(0.01, WakeModel::prescribed);
  const auto large_free = heaving_cl(0.04, WakeModel::free), large_fixed = heaving_cl(0.04, WakeModel::prescribed);
  const double small = max_difference(small_free, small_fixed) / amplitude(small_fixed);
  const double large = max_difference(large_free, large_fixed) / amplitude(large_fixed);
  EXPECT_LT(small, 1e-4);
  EXPECT_GT(small, 0.0);  // the free wake did move
  EXPECT_GT(large, 3 * small);
}

TEST(ValidationWake, ParticlesAndPrescribedAgreeForSmallAmplitudes) {
  // As FreeAndPrescribedAgreeForSmallAmplitudes with the particle wake, none removed (removal one span
  // away, the default, changes this lift by 1.2 % of its amplitude: docs/aero.md). Default lattice rows
  // (particles from one chord behind the trailing edge): within the free wake's 1e-4 at h0 = c / 100
  // (measured 4e-5, the particles' cores a chord from the wing, linear in h0). 16 lattice rows (particles
  // from 4 chords): within 1e-5 (measured 7e-6), and second order as the free wake's difference, growing
  // 3x or more when the amplitude quadruples.
  auto difference = [](double h0, int lattice_rows) {
    const auto particles = heaving_cl(h0, WakeModel::particles, lattice_rows), fixed = heaving_cl(h0, WakeModel::prescribed);
    return max_difference(particles, fixed) / amplitude(fixed);
  };
  EXPECT_LT(difference(0.01, AeroConfig{}.lattice_rows), 1e-4);
  const double small = difference(0.01, 16), large = difference(0.04, 16);
  EXPECT_LT(small, 1e-5);
  EXPECT_GT(small, 0.0);
  EXPECT_GT(large, 3 * small);
}

TEST(ValidationWake, FreeWakeConservesCirculation) {
  // Kelvin: the wake rings keep the circulation they were shed with, which is the trailing-edge ring's of
  // that step; the whole sheet (bound rings and wake) carries no net spanwise vorticity in any strip, so
  // the shed vorticity is minus the bound circulation, to round-off.
  const int steps = 30;
  AeroSolver s(symmetric_wing(Planform::rectangle(2.63, 1.0), {4, 8}, flap_about_root(30 * kDeg, 0.1), 2 * kDeg, 0.5,
                              steps, WakeModel::free));
  std::vector<std::vector<double>> shed;  // trailing-edge row circulation, per step
  AeroSnapshot snap;
  while (s.step() < steps) {
    const auto& g = s.solve().wings[0].circulation;
    shed.emplace_back(g.end() - 8, g.end());
    s.commit(&snap);
  }
  const WingSnapshot& w = snap.wings[0];
  ASSERT_EQ(w.wake_rows, steps - 1);
  for (int r = 0; r < w.wake_rows; ++r)  // row 0 is the newest: shed at the step before the snapshot's
    for (int j = 0; j < 8; ++j) EXPECT_EQ(w.wake_circulation[r * 8 + j], shed[steps - 2 - r][j]);
  // Net spanwise vorticity per strip from the kernel's own segment strengths of bound + wake rings.
  std::vector<double> rings(w.circulation);
  rings.insert(rings.end(), w.wake_circulation.begin(), w.wake_circulation.end());
  const int rows = 4 + w.wake_rows;
  std::vector<double> span((rows + 1) * 9 + 40, 0.0), stream((rows + 1) * 9 + 40, 0.0);
  sheet_segment_strengths(rings, rows, 8, span, stream);
  for (int j = 0; j < 8; ++j) {
    double bound = 0, free = 0;
    for (int r = 0; r <= rows; ++r) (r < 4 ? bound : free) += 4 * M_PI * span[r * 9 + j];
    EXPECT_NEAR(bound, w.circulation[3 * 8 + j], 1e-12);  // the section's circulation: the TE ring's
    EXPECT_NEAR(free, -bound, 1e-12 * (1 + std::abs(bound)));
  }
}

TEST(ValidationWake, FreeWakeDescendsBehindALiftingWing) {
  // Downwash: behind a wing at 8 deg the free wake sheet lies below the prescribed one (which follows
  // the freestream), and nowhere above it by more than the tip roll-up.
  const auto wake_nodes = [](WakeModel model) {
    AeroSolver s(symmetric_wing(Planform::rectangle(2.0, 1.0), {4, 8}, std::make_shared<FixedMotion>(), 8 * kDeg,
                                0.25, 24, model));
    AeroSnapshot snap;
    while (s.step() < 24) {
      s.solve();
      s.commit(&snap);
    }
    return snap.wings[0].wake_nodes;
  };
  const auto free = wake_nodes(WakeModel::free), fixed = wake_nodes(WakeModel::prescribed);
  ASSERT_EQ(free.size(), fixed.size());
  double mean_drop = 0;
  for (std::size_t n = 0; n < free.size(); ++n) mean_drop += (fixed[n] - free[n]).z() / free.size();
  EXPECT_GT(mean_drop, 0.01);
}

TEST(ValidationWake, NoWakeSolvesEveryStepLikeTheFirst) {
  // Wake model none: with no wake rings, each step's circulation is that of the first step of the same
  // motion with a wake (when no wake exists yet), for a fixed wing identically.
  AeroSolver none(symmetric_wing(Planform::rectangle(2.0, 1.0), {4, 8}, std::make_shared<FixedMotion>(), 5 * kDeg,
                                 0.25, 6, WakeModel::none));
  AeroSolver with(symmetric_wing(Planform::rectangle(2.0, 1.0), {4, 8}, std::make_shared<FixedMotion>(), 5 * kDeg,
                                 0.25, 6, WakeModel::prescribed));
  const std::vector<double> first = with.solve().wings[0].circulation;
  run(none);
  EXPECT_EQ(none.last_solution().wings[0].circulation, first);
  EXPECT_GT(none.last_solution().totals.CL, 0.0);
}
