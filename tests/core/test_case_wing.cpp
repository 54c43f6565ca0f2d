// The wing's shape and the hover scale through a case file: [wing] sections and camber reach the lattice
// and the reference area, and [flow] speed = 0 is scaled by reference_speed or the wing's mean tip speed.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/aero/reference_speed.hpp"
#include "core/case/case_run.hpp"
#include "core/common/units.hpp"
#include "core/io/staged_output.hpp"
#include "tests/core/test_case_files.hpp"

namespace flapsim {
namespace {

std::string fixed_case(const std::string& flow, const std::string& wing) {
  return "[flow]\n" + flow + "\n[wing]\n" + wing + R"(
[lattice]
chordwise = 4
spanwise = 6
[wake]
model = "prescribed"
[time]
dt = 0.01
steps = 2
)";
}

const std::string kSections = R"(symmetric = true
sections = [
  {y = 0.0, chord = 1.0, twist_deg = 4.0},
  {y = 2.0, x_le = 0.5, z_le = 0.2, chord = 0.5},
  {y = 3.0, x_le = 1.0, z_le = 0.5, chord = 0.25, twist_deg = -6.0},
])";

TEST(CaseWing, SectionsGiveTheLatticeAndTheReferenceArea) {
  const CaseSpec spec = parse_case(fixed_case("speed = 10.0", kSections), "/cases/sections.toml");
  ASSERT_TRUE(spec.wing.sections.has_value());
  const CaseModel model = build_case_model(spec);
  const Lattice& l = model.lattice;
  // Area: the chord integrated over the span, trapezoids between sections: 2 (1 + 0.5) / 2 + 1 (0.5 + 0.25) / 2.
  EXPECT_NEAR(model.planform.area(), 1.875, 1e-12);
  EXPECT_NEAR(aero_config(spec, model).reference_area, 2 * 1.875, 1e-12);  // both wings
  // The root and tip chords: leading edges where the sections put them, trailing edges a chord behind along
  // the twisted chord line (nose up: trailing edge down, z = z_le - c sin(twist)).
  const Vec3 root_te = l.corners[l.node(l.n_chord, 0)];
  EXPECT_NEAR(root_te.x(), std::cos(4 * kRadPerDeg), 1e-12);
  EXPECT_NEAR(root_te.z(), -std::sin(4 * kRadPerDeg), 1e-12);
  const Vec3 tip_le = l.corners[l.node(0, l.n_span)], tip_te = l.corners[l.node(l.n_chord, l.n_span)];
  EXPECT_NEAR((tip_le - Vec3(1.0, 3.0, 0.5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(tip_te.z() - tip_le.z(), 0.25 * std::sin(6 * kRadPerDeg), 1e-12);  // nose down at the tip
  // The kink at y = 2 falls on a station.
  bool on_station = false;
  for (int j = 0; j <= l.n_span; ++j) on_station |= std::abs(l.corners[l.node(0, j)].y() - 2.0) < 1e-12;
  EXPECT_TRUE(on_station);
}

TEST(CaseWing, CamberMakesTheChordsFollowTheMeanLine) {
  // NACA 2412 (NACA Report 460): z/c = m/p^2 (2 p x - x^2) ahead of p = 0.4, m = 0.02; at x/c = 0.25 (the
  // first interior chordwise node of 4 uniform panels) z/c = 0.02 / 0.16 (0.2 - 0.0625) = 0.0171875.
  const double expected = 0.02 / 0.16 * (2 * 0.4 * 0.25 - 0.25 * 0.25);
  for (const std::string& wing : {std::string("span = 4.0\nchord = 1.0\ncamber = \"NACA2412\""),
                                  std::string("sections = [{y = 0.0, chord = 1.0}, {y = 2.0, chord = 1.0}]\n"
                                              "camber = \"naca2412\"")}) {
    const CaseModel model = build_case_model(parse_case(fixed_case("speed = 10.0", wing), "/cases/camber.toml"));
    const Lattice& l = model.lattice;
    for (int j = 0; j <= l.n_span; ++j) EXPECT_NEAR(l.corners[l.node(1, j)].z(), expected, 1e-12) << wing;
    EXPECT_NEAR(l.corners[l.node(l.n_chord, 0)].z(), 0.0, 1e-15);
  }
  // A table: linear between its points.
  const CaseModel table = build_case_model(parse_case(
      fixed_case("speed = 10.0", "span = 4.0\nchord = 1.0\ncamber = {x_c = [0.0, 0.5, 1.0], z_c = [0.0, 0.04, 0.0]}"),
      "/cases/table.toml"));
  EXPECT_NEAR(table.lattice.corners[table.lattice.node(1, 0)].z(), 0.02, 1e-12);
  EXPECT_NEAR(table.lattice.corners[table.lattice.node(2, 0)].z(), 0.04, 1e-12);
}

TEST(CaseHover, ReferenceSpeedGivenOrTheMeanTipSpeed) {
  const std::string flapping = R"(
[motion]
kind = "root_angles"
frequency_hz = 2.0
[motion.phi_deg]
sin = [30.0]
)";
  const auto config = [&](const std::string& flow) {
    std::string text = fixed_case(flow, "span = 2.0\nchord = 0.5");
    text.insert(text.find("[wake]"), flapping);
    const CaseSpec spec = parse_case(text, "/cases/hover.toml");
    return aero_config(spec, build_case_model(spec));
  };
  // Ellington's mean tip speed of a sinusoidal flap phi0 sin(2 pi f t): 2 Phi f R, Phi = 2 phi0 (as
  // Hover.TheReferenceSpeedNeedsAFlappingWing), R = 2 m to the tip chord's midpoint.
  const AeroConfig hover = config("speed = 0.0");
  EXPECT_NEAR(hover.reference_speed / (2 * (60 * kRadPerDeg) * 2.0 * 2.0), 1.0, 1e-4);
  EXPECT_EQ(hover.freestream.speed, 0.0);
  EXPECT_EQ(config("speed = 0.0\nreference_speed = 3.5").reference_speed, 3.5);
  EXPECT_EQ(config("speed = 4.0").reference_speed, 0.0);  // the solver's default: U
}

TEST(CaseHover, TheShippedHoverCaseLiftsAndConvergesOverBeats) {
  // assets/cases/hover_flap.toml (docs/aero.md, Hover): the beat-mean vertical force is positive in every beat
  // and, once the downwash has built up (after the first beat), changes by less than 3 % from beat to beat,
  // as Hover.AFlappingWingWithoutFreestreamConvergesOverBeats asserts for the same motion through the API.
  CaseSpec spec = load_case(asset_path("cases/hover_flap.toml"));
  const int per_beat = 20, beats = 4;
  ASSERT_EQ(spec.time.steps, per_beat * beats + 1);
  CaseRun run(spec);
  EXPECT_NEAR(run.solver().reference_speed(), mean_tip_speed(run.solver().config().wings.front()), 1e-12);
  std::vector<double> beat_mean(beats, 0.0);
  run.run_steps([&](const CaseStep& s) {
    if (s.index < per_beat * beats) beat_mean[s.index / per_beat] += s.forces.loads.force_i.z() / per_beat;
    return true;
  });
  for (int k = 0; k < beats; ++k) EXPECT_GT(beat_mean[k], 0) << "beat " << k + 1;
  for (int k = 2; k < beats; ++k)
    EXPECT_LT(std::abs(beat_mean[k] - beat_mean[k - 1]), 0.03 * beat_mean[k]) << "beat " << k + 1;
}

}  // namespace
}  // namespace flapsim
