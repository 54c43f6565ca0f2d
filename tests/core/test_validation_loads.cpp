// Leading-edge suction, vortex lift and wings of any planform against thin-airfoil theory, the Trefftz
// plane, Polhamus' suction analogy and measured delta-wing lift, AVL, and the zero-lift angle of a
// cambered section. Steady state by time stepping a fixed wing with a prescribed wake and long time steps,
// as in test_validation_steady.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/aero/classical_theory.hpp"
#include "core/geometry/wing_sections.hpp"
#include "test_aero_cases.hpp"

using namespace flapsim;
using namespace flapsim::test;

namespace {

struct Loads {
  LoadsModel model = LoadsModel::pressure;
  LeadingEdge edge = LeadingEdge::none;
};

// The steady solution of a mirror-symmetric wing (lattice in {a}) at angle of attack alpha in a unit
// stream (rho = 1): `steps` steps of U dt = max(2, half span) chords.
AeroSolution steady(const Lattice& lattice, double alpha, Loads loads, double reference_area = 0, int steps = 40) {
  double half_span = 0;
  for (const Vec3& c : lattice.corners) half_span = std::max(half_span, c.y());
  AeroConfig c;
  c.wings.push_back({"wing", lattice, std::make_shared<FixedMotion>()});
  c.symmetric = true;
  c.freestream = {1.0, alpha, 0.0};
  c.density = 1.0;
  c.dt = std::max(2.0, half_span);
  c.steps = steps;
  c.wake = WakeModel::prescribed;
  c.loads = loads.model;
  c.leading_edge = loads.edge;
  c.reference_area = reference_area;
  AeroSolver s(c);
  for (int k = 0; k + 1 < steps; ++k) {
    s.solve();
    s.commit();
  }
  return s.solve();
}

}  // namespace

TEST(ValidationLoads, FlatPlateSuctionIsThinAirfoilTheorys) {
  // Thin-airfoil theory: a flat plate's leading-edge suction is pi rho U^2 c sin^2 alpha per span (the
  // Kutta-Joukowski force rho U Gamma, Gamma = pi U c sin alpha, has that component along the plate).
  // 2-D limit: the mid-span strip of an AR 10^4 plate (the root strip of its symmetric half), whose
  // finite-span correction is of order c / b. Within 0.1 %, for any chordwise panel count (the strip sum
  // of the lumped-vortex lattice is exact in 2-D, vortex_loads.hpp).
  const double alpha = 5 * kDeg, theory = M_PI * std::sin(alpha) * std::sin(alpha);
  for (int nc : {1, 4, 8}) {
    const AeroSolution s = steady(make_lattice(Planform::rectangle(5000, 1.0), {nc, 12, Spacing::Uniform, Spacing::Cosine}),
                                  alpha, {LoadsModel::vortex, LeadingEdge::attached});
    const Lattice& l = s.wings[0].lattice;
    const Vec3 suction = s.wings[0].strip_suction[0];
    const double width = l.corners[l.node(0, 1)].y() - l.corners[l.node(0, 0)].y();
    EXPECT_NEAR(suction.norm() / width / theory, 1.0, 1e-3) << nc << " chordwise panels";
    // Along the plate, toward the leading edge: -x in the plate's axes, which are {i} here.
    EXPECT_GT(suction.normalized().dot(-Vec3::UnitX()), 1 - 1e-9);
  }
}

TEST(ValidationLoads, EllipticWingNearFieldDragWithSuctionIsTrefftzInducedDrag) {
  // Momentum: the near-field drag of the attached flow (the forces on the wing, suction included) equals
  // the induced drag of the far wake (Trefftz plane, trefftz_induced_drag of the same circulation).
  // Elliptic AR 8 plate at 4 deg, 8 x 40 panels, cosine chordwise (the suction lives at the leading edge:
  // uniform chordwise panels leave it 2.6 % short at 4 x 40 and 1.5 % at 8 x 40, docs/aero.md), 20 steps
  // of U dt = pi chords (the starting vortex 10 spans away): within 3 %,
  // for the vortex loads and for the pressure loads with the suction added. Without the suction the drag is
  // the normal force's tilt, several times larger.
  const Lattice l = make_lattice(Planform::ellipse(M_PI, 1.0, 256), {8, 40, Spacing::Cosine, Spacing::Cosine});
  for (Loads loads : {Loads{LoadsModel::vortex, LeadingEdge::attached}, Loads{LoadsModel::pressure, LeadingEdge::attached}}) {
    const AeroSolution s = steady(l, 4 * kDeg, loads, 0, 20);
    const double trefftz = symmetric_trefftz_drag(s, 1.0);
    EXPECT_NEAR(s.totals.drag / trefftz, 1.0, 0.03) << loads_model_name(loads.model) << ": " << s.totals.drag / trefftz;
  }
  const AeroSolution none = steady(l, 4 * kDeg, {LoadsModel::vortex, LeadingEdge::none}, 0, 20);
  EXPECT_GT(none.totals.drag / symmetric_trefftz_drag(none, 1.0), 3.0);
}

namespace {

// Measured lift of sharp-edged flat delta wings, (alpha deg, CL), from Polhamus (1966), NASA TN D-3767,
// Fig. 12, as digitized with WebPlotDigitizer in the AeroSandbox repository (peterdsharpe/AeroSandbox,
// aerosandbox/aerodynamics/aero_3D/test_aero_3D/test_aero_buildup/test_low_ar_wings_validation/data/
// wpd_datasets.csv), points from 9 to 21 deg.
struct Measured {
  double aspect_ratio;
  std::vector<std::pair<double, double>> points;
};
const Measured kPolhamusFig12[] = {
    {1.0, {{10.09, 0.3052}, {12.38, 0.3847}, {15.02, 0.4859}, {18.47, 0.6414}, {20.53, 0.7349}}},
    {1.5, {{9.05, 0.3428}, {12.24, 0.4819}, {15.14, 0.6302}, {18.18, 0.7823}, {21.24, 0.9589}}},
};

// A flat delta wing of unit root chord, apex at the origin, trailing edge at x = 1.
Lattice delta_wing(double aspect_ratio) {
  const double half_span = aspect_ratio / 4;
  return make_lattice(Planform({{0, 0}, {1, 0}, {1, half_span}}, "delta wing"), {12, 24, Spacing::Cosine, Spacing::Cosine});
}

// Steady enough after 8 steps of 2 root chords: the starting vortex is 16 chords (over 40 half spans) away.
AeroSolution delta_steady(const Lattice& l, double alpha, Loads loads) { return steady(l, alpha, loads, 0, 8); }

}  // namespace

TEST(ValidationLoads, PolhamusVortexLiftOfDeltaWings) {
  // Polhamus' suction analogy (TN D-3767): C_L = K_p sin a cos^2 a + K_v cos a sin^2 a, the potential
  // normal force plus the leading-edge suction turned normal to the wing, K_v = (K_p - K_p^2 K_i) /
  // cos(Lambda_LE). Delta wings of AR 1 and 1.5 (Lambda_LE 76 and 69.4 deg), 12 x 24 panels.
  for (const Measured& m : kPolhamusFig12) {
    const double ar = m.aspect_ratio, sweep = std::atan(4 / ar);
    const Lattice l = delta_wing(ar);
    // The lattice's own potential constants: K_p the attached normal-force slope (no suction) at 5 deg,
    // K_i = C_Di / C_L^2 of the Trefftz plane. Polhamus' K_v from them within 5 % of the slender-wing
    // limit pi (K_p -> pi AR / 2, K_i -> 1 / (pi AR), cos(Lambda_LE) -> AR / 4).
    const double a5 = 5 * kDeg;
    const AeroSolution potential = delta_steady(l, a5, {LoadsModel::pressure, LeadingEdge::none});
    const double qS = 0.5 * ar / 4;  // rho = U = 1, S = root chord x half span
    const double kp = potential.totals.CL / (std::sin(a5) * std::cos(a5) * std::cos(a5));
    const double ki = symmetric_trefftz_drag(potential, 1.0) / qS / (potential.totals.CL * potential.totals.CL);
    const double kv = (kp - kp * kp * ki) / std::cos(sweep);
    EXPECT_NEAR(kv / M_PI, 1.0, 0.05) << "AR " << ar << ": K_v " << kv;
    // At each measured angle the solver's lift with the vortex lift (pressure loads, leading edge polhamus):
    // against Polhamus' closed form with those constants within 2 % (the analogy as applied: the suction's
    // size, its turn and the cos a of its lift; 0.4 % here), and against the measured lift within 7 %
    // (AR 1.5: +2.5 % on average, at most +4.5 %; AR 1: +5.1 % on average, at most +6.9 %, where the
    // measurements lie as far below Polhamus' theory with the same constants; they scatter, too: Fig. 12's
    // two AR 1 series differ by 9 % at 4 deg). Attached flow misses the vortex lift: more than 20 % short
    // above 15 deg. The vortex loads' vortex lift is the pressure loads' within 2 % (at 15 deg).
    for (const auto& [a, measured] : m.points) {
      const double alpha = a * kDeg, s = std::sin(alpha), c = std::cos(alpha);
      const double cl = delta_steady(l, alpha, {LoadsModel::pressure, LeadingEdge::polhamus}).totals.CL;
      EXPECT_NEAR(cl / (kp * s * c * c + kv * c * s * s), 1.0, 0.02) << "AR " << ar << ", " << a << " deg";
      EXPECT_NEAR(cl / measured, 1.0, 0.07) << "AR " << ar << ", " << a << " deg";
      if (a > 15) {
        const double attached = delta_steady(l, alpha, {LoadsModel::vortex, LeadingEdge::attached}).totals.CL;
        EXPECT_LT(attached / measured, 0.8) << "AR " << ar << ", " << a << " deg";
      }
      if (std::abs(a - 15) < 0.2) {
        const double vortex = delta_steady(l, alpha, {LoadsModel::vortex, LeadingEdge::polhamus}).totals.CL;
        EXPECT_NEAR(vortex / cl, 1.0, 0.02) << "AR " << ar << ", " << a << " deg";
      }
    }
  }
}

TEST(ValidationLoads, SweptTaperedWingWithIncidenceAgainstAVL) {
  // AVL 3.35 (Drela & Youngren) on the "simple wing" of VortexLattice.jl's test suite (test/avl/
  // simplewing1.avl, results in test/runtests.jl, "AVL - Run 8"): root chord 2.2 at y = 0, tip chord 1.8
  // at y = 7.5 with its leading edge 0.4 aft (taper 0.82, leading-edge sweep 3.05 deg), 2 deg of
  // incidence about the leading edge at every section, S_ref = 30, alpha = 1 deg, 6 x 12 uniform panels:
  // CL = 0.24454. AVL turns the normals by the incidence and keeps the x-chord; the sections here turn
  // the chord itself, so their chord is 2.2 / cos(2 deg) as VortexLattice.jl sets it. Within 1.5 %, for
  // the pressure and for the vortex loads (AVL's forces are Kutta-Joukowski forces).
  const double t = 2 * kDeg;
  const SectionedWing wing({{0.0, 0.0, 0.0, 2.2 / std::cos(t), t}, {7.5, 0.4, 0.0, 1.8 / std::cos(t), t}}, CamberLine(),
                           "simple wing");
  const Lattice l = make_lattice(wing, {6, 12, Spacing::Uniform, Spacing::Uniform});
  for (Loads loads : {Loads{LoadsModel::pressure, LeadingEdge::none}, Loads{LoadsModel::vortex, LeadingEdge::attached}})
    EXPECT_NEAR(steady(l, 1 * kDeg, loads, 30.0).totals.CL / 0.24454, 1.0, 0.015) << loads_model_name(loads.model);
}

TEST(ValidationLoads, CamberedWingHasThinAirfoilZeroLiftAngle) {
  // An untwisted wing of one mean line carries no load at the section's zero-lift angle (lifting-line
  // theory: no circulation, so no downwash): thin-airfoil theory's alpha_0, the Glauert integral of the
  // NACA 2412 mean line, -2.077 deg. Rectangular wings of AR 6 and 12, 32 uniform chordwise panels (the
  // lumped-vortex lattice converges at first order here: 2-D, 16 panels give -1.96 deg, 32 give -2.02);
  // alpha_0 interpolated between -2 and 0 deg: within 0.1 deg. (At AR 4 the side edges' chordwise
  // vorticity moves it to -2.17 deg: a lifting-surface effect of order c / b, docs/aero.md.)
  const CamberLine naca = CamberLine::naca("naca2412", "test");
  const double theory = thin_airfoil_zero_lift_angle(naca);
  EXPECT_NEAR(theory / kDeg, -2.077, 1e-3);
  for (double ar : {6.0, 12.0}) {
    const Lattice l = make_lattice(Planform::rectangle(ar / 2, 1.0), {32, 12, Spacing::Uniform, Spacing::Cosine}, naca);
    // 10 steps suffice: the starting vortex scales both lifts alike, and alpha_0 is their ratio.
    const double a1 = -2 * kDeg, a2 = 0;
    const double c1 = steady(l, a1, {}, 0, 10).totals.CL, c2 = steady(l, a2, {}, 0, 10).totals.CL;
    EXPECT_NEAR((a1 - c1 * (a2 - a1) / (c2 - c1)) / kDeg, theory / kDeg, 0.1) << "AR " << ar;
  }
}
