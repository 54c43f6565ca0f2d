// Several wings in one flow, the vortex loads on a mirror pair, hover (no freestream), and the defaults and
// reproducibility of the loads models.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/aero/reference_speed.hpp"
#include "core/common/errors.hpp"
#include "test_aero_cases.hpp"

using namespace flapsim;
using namespace flapsim::test;

namespace {

// A tapered, swept, twisted wing with dihedral: half span 2, root chord 1, tip chord 0.6.
Lattice cranked_wing() {
  const SectionedWing w({{0, 0, 0, 1.0, 2 * kDeg}, {2, 0.3, 0.1, 0.6, -1 * kDeg}}, CamberLine::naca("naca2412", "test"),
                        "test wing");
  return make_lattice(w, {4, 8, Spacing::Uniform, Spacing::Cosine});
}

// A wing held still with its root hinge at `root` ({a} parallel to {i}).
std::shared_ptr<const Motion> held_at(const Vec3& root) {
  return std::make_shared<RootAngleMotion>(
      RootAngleMotion::Angles{constant_signal(0), constant_signal(0), constant_signal(0)}, root);
}

// Steady flow at 4 deg past the given wings (each with its mirror image), vortex loads: the last solve.
AeroSolution steady_flow(const std::vector<Vec3>& roots) {
  AeroConfig c;
  for (std::size_t k = 0; k < roots.size(); ++k)
    c.wings.push_back({"wing " + std::to_string(k), cranked_wing(), held_at(roots[k])});
  c.symmetric = true;
  c.freestream = {1.0, 4 * kDeg, 0.0};
  c.density = 1.0;
  c.dt = 2.0;
  c.steps = 20;
  c.wake = WakeModel::prescribed;
  c.loads = LoadsModel::vortex;
  AeroSolver s(c);
  for (int k = 0; k + 1 < c.steps; ++k) {
    s.solve();
    s.commit();
  }
  return s.solve();
}

double relative_difference(const Vec3& a, const Vec3& b) { return (a - b).norm() / b.norm(); }

}  // namespace

TEST(SeveralWings, CopiesFarApartEachGiveTheLoneWingsForces) {
  // Two copies 1000 spans apart, one above the other (each with its image, its root on the mirror plane):
  // each one's force and moment about its hinge within 0.5 % of the lone wing's (the other copy induces
  // velocities of order 1e-6 of U there).
  const AeroSolution lone = steady_flow({Vec3::Zero()});
  const AeroSolution pair = steady_flow({Vec3::Zero(), Vec3(0, 0, 4000)});
  for (int w = 0; w < 2; ++w) {
    EXPECT_LT(relative_difference(pair.wings[w].loads.force_i, lone.wings[0].loads.force_i), 0.005) << w;
    EXPECT_LT(relative_difference(pair.wings[w].loads.moment_i, lone.wings[0].loads.moment_i), 0.005) << w;
  }
  EXPECT_LT(relative_difference(pair.totals.force_i, 2 * lone.totals.force_i), 0.005);
}

TEST(SeveralWings, ATandemPairInteracts) {
  // The second wing 2.5 root chords behind the first and 0.3 below: in its downwash it lifts less, and the
  // first, in the second's upwash, more; both by more than 2 % of the lone wing's lift.
  const AeroSolution lone = steady_flow({Vec3::Zero()});
  const AeroSolution tandem = steady_flow({Vec3::Zero(), Vec3(2.5, 0, -0.3)});
  const double lift = lone.wings[0].loads.lift;
  EXPECT_GT(tandem.wings[0].loads.lift, 1.02 * lift);
  EXPECT_LT(tandem.wings[1].loads.lift, 0.98 * lift);
}

namespace {

// A wing flapping about its root hinge at `hinge` (30 deg at 0.1 Hz: reduced frequency about 0.3).
std::shared_ptr<const Motion> flapping_at(const Vec3& hinge, double amplitude) {
  return std::make_shared<RootAngleMotion>(
      RootAngleMotion::Angles{constant_signal(0.0), constant_signal(0.0), sine_signal(amplitude, 0.1, 0.0)}, hinge);
}

// The symmetric run of the cranked wing hinged at `hinge` against the same wing and an explicit left
// wing (the mirrored lattice, hinged at the mirrored point, flapping the other way), vortex loads with
// Polhamus' vortex lift: the same flow, so the same forces, power and per-strip suction (mirrored), to 1e-9.
void expect_image_is_an_explicit_left_wing(const Vec3& hinge, bool root_joined) {
  AeroConfig sym;
  sym.wings.push_back({"right", cranked_wing(), flapping_at(hinge, 30 * kDeg)});
  sym.symmetric = true;
  sym.root_joined = root_joined;
  sym.freestream = {1.0, 3 * kDeg, 0.0};
  sym.density = 1.0;
  sym.dt = 0.5;
  sym.steps = 8;
  sym.loads = LoadsModel::vortex;
  sym.leading_edge = LeadingEdge::polhamus;
  AeroConfig pair = sym;
  pair.symmetric = false;
  Lattice left = sym.wings[0].lattice;
  for (Vec3& c : left.corners) c.y() = -c.y();
  update_lattice_geometry(left);
  pair.wings.push_back({"left", left, flapping_at(Vec3(hinge.x(), -hinge.y(), hinge.z()), -30 * kDeg)});
  AeroSolver a(sym), b(pair);
  const Mat3 M = Vec3(1, -1, 1).asDiagonal();
  for (int k = 0; k < sym.steps; ++k) {
    const AeroSolution& sa = a.solve();
    const AeroSolution& sb = b.solve();
    EXPECT_LT(relative_difference(sb.totals.force_i, sa.totals.force_i), 1e-9) << "step " << k;
    EXPECT_LT(relative_difference(sb.totals.moment_i, sa.totals.moment_i), 1e-9) << "step " << k;
    EXPECT_NEAR(sb.totals.power, sa.totals.power, 1e-9 * std::abs(sa.totals.power));
    for (int j = 0; j < sa.wings[0].lattice.n_span; ++j)
      EXPECT_LT((sb.wings[1].strip_suction[j] - M * sa.wings[0].strip_suction[j]).norm(),
                1e-9 * sa.wings[0].strip_suction[j].norm() + 1e-15);
    a.commit();
    b.commit();
  }
  EXPECT_GT(a.history().back().totals.lift, 0);
}

}  // namespace

TEST(SeveralWings, MirrorImageEqualsAnExplicitLeftWingWithVortexLoads) {
  // A flapping cranked wing (taper, sweep, dihedral, twist, camber). Hinged on the mirror plane, with the
  // root edge declared free (root_joined = false), as the explicit pair's root edges are.
  expect_image_is_an_explicit_left_wing(Vec3::Zero(), false);
  // Hinged half a span out: its root edge is free whatever root_joined says.
  expect_image_is_an_explicit_left_wing(Vec3(0.0, 1.0, 0.0), true);
}

TEST(Hover, AFlappingWingWithoutFreestreamConvergesOverBeats) {
  // Hover: no freestream. The wing sweeps in a horizontal stroke plane (psi = 60 deg cos, starting at rest
  // at the stroke's end) and turns about its span so that its leading edge leads both ways: 40 deg nose
  // up on the forward stroke, 140 deg (upside down, trailing edge still below) on the back stroke, upright
  // at the reversals (theta = 90 deg + 50 deg sin), so both half strokes lift. (Flipping the pitch sign
  // instead would put the shedding edge in front on the back stroke, where the lattice's Kutta condition
  // turns the lift down.) The reference speed is the mean tip speed, the free wake is shed and moved by
  // the wing's own flow, with a core of a third of the chord: the wing meets the wake it left every half
  // stroke, and with the default core (a quarter of the median panel) wake vortices pass control points
  // almost singular (beat 3 jumps by half). The beat-mean vertical force is positive and settles as the
  // downwash builds up: after the first beat the change from beat to beat falls below 3 %.
  // (Beyond about five beats this undamped lattice wake turns chaotic: docs/aero.md.)
  const double f = 1.0;
  AeroConfig c;
  c.wings.push_back({"wing", make_lattice(Planform::rectangle(1.0, 0.3), {3, 6}),
                     std::make_shared<RootAngleMotion>(RootAngleMotion::Angles{
                         sine_signal(60 * kDeg, f, M_PI / 2),
                         std::make_shared<FourierSignal>(f, 90 * kDeg, std::vector<double>{0.0}, std::vector<double>{50 * kDeg}),
                         constant_signal(0.0)})});
  c.symmetric = true;
  c.density = 1.0;
  const int per_beat = 20, beats = 4;
  c.dt = 1 / (f * per_beat);
  c.steps = per_beat * beats;
  c.wake = WakeModel::free;
  c.wake_core_radius = 0.1;
  c.reference_speed = mean_tip_speed(c.wings[0]);
  AeroSolver s(c);
  std::vector<double> beat_mean(beats, 0.0);
  while (s.step() < c.steps) {
    const double fz = s.solve().totals.force_i.z();
    ASSERT_TRUE(std::isfinite(fz));
    beat_mean[s.step() / per_beat] += fz / per_beat;
    s.commit();
  }
  for (int k = 0; k < beats; ++k) EXPECT_GT(beat_mean[k], 0) << "beat " << k + 1;
  for (int k = 2; k < beats; ++k) {
    EXPECT_LT(std::abs(beat_mean[k] - beat_mean[k - 1]), 0.03 * beat_mean[k]) << "beat " << k + 1;
    EXPECT_LT(std::abs(beat_mean[k] - beat_mean[k - 1]), 0.2 * std::abs(beat_mean[1] - beat_mean[0])) << "beat " << k + 1;
  }
}

TEST(Hover, TheReferenceSpeedNeedsAFlappingWing) {
  // A sinusoidal flap of amplitude phi0 about the root: the mean tip speed is (2 / pi) omega phi0 R, i.e.
  // Ellington's 2 Phi f R with the peak-to-peak amplitude Phi = 2 phi0.
  const AeroWing flapping{"wing", make_lattice(Planform::rectangle(2.0, 0.5), {2, 4}), flap_about_root(30 * kDeg, 2.0)};
  EXPECT_NEAR(mean_tip_speed(flapping) / (2 * (60 * kDeg) * 2.0 * 2.0), 1.0, 1e-4);
  const AeroWing still{"still", flapping.lattice, std::make_shared<FixedMotion>()};
  EXPECT_THROW(mean_tip_speed(still), InputError);
}

TEST(LoadsModel, TheLeadingEdgeDefaultsToTheModelsOwn) {
  // Pressure loads carry no suction (leading edge none): the suction is not computed. Vortex loads carry it
  // (attached): it is, one vector a strip.
  AeroConfig c = symmetric_wing(Planform::rectangle(2.0, 1.0), {4, 6}, std::make_shared<FixedMotion>(), 5 * kDeg, 0.5, 2,
                                WakeModel::prescribed);
  AeroSolver pressure(c);
  EXPECT_EQ(pressure.config().leading_edge, LeadingEdge::none);
  EXPECT_TRUE(pressure.solve().wings[0].strip_suction.empty());
  c.loads = LoadsModel::vortex;
  AeroSolver vortex(c);
  EXPECT_EQ(vortex.config().leading_edge, LeadingEdge::attached);
  const AeroSolution& s = vortex.solve();
  ASSERT_EQ(s.wings[0].strip_suction.size(), 6u);
  Vec3 sum = Vec3::Zero();
  for (const Vec3& v : s.wings[0].strip_suction) sum += v;
  EXPECT_LT((s.wings[0].loads.suction_i - sum).norm(), 1e-15);
  EXPECT_GT(sum.norm(), 0);
  EXPECT_STREQ(loads_model_name(LoadsModel::vortex), "vortex");
  EXPECT_STREQ(leading_edge_name(LeadingEdge::polhamus), "polhamus");
}

TEST(LoadsModel, VortexLoadsDoNotDependOnTheThreadCount) {
  // The same run on 1, 2 and 3 threads: the same forces and suction, bit for bit.
  const int saved = omp_get_max_threads();
  std::vector<AeroSolution> last;
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    AeroConfig c = symmetric_wing(Planform::rectangle(2.63, 1.0), {4, 8}, flap_about_root(30 * kDeg, 0.1), 2 * kDeg, 0.5,
                                  10, WakeModel::free);
    c.loads = LoadsModel::vortex;
    c.leading_edge = LeadingEdge::polhamus;
    AeroSolver s(c);
    for (int k = 0; k + 1 < c.steps; ++k) {
      s.solve();
      s.commit();
    }
    last.push_back(s.solve());
  }
  omp_set_num_threads(saved);
  for (int k = 1; k < 3; ++k) {
    EXPECT_EQ(last[k].totals.force_i, last[0].totals.force_i);
    EXPECT_EQ(last[k].totals.power, last[0].totals.power);
    EXPECT_EQ(last[k].wings[0].strip_suction, last[0].wings[0].strip_suction);
  }
}
