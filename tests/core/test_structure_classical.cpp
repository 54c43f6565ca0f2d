// Plate-only and beam-only models against classical frequencies: a clamped square plate of DKT skin with
// no veins (Leissa), an Euler-Bernoulli cantilever of veins only, clamped and on a root spring.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/structure/fe_model.hpp"
#include "core/structure/modal_analysis.hpp"
#include "tests/core/test_structure_models.hpp"

using namespace flapsim;
using std::numbers::pi;

namespace {

const Material kAluminium = test::isotropic(7.0e10, 0.3, 2700.0);
const Material kSteel = test::isotropic(2.0e11, 0.3, 7800.0);
const BeamSection kTube = test::tube(0.015, 0.02);

StructureOptions unit_factor(SkinModel skin) {
  StructureOptions o;
  o.skin = skin;
  o.stiffness_factor = 1.0;
  return o;
}

// Root of 1 + cos b cosh b - (b / kappa)(sin b cosh b - cos b sinh b) in (lo, hi) by bisection.
double spring_root_beta(double kappa, double lo, double hi) {
  auto f = [kappa](double b) {
    return 1 + std::cos(b) * std::cosh(b) - b / kappa * (std::sin(b) * std::cosh(b) - std::cos(b) * std::sinh(b));
  };
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (f(lo) * f(mid) <= 0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

// Square plate a x a clamped on all four edges, skin only (every free node on no vein): omega a^2
// sqrt(rho h / D) = 35.99, 73.41 (the (1,2), (2,1) pair) and 108.27 (Leissa, Vibration of Plates, NASA
// SP-160, 1969, clamped square plate). 24 x 24 quads of DKT-split plates, converging from above; tolerance
// 1 % (observed +0.20, +0.59, +0.59, +0.85 %).
TEST(StructureClassical, ClampedSquarePlateOfSkinOnly) {
  const double a = 1.0, h = 0.01;
  WingModel wing = test::plate(24, 24, a, a, h, h, kAluminium, false);
  for (auto& node : wing.nodes) {
    const Vec2& p = node.xy;
    node.clamped = p.x() < 1e-12 || p.y() < 1e-12 || p.x() > a - 1e-12 || p.y() > a - 1e-12;
  }
  const FeModel fe = assemble_fe_model(wing, unit_factor(SkinModel::Plate));
  const auto modes = modal_analysis(fe, {.modes = 4});
  const double D = kAluminium.E1 * h * h * h / (12 * (1 - 0.3 * 0.3));
  const double scale = std::sqrt(D / (kAluminium.density * h)) / (a * a) / (2 * pi);
  const double lambda[] = {35.99, 73.41, 73.41, 108.27};
  for (int k = 0; k < 4; ++k)
    EXPECT_NEAR(modes[k].frequency_hz, lambda[k] * scale, 0.01 * lambda[k] * scale) << "mode " << k + 1;
}

// Cantilever of 20 beam elements, no skin: omega_n = (beta_n L)^2 sqrt(EI / (rho A L^4)), beta_n L = 1.875104,
// 4.694091, 7.854757 (the roots of 1 + cos b cosh b = 0; Blevins, Formulas for Natural Frequency and
// Mode Shape, 1979). Tolerance 0.1 % (observed below 2e-5).
TEST(StructureClassical, CantileverOfVeinsOnly) {
  const double L = 1.0;
  const auto modes = modal_analysis(assemble_fe_model(test::cantilever(20, L, kTube, kSteel), unit_factor(SkinModel::Membrane)),
                                    {.modes = 3});
  const double scale = std::sqrt(kSteel.E1 * kTube.I_bend / (kSteel.density * kTube.area * std::pow(L, 4))) / (2 * pi);
  const double beta_l[] = {1.875104, 4.694091, 7.854757};
  for (int n = 0; n < 3; ++n)
    EXPECT_NEAR(modes[n].frequency_hz, beta_l[n] * beta_l[n] * scale, 1e-3 * beta_l[n] * beta_l[n] * scale);
}

// The same cantilever on a root spring k instead of a clamp. With w(0) = 0, EI w''(0) = k w'(0) and a free
// tip, the Euler-Bernoulli frequency equation is 1 + cos b cosh b = (b / kappa)(sin b cosh b - cos b sinh b),
// b = beta L, kappa = k L / EI (it tends to the clamped-free equation as kappa -> infinity and to the
// pinned-free tan b = tanh b as kappa -> 0). Roots by bisection; tolerance 0.1 % (observed below 2e-6).
TEST(StructureClassical, CantileverOnARootSpring) {
  const double L = 1.0, EI = kSteel.E1 * kTube.I_bend;
  for (double kappa : {0.5, 5.0, 50.0}) {
    WingModel wing = test::cantilever(20, L, kTube, kSteel);
    wing.nodes[0].root_spring = kappa * EI / L;
    const auto modes = modal_analysis(assemble_fe_model(wing, unit_factor(SkinModel::Membrane)), {.modes = 2});
    const double scale = std::sqrt(EI / (kSteel.density * kTube.area * std::pow(L, 4))) / (2 * pi);
    const double b1 = spring_root_beta(kappa, 0.1, 1.8751), b2 = spring_root_beta(kappa, 3.9266, 4.6941);
    EXPECT_NEAR(modes[0].frequency_hz, b1 * b1 * scale, 1e-3 * b1 * b1 * scale) << "kappa " << kappa;
    EXPECT_NEAR(modes[1].frequency_hz, b2 * b2 * scale, 1e-3 * b2 * b2 * scale) << "kappa " << kappa;
  }
}
