// The particle wake in the solver (wake model particles): it continues the lattice wake, gives the same bits
// for any thread count, reports a blow-up where it happens leaving the state as it was, checks its
// settings, removes particles far from the wings; and the lattice wake's growing viscous cores.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <string>

#include "core/aero/biot_savart.hpp"
#include "core/common/errors.hpp"
#include "test_aero_cases.hpp"

using namespace flapsim;
using namespace flapsim::test;

namespace {

AeroConfig steady_wing(int steps, WakeModel wake) {
  return symmetric_wing(Planform::rectangle(2.0, 1.0), {4, 8}, std::make_shared<FixedMotion>(), 5 * kDeg, 0.25, steps,
                        wake);
}

}  // namespace

TEST(ParticleWake, ContinuesTheLatticeWake) {
  // A wing at 5 deg started impulsively, 40 steps (10 chords): 4 lattice rows, then particles, none removed.
  // The lift after 2.5 and 10 chords within 1 % of the free lattice wake's (the near wake, which sets the
  // downwash, is the same; the particles replace the far one), the particles continuing the rows as they
  // leave.
  AeroConfig c = steady_wing(40, WakeModel::particles);
  c.particle_removal_distance = INFINITY;
  AeroSolver free(steady_wing(40, WakeModel::free)), particles(c);
  std::vector<double> cl_free, cl_particles;
  for (int k = 0; k < 40; ++k) {
    cl_free.push_back(free.solve().totals.CL);
    free.commit();
    cl_particles.push_back(particles.solve().totals.CL);
    particles.commit();
  }
  for (int k : {10, 39}) EXPECT_NEAR(cl_particles[k] / cl_free[k], 1.0, 0.01) << "step " << k;
  const ParticleWakeSummary s = particles.particle_summary();
  // Each converted row: 8 trailing lines (the joined root's cancels with its image) and 8 shed ones.
  EXPECT_EQ(s.particles, (40 - 4) * 16);
  EXPECT_EQ(particles.last_solution().wings.size(), 1u);
}

TEST(ParticleWake, LatticeRowsCoveringTheRunAreTheFreeWake) {
  // No row ever old enough to become particles: the free lattice wake, bit for bit.
  AeroConfig c = flapping_plate(12, WakeModel::particles);
  c.lattice_rows = 12;
  AeroSolver particles(c), free(flapping_plate(12, WakeModel::free));
  run(particles);
  run(free);
  for (int k = 0; k < 12; ++k) EXPECT_EQ(particles.history()[k].totals.force_i, free.history()[k].totals.force_i);
  EXPECT_EQ(particles.particles().size(), 0);
}

TEST(ParticleWake, SameBitsForAnyThreadCount) {
  // 1, 2 and 3 threads: loads and particles memcmp-equal (the tree sums are per target, in a fixed order).
  const int saved = omp_get_max_threads();
  std::vector<std::vector<double>> lift, x, alpha;
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    AeroSolver s(flapping_plate(24, WakeModel::particles));
    run(s);
    std::vector<double> l;
    for (const StepRecord& r : s.history()) l.push_back(r.totals.lift);
    lift.push_back(l);
    x.push_back(s.particles().x);
    alpha.push_back(s.particles().az);
  }
  omp_set_num_threads(saved);
  ASSERT_GT(x[0].size(), 100u);
  for (int r = 1; r < 3; ++r) {
    EXPECT_EQ(std::memcmp(lift[0].data(), lift[r].data(), lift[0].size() * sizeof(double)), 0);
    ASSERT_EQ(x[0].size(), x[r].size());
    EXPECT_EQ(std::memcmp(x[0].data(), x[r].data(), x[0].size() * sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(alpha[0].data(), alpha[r].data(), alpha[0].size() * sizeof(double)), 0);
  }
}

// At rest until t_kick, then plunging at 10^4 U: a blow-up of the wake the step it starts.
class KickedMotion final : public Motion {
 public:
  explicit KickedMotion(double t_kick) : t_kick_(t_kick) {}
  WingPose pose(double t) const override {
    WingPose p;
    if (t >= t_kick_) p.velocity = Vec3(0, 0, -1e4);
    return p;
  }
  double period() const override { return INFINITY; }

 private:
  double t_kick_;
};

TEST(ParticleWake, BlowUpIsReportedAndLeavesTheState) {
  // The kick at step 8, when there are particles: NumericalError at that commit naming the step, and the
  // particles, the step count and the history as before it (results so far kept).
  AeroConfig c = symmetric_wing(Planform::rectangle(2.0, 1.0), {4, 8}, std::make_shared<KickedMotion>(8 * 0.25),
                                5 * kDeg, 0.25, 12, WakeModel::particles);
  c.lattice_rows = 2;
  AeroSolver s(c);
  for (int k = 0; k < 8; ++k) {
    s.solve();
    s.commit();
  }
  ASSERT_GT(s.particles().size(), 0);
  const ParticleField before = s.particles();
  s.solve();
  const std::string m = message_of([&] { s.commit(); });
  EXPECT_NE(m.find("step 8"), std::string::npos) << m;
  EXPECT_NE(m.find("blow-up"), std::string::npos) << m;
  EXPECT_EQ(s.step(), 8);
  EXPECT_EQ(s.history().size(), 8u);
  EXPECT_EQ(s.particles().x, before.x);
  EXPECT_EQ(s.particles().az, before.az);
  EXPECT_EQ(s.particles().sigma, before.sigma);
}

TEST(ParticleWake, NonFiniteRatesAreABlowUp) {
  // A particle at a NaN position: its rates are not finite, which compute_rates() reports as NaN (the
  // solver then throws NumericalError naming the step).
  ParticleWake wake({0.5, 0.0, false});
  wake.add_segment(Vec3(0, 0, 0), Vec3(0, 1, 0), 1.0, 1.0, 0.1);
  EXPECT_TRUE(std::isfinite(wake.compute_rates({})));
  wake.add_segment(Vec3(std::nan(""), 0, 0), Vec3(0, 1, 0), 1.0, 1.0, 0.1);
  EXPECT_TRUE(std::isnan(wake.compute_rates({})));
}

TEST(ParticleWake, ChecksItsSettings) {
  for (auto [key, change] : std::vector<std::pair<std::string, std::function<void(AeroConfig&)>>>{
           {"lattice_rows", [](AeroConfig& c) { c.lattice_rows = 0; }},
           {"viscosity", [](AeroConfig& c) { c.viscosity = -1e-5; }},
           {"viscosity", [](AeroConfig& c) { c.viscosity = std::nan(""); }},
           {"tree_theta", [](AeroConfig& c) { c.tree_theta = 0; }},
           {"tree_theta", [](AeroConfig& c) { c.tree_theta = 1.5; }},
           {"particle_spacing", [](AeroConfig& c) { c.particle_spacing = -1; }},
           {"particle_core", [](AeroConfig& c) { c.particle_core = -1; }},
           {"particle_removal_distance", [](AeroConfig& c) { c.particle_removal_distance = -1; }},
           {"core_growth_factor", [](AeroConfig& c) { c.core_growth_factor = 0; }}}) {
    AeroConfig c = flapping_plate(3, WakeModel::particles);
    change(c);
    const std::string m = message_of([&] { AeroSolver s(c); });
    EXPECT_NE(m.find("[aero] " + key), std::string::npos) << m;
  }
}

TEST(ParticleWake, RemovesParticlesFarFromTheWings) {
  // A removal distance of 3 chords: no particle stays farther than that from the wing's (or the image's)
  // box, and the particles count what they lost in their vorticity budget.
  AeroConfig c = steady_wing(60, WakeModel::particles);
  c.particle_removal_distance = 3.0;
  AeroSolver s(c);
  run(s);
  const ParticleField& f = s.particles();
  ASSERT_GT(f.size(), 0);
  double farthest = 0;
  for (double x : f.x) farthest = std::max(farthest, x);
  const double trailing_edge = 1.0 + 0.25 * 0.25;  // chord 1, the shed row behind it
  EXPECT_LT(farthest, trailing_edge + 3.0 + 0.5);
  EXPECT_LT(f.size(), (60 - 4) * 16);  // some went
}

TEST(CoreGrowth, WakeCoresGrowAsSquire) {
  // r_c^2 = r_0^2 + 4 a nu t for a wake line of age t (Squire 1965, a = 1.25643 after Lamb-Oseen); the shed
  // row keeps the bound core, and without core_growth every line the wake core.
  AeroConfig c = steady_wing(10, WakeModel::free);
  c.core_growth = true;
  c.viscosity = 1e-3;
  AeroSolver s(c);
  const double r0 = s.config().wake_core_radius;
  EXPECT_EQ(s.wake_line_core_radius(0), s.config().core_radius);
  for (double line : {1.0, 2.5, 8.0})
    EXPECT_NEAR(s.wake_line_core_radius(line), std::sqrt(r0 * r0 + 4 * 1.25643 * 1e-3 * line * 0.25), 1e-15);
  c.core_growth = false;
  EXPECT_EQ(AeroSolver(c).wake_line_core_radius(8.0), r0);
}

TEST(CoreGrowth, SheetKernelTakesEachSegmentsCore) {
  // A sheet whose segments carry their own cut-offs against the plain sum of its segments, each with its own
  // core (Katz & Plotkin eq. 10.115 with the Rankine cut-off): within 1e-13; equal cores give the same bits as
  // the sheet's single core.
  const int rows = 2, cols = 3, cols1 = cols + 1, nodes = (rows + 1) * cols1, padded = nodes + kernel_padding(cols);
  std::vector<double> x(padded, 0), y(padded, 0), z(padded, 0), span(padded, 0), stream(padded, 0);
  std::vector<double> span_core2(padded, 0), stream_core2(padded, 0);
  for (int r = 0; r <= rows; ++r)
    for (int j = 0; j <= cols; ++j) {
      const int k = r * cols1 + j;
      x[k] = 0.3 * r;
      y[k] = 0.25 * j;
      z[k] = 0.02 * r * j;
    }
  const std::vector<double> gamma = {1.0, 0.8, 0.5, 0.9, 0.7, 0.4};
  sheet_segment_strengths(gamma, rows, cols, span, stream);
  for (int k = 0; k < nodes; ++k) {
    span_core2[k] = std::pow(0.01 + 0.02 * (k / cols1), 2);
    stream_core2[k] = std::pow(0.015 + 0.02 * (k / cols1), 2);
  }
  SheetView v{rows, cols, x.data(), y.data(), z.data(), span.data(), stream.data(), 0.01};
  v.span_core2 = span_core2.data();
  v.stream_core2 = stream_core2.data();
  const std::vector<Vec3> targets = {{0.15, 0.1, 0.005}, {0.35, 0.5, 0.03}, {0.6, 0.76, 0.0}};
  std::vector<Vec3> u(targets.size(), Vec3::Zero());
  BiotSavart bs;
  bs.add(std::span<const SheetView>(&v, 1), targets, Images::none, u);
  auto node = [&](int k) { return Vec3(x[k], y[k], z[k]); };
  for (std::size_t t = 0; t < targets.size(); ++t) {
    Vec3 ref = Vec3::Zero();
    for (int k = 0; k + 1 < nodes; ++k)
      if (span[k] != 0) ref += segment_velocity(node(k), node(k + 1), 4 * M_PI * span[k], targets[t], std::sqrt(span_core2[k]));
    for (int k = 0; k < rows * cols1; ++k)
      ref += segment_velocity(node(k), node(k + cols1), 4 * M_PI * stream[k], targets[t], std::sqrt(stream_core2[k]));
    EXPECT_LT((u[t] - ref).norm(), 1e-13 * ref.norm()) << t;
  }
  std::fill(span_core2.begin(), span_core2.begin() + nodes, 0.01 * 0.01);
  std::fill(stream_core2.begin(), stream_core2.begin() + nodes, 0.01 * 0.01);
  SheetView uniform = v;
  uniform.span_core2 = uniform.stream_core2 = nullptr;
  std::vector<Vec3> a(targets.size(), Vec3::Zero()), b(targets.size(), Vec3::Zero());
  bs.add(std::span<const SheetView>(&v, 1), targets, Images::none, a);
  bs.add(std::span<const SheetView>(&uniform, 1), targets, Images::none, b);
  EXPECT_EQ(a, b);
}
