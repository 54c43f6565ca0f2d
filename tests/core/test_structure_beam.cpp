// Tubular beam (vein) element against Euler-Bernoulli and Saint-Venant closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/structure/fe_model.hpp"
#include "core/structure/modal_analysis.hpp"
#include "core/structure/static_solver.hpp"
#include "tests/core/test_structure_models.hpp"

using namespace flapsim;
using std::numbers::pi;

namespace {

const Material kSteel = test::isotropic(2.0e11, 0.3, 7800.0);
const BeamSection kTube = test::tube(0.015, 0.02);
constexpr double kLength = 1.0;

StructureOptions options(DofSet dofs, double stiffness_factor = 1.0) {
  StructureOptions o;
  o.dofs = dofs;
  o.stiffness_factor = stiffness_factor;
  return o;
}

}  // namespace

// Hermite beams reproduce the cubic cantilever deflection exactly: w = PL^3/3EI, slope PL^2/2EI (Gere &
// Timoshenko, Mechanics of Materials, cantilever with end load). Tolerance: rounding, 1e-10 relative.
TEST(StructureBeam, TipLoadDeflectionIsExact) {
  const double P = 3.0, EI = kSteel.E1 * kTube.I_bend;
  const auto tip = test::tip_response(test::cantilever(4, kLength, kTube, kSteel), options(DofSet::Paper), Dof::W, P);
  EXPECT_NEAR(tip[2], P * std::pow(kLength, 3) / (3 * EI), 1e-10 * tip[2]);
  EXPECT_NEAR(tip[3], P * kLength * kLength / (2 * EI), 1e-10 * tip[3]);  // theta_x = dw/dy
}

// The corrugation factor multiplies the out-of-plane stiffness: bending deflection PL^3/3EI and twist
// under a tip torque TL/GJ (Saint-Venant) divided by it; in-plane and axial (PL^3/3EI, PL/EA) unchanged.
TEST(StructureBeam, StiffnessFactorScalesOutOfPlaneStiffnessOnly) {
  const double factor = 300.0, P = 2.0, T = 0.5;
  const double E = kSteel.E1, G = E / (2 * (1 + kSteel.nu12));
  const double angle = pi / 6;  // a beam off the axes checks the transformation to wing axes
  const WingModel wing = test::cantilever(5, kLength, kTube, kSteel, angle);
  const Vec3 along(std::cos(angle), std::sin(angle), 0), across(-std::sin(angle), std::cos(angle), 0);
  const auto bent = test::tip_response(wing, options(DofSet::Full, factor), Dof::W, P);
  EXPECT_NEAR(bent[2], P * std::pow(kLength, 3) / (3 * factor * E * kTube.I_bend), 1e-10 * bent[2]);
  // A torque about the beam axis: resolve it on theta_x and theta_y.
  const FeModel fe = assemble_fe_model(wing, options(DofSet::Full, factor));
  NodalField loads = NodalField::Zero(6, static_cast<int>(wing.nodes.size()));
  const int tip = static_cast<int>(wing.nodes.size()) - 1;
  loads.col(tip).segment<3>(3) = T * along;
  const NodalField q = fe.dofs.scatter(StaticSolver(fe).solve(fe.dofs.gather(loads)));
  const double twist = q.col(tip).segment<3>(3).dot(along);
  EXPECT_NEAR(twist, T * kLength / (factor * G * kTube.J), 1e-10 * twist);
  // In-plane force across the beam and along it.
  loads.setZero();
  loads.col(tip).head<3>() = P * across;
  const NodalField lateral = fe.dofs.scatter(StaticSolver(fe).solve(fe.dofs.gather(loads)));
  const double sway = lateral.col(tip).head<3>().dot(across);
  EXPECT_NEAR(sway, P * std::pow(kLength, 3) / (3 * E * kTube.I_bend), 1e-10 * sway);
  loads.col(tip).head<3>() = P * along;
  const NodalField axial = fe.dofs.scatter(StaticSolver(fe).solve(fe.dofs.gather(loads)));
  const double stretch = axial.col(tip).head<3>().dot(along);
  EXPECT_NEAR(stretch, P * kLength / (E * kTube.area), 1e-10 * stretch);
}

// Cantilever bending frequencies omega_n = (beta_n L)^2 sqrt(EI / (rho A L^4)), beta_n L = 1.8751, 4.6941,
// 7.8548 (Blevins, Formulas for Natural Frequency and Mode Shape, 1979, clamped-free beam). 20 consistent-mass
// Hermite elements converge from above; tolerance 0.5 % (observed error below 1e-5).
TEST(StructureBeam, CantileverBendingFrequencies) {
  const FeModel fe = assemble_fe_model(test::cantilever(20, kLength, kTube, kSteel), options(DofSet::Paper));
  const auto modes = modal_analysis(fe, {.modes = 3});
  const double scale = std::sqrt(kSteel.E1 * kTube.I_bend / (kSteel.density * kTube.area * std::pow(kLength, 4)));
  const double beta_l[] = {1.8751, 4.6941, 7.8548};
  for (int n = 0; n < 3; ++n) {
    const double exact = beta_l[n] * beta_l[n] * scale / (2 * pi);
    EXPECT_NEAR(modes[n].frequency_hz, exact, 0.005 * exact) << "mode " << n + 1;
    EXPECT_GE(modes[n].frequency_hz, exact * (1 - 1e-4)) << "consistent mass converges from above";
    EXPECT_EQ(modes[n].kind, ModeKind::Bending);
    EXPECT_EQ(modes[n].order, n + 1);
  }
}

// First torsion frequency of a fixed-free shaft: f = (1/4L) sqrt(GJ / (rho I_p)) (Blevins 1979, torsion of a clamped-free shaft);
// 20 linear elements with consistent rotary inertia, tolerance 0.5 %.
TEST(StructureBeam, ShaftFirstTorsionFrequency) {
  const FeModel fe = assemble_fe_model(test::cantilever(20, kLength, kTube, kSteel), options(DofSet::Paper));
  const auto modes = modal_analysis(fe, {.modes = 6});
  const auto torsion = std::find_if(modes.begin(), modes.end(), [](const Mode& m) { return m.kind == ModeKind::Torsion; });
  ASSERT_NE(torsion, modes.end());
  EXPECT_EQ(torsion->label(), "1st torsion");
  const double G = kSteel.E1 / (2 * (1 + kSteel.nu12)), Ip = 2 * kTube.I_bend;
  const double exact = std::sqrt(G * kTube.J / (kSteel.density * Ip)) / (4 * kLength);
  EXPECT_NEAR(torsion->frequency_hz, exact, 0.005 * exact);
}

// Table 2 of Smith (1996): A_2 = 4084e-12 m^2 is the tube r_i = 60, r_o = 70 um exactly; its "polar moment"
// I_2 = 17.255e-18 m^4 is that tube's J = pi/2 (r_o^4 - r_i^4) = 17.357e-18 within 0.6 %, so the bending
// moment of area is I_2 / 2 (docs/structure.md).
TEST(StructureBeam, TableTwoVeinIsATube) {
  const BeamSection vein = test::tube(60e-6, 70e-6);
  EXPECT_NEAR(vein.area, 4084e-12, 1e-4 * 4084e-12);
  EXPECT_NEAR(vein.J, 17.255e-18, 0.006 * 17.255e-18);
  EXPECT_GT(std::abs(vein.I_bend - 17.255e-18), 0.4 * 17.255e-18);  // I_2 is not the bending moment
}

// On the full dof set a vein also sways in the wing plane: with the corrugation factor 4 on the
// out-of-plane stiffness only, the in-plane bending modes keep omega_n = (beta_n L)^2 sqrt(EI / (rho A L^4))
// and the out-of-plane ones double (sqrt 4): 1st in-plane, 1st bending at twice it, 2nd in-plane at
// (4.6941 / 1.8751)^2 = 6.27 times. Tolerance 0.5 % as above.
TEST(StructureBeam, InPlaneModesOnTheFullDofSet) {
  const FeModel fe = assemble_fe_model(test::cantilever(20, kLength, kTube, kSteel), options(DofSet::Full, 4.0));
  const auto modes = modal_analysis(fe, {.modes = 3});
  const double f1 = 1.8751 * 1.8751 *
                    std::sqrt(kSteel.E1 * kTube.I_bend / (kSteel.density * kTube.area * std::pow(kLength, 4))) / (2 * pi);
  EXPECT_EQ(modes[0].label(), "1st in-plane");
  EXPECT_NEAR(modes[0].frequency_hz, f1, 0.005 * f1);
  EXPECT_EQ(modes[1].label(), "1st bending");
  EXPECT_NEAR(modes[1].frequency_hz, 2 * f1, 0.005 * 2 * f1);
  EXPECT_EQ(modes[2].label(), "2nd in-plane");
  EXPECT_NEAR(modes[2].frequency_hz, std::pow(4.6941 / 1.8751, 2) * f1, 0.005 * 6.27 * f1);
}
