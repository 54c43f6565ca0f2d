// Unsteady flat wings against classical 2-D theory (Wagner, Theodorsen, Garrick) in the large-aspect-ratio
// limit, and the finite-aspect-ratio trends of Katz & Plotkin (2001), sec. 13.12, Fig. 13.22.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <complex>
#include <functional>
#include <vector>

#include "core/aero/classical_theory.hpp"
#include "test_aero_cases.hpp"

using namespace flapsim;
using namespace flapsim::test;

namespace {

// The configuration as built, or changed by a test (the particle wake's settings).
using Adjust = std::function<void(AeroConfig&)>;

// CL(t) of a rectangular wing (chord 1, U = 1) started impulsively at 5 deg, prescribed wake (or as adjusted).
std::vector<double> impulsive_start(double aspect_ratio, int n_chord, int n_span, double dt, int steps,
                                    const Adjust& adjust = {}) {
  AeroConfig c = symmetric_wing(Planform::rectangle(aspect_ratio / 2, 1.0), {n_chord, n_span, Spacing::Uniform, Spacing::Cosine},
                                std::make_shared<FixedMotion>(), 5 * kDeg, dt, steps, WakeModel::prescribed);
  if (adjust) adjust(c);
  AeroSolver s(c);
  std::vector<double> cl;
  while (s.step() < steps) {
    cl.push_back(s.solve().totals.CL);
    s.commit();
  }
  return cl;
}

struct Harmonic {
  std::complex<double> CL;  // complex amplitude: CL(t) = Re(CL e^{i w t})
  double mean_thrust = 0;   // -F_x / (q S), the pressure loads with the leading-edge suction kept
  double mean_power = 0;    // power done on the air / (q S U)
  int particles = 0;        // of the particle wake at the end
};

// A nearly 2-D wing (AR 1e4 at the default half span) oscillating at reduced frequency k = omega b / U
// (b = 1/2), prescribed wake (or as adjusted); the last of `cycles` cycles, 40 steps each, is analysed.
constexpr double kNearly2dHalfSpan = 5000;  // AR 10^4
Harmonic oscillating(double k, std::shared_ptr<const Motion> motion, int n_chord, int cycles = 4,
                     double half_span = kNearly2dHalfSpan, const Adjust& adjust = {}) {
  const int per_cycle = 40;
  const double omega = 2 * k, period = 2 * M_PI / omega;
  AeroConfig c = symmetric_wing(Planform::rectangle(half_span, 1.0), {n_chord, 6, Spacing::Uniform, Spacing::Cosine},
                                std::move(motion), 0.0, period / per_cycle, per_cycle * cycles, WakeModel::prescribed);
  c.leading_edge = LeadingEdge::attached;  // the pressure loads with the suction: the thrust
  if (adjust) adjust(c);
  AeroSolver s(c);
  Harmonic h;
  const double qS = 0.5 * c.density * s.reference_area();
  while (s.step() < c.steps) {
    const AeroSolution& sol = s.solve();
    if (s.step() >= per_cycle * (cycles - 1)) {
      const double w = omega * sol.time;
      h.CL += sol.totals.CL * std::complex<double>(std::cos(w), -std::sin(w)) * (2.0 / per_cycle);
      h.mean_thrust -= sol.totals.force_i.x() / qS / per_cycle;
      h.mean_power += sol.totals.power / qS / per_cycle;
    }
    s.commit();
  }
  h.particles = s.particle_summary().particles;
  return h;
}

double phase_deg(std::complex<double> a, std::complex<double> b) { return std::arg(a / b) * 180 / M_PI; }

// The particle wake for the oscillating wing at reduced frequency k, set so that the 2-D limit stays one:
// the wake of the last cycle (40 rows, one wavelength pi c / k behind the wing, where the lift's phase is
// set) stays a lattice, and older rows become beads one wavelength apart along the span with cores of an
// eighth of it. A row of beads spaced h stands for its line at distances beyond h to exp(-2 pi) = 2e-3 of
// its field, and the cores, eight times smaller than the distance to the wing, leave that field as it is.
// At the panel spacing the particles would number 10^4 a row (docs/aero.md, "Vortex particles").
constexpr double kParticleHalfSpan = 100;  // AR 200: with beads a wavelength apart, 100 / wavelength a row
Adjust particle_far_wake(double k) {
  return [k](AeroConfig& c) {
    const double wavelength = M_PI / k;  // chords: U = c = 1, omega = 2 k
    c.wake = WakeModel::particles;
    c.lattice_rows = 40;
    c.particle_spacing = wavelength;
    c.particle_core = wavelength / 8;
  };
}

// One thread while it lives: the particle wake's sums give the same bits for any thread count, and on a
// shared machine a second thread mostly waits at the tree's barriers (ctest -j2 at load 13: 145 s a test
// on two threads, 4 s of CPU on one).
struct OneThread {
  const int saved = omp_get_max_threads();
  OneThread() { omp_set_num_threads(1); }
  ~OneThread() { omp_set_num_threads(saved); }
};

constexpr double kReducedFrequencies[] = {0.1, 0.25, 0.5, 1.0};
using WakeAt = std::function<Adjust(double k)>;  // a wake's settings at reduced frequency k; empty: prescribed

// Plunge z = h0 sin(w t), h0 = c / 10 (Theodorsen's h = -z, positive down), 12 chordwise panels, at each of
// kReducedFrequencies; returns the harmonics, in that order.
// Lift (Theodorsen, NACA Report 496): amplitude within 2 % and phase within 1 deg for k <= 0.25 (the
// long wake panels, U dt = 0.8 c at k = 0.1, cost about 1 %); 5 % and 2 deg up to k = 1, where the
// apparent-mass lift converges at first order in the chordwise panel size (docs/aero.md;
// ChordwiseConvergenceAtHighFrequency).
// Thrust (Garrick, NACA Report 567, with leading-edge suction): C_T = pi k^2 (h0/b)^2 (F^2 + G^2). The
// paper's pressure loads carry no suction, and a plunging flat plate's pressure force is normal to it,
// so it makes no thrust at all; the thrust compared is theirs with the leading-edge suction (the in-plane
// Kutta-Joukowski force on the spanwise bound segments) kept, LeadingEdge::attached: within 5 %.
// Power input (Garrick): C_P = pi k^2 (h0/b)^2 F, from the pressure loads (suction acts along the plate,
// normal to its motion, and does no work): within the lift's tolerance, 2 % / 5 %.
std::vector<Harmonic> heaving_against_theodorsen_and_garrick(double half_span, const WakeAt& wake = {}) {
  const double h0 = 0.1;
  std::vector<Harmonic> out;
  for (double k : kReducedFrequencies) {
    const Harmonic h = oscillating(k, heave_motion(h0, k / M_PI, 0.0), 12, 4, half_span, wake ? wake(k) : Adjust{});
    // z = h0 sin(w t) = Re(-i h0 e^{i w t}): h/b = i h0 / b.
    const std::complex<double> theory = theodorsen_lift(k, std::complex<double>(0, h0 / 0.5), 0.0, 0.0);
    const bool low = k <= 0.25;
    EXPECT_NEAR(std::abs(h.CL) / std::abs(theory), 1.0, low ? 0.02 : 0.05) << "k = " << k;
    EXPECT_NEAR(phase_deg(h.CL, theory), 0.0, low ? 1.0 : 2.0) << "k = " << k;
    const double ct = garrick_plunge_thrust(k, h0 / 0.5);
    const double cp = M_PI * k * k * (h0 / 0.5) * (h0 / 0.5) * theodorsen(k).real();
    EXPECT_NEAR(h.mean_thrust / ct, 1.0, 0.05) << "k = " << k;
    EXPECT_NEAR(h.mean_power / cp, 1.0, low ? 0.02 : 0.05) << "k = " << k;
    EXPECT_LT(h.mean_thrust, h.mean_power);  // propulsive efficiency below 1
    out.push_back(h);
  }
  return out;
}

// Pitch theta = 2 deg sin(w t) about the quarter chord (a = -1/2), 12 chordwise panels; lift against
// Theodorsen with the heaving tolerances.
std::vector<Harmonic> pitching_against_theodorsen(double half_span, const WakeAt& wake = {}) {
  const double th0 = 2 * kDeg;
  std::vector<Harmonic> out;
  for (double k : kReducedFrequencies) {
    const Harmonic h = oscillating(k, pitch_motion(th0, k / M_PI, 0.0, 0.25), 12, 4, half_span, wake ? wake(k) : Adjust{});
    const std::complex<double> theory = theodorsen_lift(k, 0.0, std::complex<double>(0, -th0), -0.5);
    const bool low = k <= 0.25;
    EXPECT_NEAR(std::abs(h.CL) / std::abs(theory), 1.0, low ? 0.02 : 0.05) << "k = " << k;
    EXPECT_NEAR(phase_deg(h.CL, theory), 0.0, low ? 1.0 : 2.0) << "k = " << k;
    out.push_back(h);
  }
  return out;
}

}  // namespace

TEST(ValidationUnsteady, ImpulsiveStartFollowsWagnerIn2D) {
  // AR 1000, 4 x 20 panels, U dt = c / 8. Lift from 2 to 10 chords travelled (s = 2 U t / c from 4 to 20)
  // against Jones' Wagner function times the 2-D lift 2 pi alpha: within 0.015 of the ratio. (The first
  // chord is the discrete start-up: the shed row then sits a fraction of a panel behind the trailing edge.)
  const double dt = 0.125;
  const auto cl = impulsive_start(1000, 4, 20, dt, 81);
  for (int k = 32; k <= 80; k += 8) {
    const double s = 2 * k * dt;
    EXPECT_NEAR(cl[k] / (2 * M_PI * 5 * kDeg), wagner_jones(s), 0.015) << "s = " << s;
  }
}

TEST(ValidationUnsteady, LowerAspectRatiosSettleFasterFromAHigherStart) {
  // Katz & Plotkin Fig. 13.22: after an impulsive start, a low-aspect-ratio wing reaches its steady lift
  // sooner, and its lift right after the start is a larger fraction of the steady value.
  const double dt = 0.25;
  const int steps = 161;  // 40 chords travelled
  double previous_start = 2, previous_settled = 2, previous_final = 0;
  for (double ar : {4.0, 8.0, 12.0, 20.0}) {
    const auto cl = impulsive_start(ar, 4, 12, dt, steps);
    const double final_cl = cl.back();
    const double start = cl[1] / final_cl;      // one step after the start
    const double settled = cl[20] / final_cl;   // 5 chords travelled
    EXPECT_LT(start, previous_start) << "AR " << ar;
    EXPECT_LT(settled, previous_settled) << "AR " << ar;
    EXPECT_GT(final_cl, previous_final) << "AR " << ar;
    EXPECT_GT(start, 0.5);  // above the 2-D value Phi(0) = 1/2
    previous_start = start;
    previous_settled = settled;
    previous_final = final_cl;
  }
  EXPECT_LT(previous_settled, 0.95);  // AR 20 is still well short of steady after 5 chords
}

TEST(ValidationUnsteady, HeavingLiftThrustAndPowerAgainstTheodorsenAndGarrick) {
  heaving_against_theodorsen_and_garrick(kNearly2dHalfSpan);
}

TEST(ValidationUnsteady, PitchingLiftAgainstTheodorsen) { pitching_against_theodorsen(kNearly2dHalfSpan); }

TEST(ValidationUnsteady, ChordwiseConvergenceAtHighFrequency) {
  // k = 1 heave: the lift amplitude error against Theodorsen shrinks as the chordwise panels refine.
  const double h0 = 0.1, k = 1.0;
  const std::complex<double> theory = theodorsen_lift(k, std::complex<double>(0, h0 / 0.5), 0.0, 0.0);
  double previous = 1;
  for (int n : {4, 8, 16}) {
    const double error = std::abs(std::abs(oscillating(k, heave_motion(h0, k / M_PI, 0.0), n).CL) / std::abs(theory) - 1);
    EXPECT_LT(error, 0.75 * previous) << n << " chordwise panels";
    previous = error;
  }
  EXPECT_LT(previous, 0.03);
}

TEST(ValidationUnsteady, ClassicalFunctionsMatchTheirTables) {
  // Theodorsen's C(k) = F + iG as tabulated in the aeroelasticity texts (e.g. Bisplinghoff, Ashley &
  // Halfman, Aeroelasticity, 1955), to 4 decimals; limits C(0) = 1, C(oo) = 1/2. Wagner (Jones): Phi(0) =
  // 1/2, Phi(oo) = 1.
  const struct {
    double k, F, G;
  } table[] = {{0.1, 0.8319, -0.1723}, {0.5, 0.5979, -0.1507}, {1.0, 0.5394, -0.1003}};
  for (const auto& row : table) {
    EXPECT_NEAR(theodorsen(row.k).real(), row.F, 1e-4) << row.k;
    EXPECT_NEAR(theodorsen(row.k).imag(), row.G, 1e-4) << row.k;
  }
  EXPECT_EQ(theodorsen(0.0), std::complex<double>(1.0, 0.0));
  EXPECT_NEAR(theodorsen(200.0).real(), 0.5, 1e-3);
  EXPECT_NEAR(wagner_jones(0.0), 0.5, 1e-15);
  EXPECT_NEAR(wagner_jones(1e3), 1.0, 1e-15);
}

TEST(ValidationUnsteady, WagnerWithTheParticleWake) {
  // As ImpulsiveStartFollowsWagnerIn2D (same tolerance, 0.015 of Jones' Wagner function from 4 to 20
  // chords travelled) with the wake older than 3 chords (24 rows) particles. The wing spans 1000 chords:
  // particles at the default spacing (the panel) would number 10^5 per row, so the spanwise lines become
  // beads 8 chords apart with cores of one chord, which stand for their lines' far field only roughly; the
  // lift they add after 3 chords is a small part of Wagner's, which is what this checks.
  const double dt = 0.125;
  const auto cl = impulsive_start(1000, 4, 20, dt, 81, [](AeroConfig& c) {
    c.wake = WakeModel::particles;
    c.lattice_rows = 24;
    c.particle_spacing = 8;
    c.particle_core = 1;
  });
  for (int k = 32; k <= 80; k += 8) {
    const double s = 2 * k * dt;
    EXPECT_NEAR(cl[k] / (2 * M_PI * 5 * kDeg), wagner_jones(s), 0.015) << "s = " << s;
  }
}

TEST(ValidationUnsteady, HeavingWithTheParticleWakeAgainstTheodorsenAndGarrick) {
  // As HeavingLiftThrustAndPowerAgainstTheodorsenAndGarrick (same motion, panels and tolerances) with the
  // wake older than one cycle particles (particle_far_wake) at AR 200, not 10^4: the prescribed wake's
  // ratios at AR 200 are within 0.3 % of those at 10^4 (lift 0.986, 0.985, 1.000, 1.035), and the
  // particle wake's within 0.3 % of those (docs/aero.md). The particles are the wake beyond one
  // wavelength: 3.1 chords at k = 1, 31 chords at k = 0.1.
  const OneThread one;
  for (const Harmonic& h : heaving_against_theodorsen_and_garrick(kParticleHalfSpan, particle_far_wake))
    EXPECT_GT(h.particles, 0);
}

TEST(ValidationUnsteady, PitchingWithTheParticleWakeAgainstTheodorsen) {
  // As PitchingLiftAgainstTheodorsen with the particle wake of the heaving test above.
  const OneThread one;
  for (const Harmonic& h : pitching_against_theodorsen(kParticleHalfSpan, particle_far_wake)) EXPECT_GT(h.particles, 0);
}
