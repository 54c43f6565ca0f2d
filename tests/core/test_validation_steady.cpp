// Steady flat wings against lifting-surface and lifting-line theory. Steady state by time stepping a fixed
// wing with a prescribed wake and a long time step: 40 steps leave the starting vortex 20 spans or more
// downstream, where its effect on the lift is below 0.1 %.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/aero/trefftz.hpp"
#include "test_aero_cases.hpp"

using namespace flapsim;
using namespace flapsim::test;

namespace {

constexpr double kAlpha = 2 * kDeg;

// Helmbold's lift slope 2 pi AR / (2 + sqrt(AR^2 + 4)) (the lifting-surface correction of lifting-line
// theory for elliptic loading; Helmbold 1942, as in DATCOM 4.1.3.2 for unswept wings).
double helmbold(double ar) { return 2 * M_PI * ar / (2 + std::sqrt(ar * ar + 4)); }

struct Steady {
  double CL = 0, CL_alpha = 0, CDi_trefftz = 0, aspect_ratio = 0;
};

Steady steady_wing(const Planform& planform, LatticeSpec spec, WakeModel wake = WakeModel::prescribed) {
  const double half_span = planform.span();
  AeroConfig c = symmetric_wing(planform, spec, std::make_shared<FixedMotion>(), kAlpha, std::max(2.0, half_span),
                                40, wake);
  AeroSolver s(c);
  for (int k = 0; k < 39; ++k) {
    s.solve();
    s.commit();
  }
  const AeroSolution& sol = s.solve();
  Steady r;
  r.CL = sol.totals.CL;
  r.CL_alpha = r.CL / kAlpha;
  r.aspect_ratio = 4 * half_span * half_span / s.reference_area();
  r.CDi_trefftz = symmetric_trefftz_drag(sol, c.density) / (0.5 * c.density * s.reference_area());
  return r;
}

}  // namespace

TEST(ValidationSteady, RectangularLiftSlopeAgainstHelmbold) {
  // Rectangular plates, 4 chordwise panels, tip-clustered spanwise panels. Helmbold's formula assumes
  // elliptic loading; a rectangular wing's lifting-surface slope lies a few per cent below it at moderate
  // AR and slightly above it near AR 1 (docs/aero.md lists the numbers). Tolerance 7 %.
  double previous = 0;
  for (double ar : {1.0, 2.0, 4.0, 8.0, 20.0}) {
    const int ns = std::max(8, static_cast<int>(2 * ar));
    const Steady r = steady_wing(Planform::rectangle(ar / 2, 1.0), {4, ns, Spacing::Uniform, Spacing::Cosine});
    EXPECT_NEAR(r.aspect_ratio, ar, 1e-12);
    EXPECT_NEAR(r.CL_alpha / helmbold(ar), 1.0, 0.07) << "AR " << ar << ": CL_alpha " << r.CL_alpha;
    EXPECT_GT(r.CL_alpha, previous);  // the slope grows with aspect ratio
    previous = r.CL_alpha;
  }
}

TEST(ValidationSteady, LimitsOfVerySmallAndVeryLargeAspectRatio) {
  // Slender-wing theory (R. T. Jones 1946): CL_alpha -> pi AR / 2 as AR -> 0; within 5 % at AR 0.25.
  const Steady slender = steady_wing(Planform::rectangle(0.125, 1.0), {8, 16, Spacing::Uniform, Spacing::Cosine});
  EXPECT_NEAR(slender.CL_alpha / (M_PI * 0.25 / 2), 1.0, 0.05) << slender.CL_alpha;
  // The 2-D limit: 2 pi AR / (AR + 2) (lifting line, exact as AR -> oo) within 1.5 % at AR 1000.
  const Steady wide = steady_wing(Planform::rectangle(500, 1.0), {4, 24, Spacing::Uniform, Spacing::Cosine});
  EXPECT_NEAR(wide.CL_alpha / (2 * M_PI * 1000 / 1002), 1.0, 0.015) << wide.CL_alpha;
}

TEST(ValidationSteady, LiftSlopeConvergesWithPanelCount) {
  // AR 4: halving the panel size shrinks the change by a factor 1.5 or more (first order or better).
  std::vector<double> cla;
  for (int n : {2, 4, 8})
    cla.push_back(steady_wing(Planform::rectangle(2.0, 1.0), {n, 2 * n, Spacing::Uniform, Spacing::Uniform}).CL_alpha);
  const double d1 = std::abs(cla[1] - cla[0]), d2 = std::abs(cla[2] - cla[1]);
  EXPECT_GT(d1, 1.5 * d2) << cla[0] << " " << cla[1] << " " << cla[2];
  EXPECT_LT(d2 / cla[2], 0.03);
}

TEST(ValidationSteady, EllipticWingAgainstLiftingLine) {
  // AR 8 elliptic plate. Lifting line (Prandtl): CL = 2 pi alpha AR / (AR + 2), an upper bound that
  // lifting-surface theory undercuts by a few per cent at this AR: within 6 %. Helmbold within 3 %.
  // Induced drag, Trefftz plane: CDi = CL^2 / (pi AR) for elliptic loading. The strip sum of
  // trefftz_induced_drag is first order in the spanwise spacing (-1.5 % on an exact elliptic loading
  // with 40 cosine strips per half, see below): within 3 %.
  const double ar = 8;
  const Steady r = steady_wing(Planform::ellipse(ar * M_PI / 8, 1.0, 256), {4, 40, Spacing::Uniform, Spacing::Cosine});
  EXPECT_NEAR(r.aspect_ratio, ar, 0.01);
  EXPECT_NEAR(r.CL_alpha / (2 * M_PI * ar / (ar + 2)), 1.0, 0.06) << r.CL_alpha;
  EXPECT_LT(r.CL_alpha, 2 * M_PI * ar / (ar + 2));
  EXPECT_NEAR(r.CL_alpha / helmbold(ar), 1.0, 0.03) << r.CL_alpha;
  EXPECT_NEAR(r.CDi_trefftz / (r.CL * r.CL / (M_PI * r.aspect_ratio)), 1.0, 0.03) << r.CDi_trefftz;
}

TEST(ValidationSteady, TrefftzSumConvergesOnEllipticLoading) {
  // Gamma = sqrt(1 - y^2) on [-1, 1] (b = 2, U = rho = 1): D = pi rho Gamma0^2 / 8 exactly.
  double previous_error = 1;
  for (int n : {10, 20, 40, 80}) {
    std::vector<double> y, gamma;
    for (int j = n; j >= 1; --j) y.push_back(-std::sin(M_PI * j / (2 * n)));
    for (int j = 0; j <= n; ++j) y.push_back(std::sin(M_PI * j / (2 * n)));
    for (std::size_t m = 0; m + 1 < y.size(); ++m) {
      const double ym = 0.5 * (y[m] + y[m + 1]);
      gamma.push_back(std::sqrt(1 - ym * ym));
    }
    const double error = std::abs(trefftz_induced_drag(y, gamma, 1.0) / (M_PI / 8) - 1);
    EXPECT_LT(error, 0.7 * previous_error) << n;
    previous_error = error;
  }
  EXPECT_LT(previous_error, 0.01);
}

TEST(ValidationSteady, CoreRadiusDoesNotTouchTheSteadySolution) {
  // The Rankine cut-off is exact outside the core, and the default core lies inside every panel's
  // control-point clearance: a 1000 times smaller core gives the same lift to round-off.
  const Planform rect = Planform::rectangle(2.0, 1.0);
  AeroConfig c = symmetric_wing(rect, {4, 8}, std::make_shared<FixedMotion>(), kAlpha, 2.0, 10, WakeModel::prescribed);
  AeroConfig tiny = c;
  tiny.core_radius = c.core_radius * 1e-3;
  AeroSolver a(c), b(tiny);
  run(a);
  run(b);
  EXPECT_NEAR(a.history().back().totals.CL, b.history().back().totals.CL, 1e-12);
}

TEST(ValidationSteady, LiftSlopeWithTheParticleWake) {
  // The particle wake at its defaults (4 lattice rows, then particles, removed one span from the wing) keeps
  // the lift slopes' tolerances of the tests above: rectangular AR 4 and 8 against Helmbold (7 %), the
  // elliptic AR 8 against lifting line (6 %) and Helmbold (3 %); and it stays within 0.6 % of the
  // prescribed wake's slope (measured 0.24-0.38 %: the particles roll up, and the wake beyond one span is gone).
  for (double ar : {4.0, 8.0}) {
    const LatticeSpec spec{4, ar > 4 ? 16 : 8, Spacing::Uniform, Spacing::Cosine};
    const Steady p = steady_wing(Planform::rectangle(ar / 2, 1.0), spec, WakeModel::particles);
    EXPECT_NEAR(p.CL_alpha / helmbold(ar), 1.0, 0.07) << "AR " << ar;
    EXPECT_NEAR(p.CL_alpha / steady_wing(Planform::rectangle(ar / 2, 1.0), spec).CL_alpha, 1.0, 0.006) << "AR " << ar;
  }
  const double ar = 8;
  const Planform ellipse = Planform::ellipse(ar * M_PI / 8, 1.0, 256);
  const LatticeSpec spec{4, 40, Spacing::Uniform, Spacing::Cosine};
  const Steady e = steady_wing(ellipse, spec, WakeModel::particles);
  EXPECT_NEAR(e.CL_alpha / (2 * M_PI * ar / (ar + 2)), 1.0, 0.06);
  EXPECT_NEAR(e.CL_alpha / helmbold(ar), 1.0, 0.03);
  EXPECT_NEAR(e.CL_alpha / steady_wing(ellipse, spec).CL_alpha, 1.0, 0.006);
}
