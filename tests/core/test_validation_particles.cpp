// The vortex particles and the tree code against closed forms: a thin ring's speed (Saffman's form, the
// constant of the Gaussian filament), Lamb-Oseen spreading, the invariants of an inviscid field (two
// leapfrogging rings), and the tree against the direct sum on a rolled-up sheet.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/aero/aero_config.hpp"
#include "core/aero/particles/particle_wake.hpp"
#include "tests/support/rolled_sheet.hpp"

using namespace flapsim;

namespace {

// A vortex ring of circulation gamma, radius R about the z axis through `centre`, tilted by `tilt` about
// the x axis: n particles of core sigma on one filament, alpha = gamma (2 pi R / n) along the tangent.
void add_ring(ParticleWake& wake, const Vec3& centre, double R, double gamma, double sigma, int n, double tilt = 0) {
  const Mat3 T = Eigen::AngleAxisd(tilt, Vec3::UnitX()).toRotationMatrix();
  for (int k = 0; k < n; ++k) {
    const double a = 2 * M_PI * k / n, b = 2 * M_PI * (k + 1) / n;
    const Vec3 p = centre + T * (R * Vec3(std::cos(a), std::sin(a), 0)), q = centre + T * (R * Vec3(std::cos(b), std::sin(b), 0));
    wake.add_segment(p, q, gamma, 2 * (q - p).norm(), sigma);  // one particle per segment
  }
}

void step(ParticleWake& wake, double dt) {
  wake.compute_rates({});
  wake.advance(Vec3::Zero(), dt);
}

double mean_z(const ParticleField& f) {
  double z = 0;
  for (double v : f.z) z += v / f.size();
  return z;
}

}  // namespace

TEST(ValidationParticles, ThinRingMovesAtTheFilamentSpeed) {
  // A ring of one filament of Gaussian blobs (R = 20 sigma, 252 particles: spacing sigma / 2) moves at
  // U = Gamma / (4 pi R) [ln(8 R / sigma) - C], C = 1 + (ln 2 - gamma_E) / 2 = 1.0580, Saffman's thin-ring form
  // (Vortex Dynamics 1992, sec. 11.2) with the constant of the filament (gaussian_blob.hpp): within 3 %
  // over 200 steps (a quarter radius; each step a quarter of the core's turnover Gamma dt / (2 pi sigma^2)).
  // Its radius stays within 0.1 %.
  const double R = 1, sigma = 0.05, gamma = 1;
  ParticleWake wake({0.5, 0.0, false});
  add_ring(wake, Vec3::Zero(), R, gamma, sigma, 252);
  const double U = gamma / (4 * M_PI * R) * (std::log(8 * R / sigma) - kRingConstant);
  const double dt = 0.25 * 2 * M_PI * sigma * sigma / gamma;
  const int steps = 200;
  for (int k = 0; k < steps; ++k) step(wake, dt);
  const ParticleField& f = wake.particles();
  EXPECT_NEAR(mean_z(f) / (U * steps * dt), 1.0, 0.03);
  EXPECT_GT(mean_z(f), 0.2 * R);
  for (int p = 0; p < f.size(); ++p) EXPECT_NEAR(std::hypot(f.x[p], f.y[p]), R, 1e-3 * R);
}

TEST(ValidationParticles, LambOseenVortexSpreadsExactly) {
  // A straight vortex of circulation 1 along z (a column of Gaussian blobs, 40 initial core radii long)
  // spreads by core spreading, d(sigma^2)/dt = 2 nu. Lamb-Oseen (Saffman 1992, sec. 1.6): omega =
  // Gamma / (pi a^2) exp(-r^2 / a^2), a^2 = a0^2 + 4 nu t, swirl peaking at r_c = 1.12091 a. After a^2 has
  // doubled: the peak vorticity (tree sum of the blobs) and r_c (the maximum of the tree's velocity on a
  // radial line at mid-length) within 2 % of these.
  const double a0 = 0.1, nu = 1e-3, length = 40 * a0, sigma0 = a0 / std::sqrt(2.0);
  const int layers = 160;
  ParticleWake wake({0.5, nu, false});
  wake.add_segment(Vec3(0, 0, -0.5 * length), Vec3(0, 0, 0.5 * length), 1.0, length / (layers - 0.5), sigma0);
  const double t_end = a0 * a0 / (4 * nu);
  const int steps = 20;
  for (int k = 0; k < steps; ++k) step(wake, t_end / steps);
  const double a2 = a0 * a0 + 4 * nu * t_end;

  const ParticleField& f = wake.particles();
  const BlobTree tree = build_blob_tree(f, 16);
  std::vector<double> x, y, z;
  for (int k = 0; k <= 200; ++k) {  // r from 0 to 4 a0 at mid-length
    x.push_back(4 * a0 * k / 200.0);
    y.push_back(0);
    z.push_back(0.01 * a0);
  }
  const TargetGroups groups = group_targets(x, y, z);
  const TreeTargets targets{x, y, z, &groups};
  std::vector<double> wx(x.size()), wy(x.size()), wz(x.size());
  add_vorticity(tree, targets, wx, wy, wz);
  InducedField u;
  u.assign(static_cast<int>(x.size()), false);
  add_induced(tree, targets, {0.5, false}, u);
  int peak = 0;
  for (std::size_t k = 0; k < x.size(); ++k)
    if (u.uy[k] > u.uy[peak]) peak = static_cast<int>(k);
  // The maximum by the parabola through the three samples around it.
  const double h = x[1] - x[0], ym = u.uy[peak - 1], y0 = u.uy[peak], yp = u.uy[peak + 1];
  const double r_c = x[peak] + 0.5 * h * (ym - yp) / (ym - 2 * y0 + yp);
  EXPECT_NEAR(wz[0] / (1.0 / (M_PI * a2)), 1.0, 0.02);
  EXPECT_NEAR(r_c / (1.12091 * std::sqrt(a2)), 1.0, 0.02);
  EXPECT_GT(std::sqrt(a2) / a0, 1.4);  // it did spread
}

TEST(ValidationParticles, InviscidFieldKeepsItsInvariants) {
  // Two coaxial vortex rings one radius apart leapfrog: the rear one shrinks and passes through the front
  // one, which widens. 320 particles (a tree of 16-particle leaves: the tree ignores the symmetry), inviscid,
  // 1000 steps of 0.005 R / U_ring, one pass: the total vorticity sum alpha stays within 1e-3 of
  // sum |alpha| and the linear impulse 1/2 sum x x alpha within 1e-3 of its magnitude (both conserved by the
  // Euler equations; Saffman 1992, sec. 3.2).
  const double R = 1, sigma = 0.15, gamma = 1;
  ParticleWake wake({0.5, 0.0, false});
  add_ring(wake, Vec3(0, 0, 0), R, gamma, sigma, 160);
  add_ring(wake, Vec3(0, 0, R), R, gamma, sigma, 160);
  const ParticleField& f = wake.particles();
  double scale = 0;
  for (int p = 0; p < f.size(); ++p) scale += f.strength(p).norm();
  const Vec3 omega0 = total_vorticity(f), impulse0 = linear_impulse(f);
  const double U = gamma / (4 * M_PI * R) * std::log(8 * R / sigma);
  double widest = 0, narrowest = 2 * R;
  for (int k = 0; k < 1000; ++k) {
    step(wake, 0.005 * R / U);
    for (int p : {0, 160}) {
      widest = std::max(widest, std::hypot(f.x[p], f.y[p]));
      narrowest = std::min(narrowest, std::hypot(f.x[p], f.y[p]));
    }
  }
  EXPECT_LT((total_vorticity(f) - omega0).norm(), 1e-3 * scale);
  EXPECT_LT((linear_impulse(f) - impulse0).norm(), 1e-3 * impulse0.norm());
  EXPECT_GT(widest, 1.2 * R);  // the rings did leapfrog
  EXPECT_LT(narrowest, 0.85 * R);
}

TEST(ValidationParticles, TreeMatchesTheDirectSumOnARolledSheet) {
  // 20 000 particles of a rolled-up trailing sheet (tests/support/rolled_sheet.hpp), the tree at the default
  // theta against the direct sum at every tenth particle: relative velocity error (2-norm over the
  // particles) at most 1e-3, as issue 13 asks; the velocity gradient too.
  const ParticleField f = test::rolled_sheet(50, 200);
  ASSERT_EQ(f.size(), 20000);
  std::vector<double> x, y, z;
  for (int p = 0; p < f.size(); p += 10) {
    x.push_back(f.x[p]);
    y.push_back(f.y[p]);
    z.push_back(f.z[p]);
  }
  const TargetGroups groups = group_targets(x, y, z);
  const TreeTargets targets{x, y, z, &groups, true};
  const int n = static_cast<int>(x.size());
  InducedField direct, tree;
  direct.assign(n, true);
  tree.assign(n, true);
  const double theta = AeroConfig{}.tree_theta;
  add_induced(build_blob_tree(f, f.size()), targets, {theta, false}, direct);
  const TreeSumCounts counts = add_induced(build_blob_tree(f, 16), targets, {theta, false}, tree);
  double du = 0, u = 0, dg = 0, g = 0;
  for (int k = 0; k < n; ++k) {
    const Vec3 ud(direct.ux[k], direct.uy[k], direct.uz[k]), ut(tree.ux[k], tree.uy[k], tree.uz[k]);
    du += (ut - ud).squaredNorm();
    u += ud.squaredNorm();
    for (int e = 0; e < 9; ++e) {
      dg += (tree.grad[e][k] - direct.grad[e][k]) * (tree.grad[e][k] - direct.grad[e][k]);
      g += direct.grad[e][k] * direct.grad[e][k];
    }
  }
  EXPECT_LT(std::sqrt(du / u), 1e-3);
  EXPECT_LT(std::sqrt(dg / g), 1e-3);
  EXPECT_GT(counts.cells, 0);                          // multipoles were used
  EXPECT_LT(counts.pairs, 0.2 * double(n) * f.size());  // and saved most of the direct work
}
