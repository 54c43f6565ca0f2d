// The free-wing coupling (Smith 1996, Eq. 10): the deflection iterated against inertial and aerodynamic
// loads within each step, checked against a closed form, the rigid limit and its failure reporting.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/common/errors.hpp"
#include "core/coupling/free_wing_coupler.hpp"
#include "core/kinematics/motion.hpp"
#include "test_structure_models.hpp"

using namespace flapsim;
using namespace flapsim::test;

namespace {

constexpr double kSpan = 0.05, kChord = 0.02;
constexpr int kStations = 10;

// phi(t) = accel t^2 / 2: flapping up from rest at a constant angular acceleration.
class Ramp final : public PeriodicSignal {
 public:
  explicit Ramp(double accel) : accel_(accel) {}
  SignalValue at(double t) const override { return {0.5 * accel_ * t * t, accel_ * t, accel_}; }
  double period() const override { return std::numeric_limits<double>::infinity(); }

 private:
  double accel_;
};

// A ladder: two equal spanwise spars (x = 0 and x = chord) clamped at the root, joined by massless cross
// beams at every station, over a rectangular planform. The spars carry all the mass.
WingModel ladder(const BeamSection& spar) {
  WingModel w;
  w.name = "ladder";
  w.materials = {isotropic(1e10, 0.3, 1200), isotropic(1e10, 0.3, 0.0)};
  BeamSection cross = spar;
  cross.material = 1;
  w.beam_sections = {spar, cross};
  w.planform = Planform::rectangle(kSpan, kChord);
  for (int j = 0; j <= kStations; ++j) {
    add_node(w, 0.0, kSpan * j / kStations, j == 0);
    add_node(w, kChord, kSpan * j / kStations, j == 0);
  }
  for (int j = 0; j < kStations; ++j) {
    add_element(w, ElementShape::Beam2, {2 * j, 2 * j + 2, -1, -1}, 0);
    add_element(w, ElementShape::Beam2, {2 * j + 1, 2 * j + 3, -1, -1}, 0);
    add_element(w, ElementShape::Beam2, {2 * j + 2, 2 * j + 3, -1, -1}, 1);
  }
  return w;
}

AeroConfig config(std::shared_ptr<const Motion> motion, double density, double alpha, int chordwise = 3) {
  AeroConfig c;
  c.wings = {AeroWing{"right", make_lattice(Planform::rectangle(kSpan, kChord), {chordwise, 8}), std::move(motion)}};
  c.freestream = {3.0, alpha, 0.0};
  c.density = density;
  c.dt = 1e-4;
  c.steps = 3;
  c.wake = WakeModel::prescribed;
  c.core_radius = default_core_radius(c.wings.front().lattice);
  return c;
}

StructureOptions paper_dofs(double stiffness_factor) {
  StructureOptions o;
  o.stiffness_factor = stiffness_factor;
  return o;
}

}  // namespace

TEST(FreeWing, FlapAccelerationInVacuumBendsSparsLikeCantilevers) {
  // With (almost) no air, the only load is inertial: from rest, phi'' = alpha gives each spar the load
  // q(y) = -rho A alpha y, rising linearly to q0 = rho A alpha L at the tip. A cantilever under it deflects
  // 11 q0 L^4 / (120 EI) at the tip (e.g. Roark, Table 8.1, case 2e), which Hermite beams with consistent
  // loads reproduce exactly at the nodes.
  const BeamSection spar = tube(60e-6, 70e-6);
  const double alpha = 4.0e4;  // rad/s^2
  auto motion = std::make_shared<RootAngleMotion>(
      RootAngleMotion::Angles{constant_signal(0.0), constant_signal(0.0), std::make_shared<Ramp>(alpha)});
  AeroSolver solver(config(motion, 1e-12, 0.0));
  FreeWingCoupler coupler(solver, assemble_fe_model(ladder(spar), paper_dofs(1.0)), CouplingOptions{});
  const CouplingStepReport report = coupler.iterate(solver);
  ASSERT_TRUE(report.converged);
  const double q0 = 1200 * spar.area * alpha * kSpan;
  const double expected = -11 * q0 * std::pow(kSpan, 4) / (120 * 1e10 * spar.I_bend);
  const Eigen::VectorXd w = coupler.wing().node_deflection(coupler.deflection());
  EXPECT_NEAR(w[2 * kStations], expected, 1e-6 * std::abs(expected));      // leading spar's tip
  EXPECT_NEAR(w[2 * kStations + 1], expected, 1e-6 * std::abs(expected));  // trailing spar's tip
}

TEST(FreeWing, StiffWingGivesTheRigidWingsLoads) {
  // A stiffness factor of 1e12 leaves deflections of ~1e-12 m: the loads must be the rigid wing's.
  auto motion = std::make_shared<FixedMotion>();
  AeroSolver rigid(config(motion, 1.225, 5 * M_PI / 180)), flexible(config(motion, 1.225, 5 * M_PI / 180));
  FreeWingCoupler coupler(flexible, assemble_fe_model(ladder(tube(60e-6, 70e-6)), paper_dofs(1e12)), CouplingOptions{});
  for (int step = 0; step < 3; ++step) {
    const Vec3 f_rigid = rigid.solve().totals.force_i;
    rigid.commit();
    coupler.iterate(flexible);
    const Vec3 f_flexible = flexible.last_solution().totals.force_i;
    flexible.commit();
    coupler.accept();
    EXPECT_LT((f_flexible - f_rigid).norm(), 1e-6 * f_rigid.norm()) << "step " << step;
  }
}

TEST(FreeWing, AerodynamicLoadBendsASoftWingUpAndConverges) {
  // A soft wing at 5 deg bends up about 1 mm (2.5 % of the span): the converged deflection is within 5 % of
  // the linear response to the rigid wing's loads, and the last force increment meets the tolerance.
  auto motion = std::make_shared<FixedMotion>();
  const FeModel fe = assemble_fe_model(ladder(tube(60e-6, 70e-6)), paper_dofs(3000.0));
  AeroSolver rigid(config(motion, 1.225, 5 * M_PI / 180));
  AeroSolver solver(config(motion, 1.225, 5 * M_PI / 180));
  FreeWingCoupler coupler(solver, fe, CouplingOptions{});
  const FlexibleWing& wing = coupler.wing();
  const double linear_tip = wing.node_deflection(wing.deflection(wing.aerodynamic_load(rigid.solve().wings.front())))[2 * kStations];
  const CouplingStepReport r = coupler.iterate(solver);
  ASSERT_TRUE(r.converged);
  EXPECT_LE(r.residuals.back(), CouplingOptions{}.tolerance);
  const double tip = wing.node_deflection(coupler.deflection())[2 * kStations];
  EXPECT_GT(linear_tip, 5e-4);
  EXPECT_NEAR(tip, linear_tip, 0.05 * linear_tip);
}

TEST(FreeWing, OneStructureUnderTwoSurfacesIsTheOneSurfaceCut) {
  // The ladder's rectangle cut at half chord into a fore and a hind surface, meshed so that their panels
  // are the whole lattice's (uniform spacing: 2 + 2 rows of the whole's 4): one structure under both moves
  // each corner as under the whole lattice, and the panel forces of both surfaces load it as the whole's
  // do (the spline is linear in the nodes: equal to rounding, 1e-12 relative).
  const FeModel fe = assemble_fe_model(ladder(tube(60e-6, 70e-6)), paper_dofs(3000.0));
  const double c = kChord, b = kSpan;
  const Lattice whole = make_lattice(Planform::rectangle(b, c), {4, 8});
  const Lattice fore = make_lattice(Planform::rectangle(b, c / 2), {2, 8});
  const Lattice hind = make_lattice(Planform({{c / 2, 0}, {c, 0}, {c, b}, {c / 2, b}}, "hind half"), {2, 8});
  const FlexibleWing one(fe, whole, SplineOptions{}), two(fe, std::vector<Lattice>{fore, hind}, SplineOptions{});
  ASSERT_EQ(two.surfaces(), 2);
  // Some deflection: the soft wing under the rigid wing's loads at 5 deg.
  AeroSolver rigid(config(std::make_shared<FixedMotion>(), 1.225, 5 * M_PI / 180, 4));  // on `whole`
  const WingSolution& s = rigid.solve().wings.front();
  ASSERT_EQ(s.panel_force.size(), 32u);
  const Eigen::VectorXd q = one.deflection(one.aerodynamic_load(s));
  const std::vector<double> w = one.corner_deflection(q), w_fore = two.corner_deflection(q, 0),
                            w_hind = two.corner_deflection(q, 1);
  const double scale = Eigen::Map<const Eigen::VectorXd>(w.data(), w.size()).cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 1e-4);
  const int row = 9;  // corners per chordwise row
  for (int k = 0; k < 3 * row; ++k) {
    EXPECT_NEAR(w_fore[k], w[k], 1e-12 * scale) << "fore corner " << k;
    EXPECT_NEAR(w_hind[k], w[2 * row + k], 1e-12 * scale) << "hind corner " << k;
  }
  WingSolution s_fore = s, s_hind = s;  // the whole's panel forces, rows 0-1 to the fore, 2-3 to the hind
  s_fore.panel_force.assign(s.panel_force.begin(), s.panel_force.begin() + 16);
  s_hind.panel_force.assign(s.panel_force.begin() + 16, s.panel_force.end());
  const Eigen::VectorXd load = one.aerodynamic_load(s), split = two.aerodynamic_load(s_fore, 0) + two.aerodynamic_load(s_hind, 1);
  EXPECT_LT((split - load).norm(), 1e-12 * load.norm());
  EXPECT_GT(load.norm(), 0);
}

TEST(FreeWing, NonConvergenceIsReportedOrStopsTheRun) {
  auto motion = std::make_shared<FixedMotion>();
  const FeModel fe = assemble_fe_model(ladder(tube(60e-6, 70e-6)), paper_dofs(3000.0));
  CouplingOptions two;
  two.max_iterations = 2;
  two.tolerance = 1e-12;
  AeroSolver solver(config(motion, 1.225, 5 * M_PI / 180));
  FreeWingCoupler coupler(solver, fe, two);
  const CouplingStepReport r = coupler.iterate(solver);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.iterations, 2);
  ASSERT_EQ(r.residuals.size(), 1u);

  two.stop_on_nonconvergence = true;
  AeroSolver stopping(config(motion, 1.225, 5 * M_PI / 180));
  FreeWingCoupler strict(stopping, fe, two);
  try {
    strict.iterate(stopping);
    FAIL() << "expected a NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("step 0"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("did not converge in 2 iterations"), std::string::npos);
  }
}

TEST(FreeWing, RejectsBadCouplingOptions) {
  auto motion = std::make_shared<FixedMotion>();
  AeroSolver solver(config(motion, 1.225, 0.0));
  const FeModel fe = assemble_fe_model(ladder(tube(60e-6, 70e-6)), paper_dofs(1.0));
  CouplingOptions bad;
  bad.tolerance = 0;
  EXPECT_THROW(FreeWingCoupler(solver, fe, bad), InputError);
  bad = {};
  bad.relaxation = 1.5;
  EXPECT_THROW(FreeWingCoupler(solver, fe, bad), InputError);
  bad = {};
  bad.spline.alpha = -1;
  EXPECT_THROW(FreeWingCoupler(solver, fe, bad), InputError);
}
