// From a CaseSpec to geometry and motion: planform size and reference area, panel counts, and that each
// motion kind moves the wing as the case says.
#include <gtest/gtest.h>

#include <cmath>

#include "core/case/case_model.hpp"
#include "core/case/input/wing_model_file.hpp"
#include "core/io/shipped_data.hpp"
#include "test_case_files.hpp"

namespace flapsim {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::string with_motion(const std::string& wing, const std::string& motion) {
  return "[flow]\nspeed = 3\n[wing]\n" + wing + "\n[lattice]\nchordwise = 3\nspanwise = 5\n[motion]\n" + motion +
         "\n[time]\ndt = 0.001\nsteps = 10\n";
}

CaseModel model_of(const std::string& text) { return build_case_model(parse_case(text, "/cases/m.toml")); }

TEST(CaseModel, SymmetricRectangleHasTwiceTheAreaOfItsRightWing) {
  const CaseModel m = model_of(with_motion("span = 0.0968\nchord = 0.0184\nsymmetric = true", "kind = \"fixed\""));
  EXPECT_DOUBLE_EQ(m.planform.span(), 0.0484);  // half of the tip-to-tip span
  EXPECT_NEAR(m.planform.area(), 0.0484 * 0.0184, 1e-15);
  EXPECT_NEAR(m.reference_area(), 0.0968 * 0.0184, 1e-15);
  EXPECT_EQ(m.wings, 2);
  EXPECT_EQ(m.lattice.n_chord, 3);
  EXPECT_EQ(m.lattice.n_span, 5);
  EXPECT_EQ(m.lattice.panels(), 15);
}

TEST(CaseModel, EllipseHasTheAreaOfAQuarterEllipse) {
  const CaseModel m = model_of(with_motion("planform = \"ellipse\"\nspan = 2\nchord = 0.5", "kind = \"fixed\""));
  // A half ellipse of semi-axes span and c0 / 2: area pi span c0 / 4; the polygonal outline
  // (Planform::ellipse, 64 points a side) within 0.1 %.
  EXPECT_NEAR(m.reference_area(), M_PI * 2 * 0.5 / 4, 1e-3 * M_PI * 2 * 0.5 / 4);
  EXPECT_EQ(m.wings, 1);
}

TEST(CaseModel, MothPlanformIsTheWingModelsOutline) {
  const CaseModel m = model_of(with_motion("planform = \"moth\"\nsymmetric = true", "kind = \"fixed\""));
  const WingModel wing = load_wing_model(asset_path("moth/model.toml"));
  EXPECT_DOUBLE_EQ(m.planform.span(), wing.planform->span());
  EXPECT_DOUBLE_EQ(m.reference_area(), 2 * wing.planform->area());
}

TEST(CaseModel, MothModelThatDoesNotExist) {
  const std::string m = testing::input_error(
      [] { model_of(with_motion("planform = \"moth\"\nmodel = \"nowhere/model.toml\"", "kind = \"fixed\"")); });
  EXPECT_EQ(m, "/cases/m.toml:5: [wing] model: no such file '/cases/nowhere/model.toml'");
}

TEST(CaseModel, HeaveMovesTheWingUpAndDown) {
  const CaseModel m = model_of(
      with_motion("span = 1\nchord = 0.2", "kind = \"heave\"\nfrequency_hz = 2\namplitude = 0.1\nphase_deg = 30"));
  const double w = 4 * M_PI, t = 0.07;
  const WingPose p = m.motion->pose(t);
  EXPECT_NEAR(p.origin.z(), 0.1 * std::sin(w * t + 30 * kDeg), 1e-14);
  EXPECT_NEAR(p.velocity.z(), 0.1 * w * std::cos(w * t + 30 * kDeg), 1e-12);
  EXPECT_NEAR(m.motion->period(), 0.5, 1e-15);
}

TEST(CaseModel, PitchTurnsAboutItsPivot) {
  const CaseModel m = model_of(with_motion(
      "span = 1\nchord = 0.2", "kind = \"pitch\"\nfrequency_hz = 1\namplitude_deg = 10\npivot_chord = 0.25"));
  const double t = 0.25;  // the top of the sine: theta = 10 deg, nose up
  const WingPose p = m.motion->pose(t);
  const Vec3 pivot_a(0.05, 0, 0), trailing_edge_a(0.2, 0, 0);
  EXPECT_LT((p.origin + p.T_ia * pivot_a - pivot_a).norm(), 1e-15);  // the pivot stays put
  const Vec3 te = p.origin + p.T_ia * trailing_edge_a;
  EXPECT_NEAR(te.z(), -0.15 * std::sin(10 * kDeg), 1e-14);  // trailing edge down
}

TEST(CaseModel, RootAnglesFlapTheTipUpAndTwistTheTipSection) {
  const CaseModel m = model_of(with_motion(
      "span = 1\nchord = 0.2",
      "kind = \"root_angles\"\nfrequency_hz = 1\ntwist_deg = 8\n[motion.phi_deg]\nsin = [30]"));
  const double t = 0.25;  // phi = 30 deg
  const WingPose p = m.motion->pose(t);
  const Vec3 tip = p.origin + p.T_ia * Vec3(0, 1, 0);
  EXPECT_NEAR(tip.z(), std::sin(30 * kDeg), 1e-14);  // phi > 0 raises the tip
  EXPECT_FALSE(m.motion->rigid());
  std::vector<PointMotion> out(2);
  const std::vector<Vec3> points = {Vec3(0.2, 0, 0), Vec3(0.2, 1, 0)};  // trailing edge at root and tip
  m.motion->shape(points, t, out);
  EXPECT_NEAR(out[0].position.z(), 0.0, 1e-15);                    // no twist at the root
  EXPECT_NEAR(out[1].position.z(), -0.2 * std::sin(8 * kDeg), 1e-14);  // 8 deg nose-up at the tip
}

TEST(CaseModel, TabulatedTwistProfile) {
  const CaseModel m = model_of(with_motion("span = 1\nchord = 0.2",
                                           "kind = \"root_angles\"\nfrequency_hz = 1\ntwist_deg = 10\n"
                                           "[motion.twist_profile]\neta = [0, 0.5, 1]\nfraction = [0, 1, 1]"));
  std::vector<PointMotion> out(1);
  const std::vector<Vec3> mid = {Vec3(0.2, 0.5, 0)};
  m.motion->shape(mid, 0.0, out);
  EXPECT_NEAR(out[0].position.z(), -0.2 * std::sin(10 * kDeg), 1e-14);  // full twist from mid-span on
}

TEST(CaseModel, BadTwistProfileNamesTheCaseLine) {
  const std::string m = testing::input_error([] {
    model_of(with_motion("span = 1\nchord = 0.2",
                         "kind = \"root_angles\"\nfrequency_hz = 1\ntwist_deg = 10\n"
                         "[motion.twist_profile]\neta = [0, 0.7, 0.5]\nfraction = [0, 1, 1]"));
  });
  EXPECT_EQ(m, "/cases/m.toml:14: [motion.twist_profile] eta: expected strictly increasing stations (entry 3)");
}

TEST(CaseModel, NoTwistKeepsTheWingRigid) {
  const CaseModel m = model_of(
      with_motion("span = 1\nchord = 0.2", "kind = \"root_angles\"\nfrequency_hz = 1\n[motion.phi_deg]\nsin = [30]"));
  EXPECT_TRUE(m.motion->rigid());
}

}  // namespace
}  // namespace flapsim
