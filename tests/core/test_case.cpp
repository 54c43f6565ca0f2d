// Case files that are right: every key lands in its CaseSpec field, in SI units and radians, defaults fill
// what is left out, and [time] resolves dt and steps.
#include <gtest/gtest.h>

#include <cmath>

#include "core/case/case_spec.hpp"
#include "test_case_files.hpp"

namespace flapsim {
namespace {

using testing::ScratchDir;

constexpr double kDeg = M_PI / 180.0;

const char* kMinimal = R"(
[flow]
speed = 10
[wing]
span = 1.0
chord = 0.25
[time]
dt = 0.01
steps = 40
)";

TEST(CaseFile, MinimalCaseTakesTheDefaults) {
  const CaseSpec c = parse_case(kMinimal, "/cases/minimal.toml");
  EXPECT_EQ(c.name, "minimal");
  EXPECT_EQ(c.file, "/cases/minimal.toml");
  EXPECT_DOUBLE_EQ(c.flow.speed, 10.0);
  EXPECT_DOUBLE_EQ(c.flow.density, 1.225);  // sea-level ISA air
  EXPECT_DOUBLE_EQ(c.flow.alpha, 0.0);
  EXPECT_EQ(c.wing.planform, PlanformKind::Rectangle);
  EXPECT_FALSE(c.wing.symmetric);
  EXPECT_EQ(c.wing.wings(), 1);
  EXPECT_DOUBLE_EQ(c.wing.semispan(), 1.0);
  EXPECT_EQ(c.lattice.n_chord, 4);
  EXPECT_EQ(c.lattice.n_span, 8);
  EXPECT_EQ(c.lattice.chordwise, Spacing::Uniform);
  EXPECT_EQ(c.motion.kind, MotionKind::Fixed);
  EXPECT_FALSE(c.motion.periodic());
  EXPECT_EQ(c.wake.model, WakeModel::free);
  EXPECT_DOUBLE_EQ(c.time.dt, 0.01);
  EXPECT_EQ(c.time.steps, 40);
}

TEST(CaseFile, StructureSectionIsOptional) {
  EXPECT_FALSE(parse_case(kMinimal, "/cases/minimal.toml").structure);
  const CaseSpec c = parse_case(std::string(kMinimal) + "[structure]\nmodel = \"moth\"\nskin = \"plate\"\nmodes = 6\n",
                                "/cases/with_structure.toml");
  ASSERT_TRUE(c.structure);
  EXPECT_EQ(c.structure->skin, SkinModel::Plate);
  EXPECT_EQ(c.structure->modes, 6);
}

TEST(CaseFile, EveryKeyOfAHeaveCaseLandsInItsField) {
  const CaseSpec c = parse_case(R"(
name = "plunge"
description = "a heaving plate"
[flow]
speed = 3.5
density = 1000.0
alpha_deg = 4.0
beta_deg = -2.0
[wing]
planform = "ellipse"
span = 0.5
chord = 0.1
symmetric = false
[lattice]
chordwise = 6
spanwise = 10
spacing_chordwise = "cosine"
spacing_spanwise = "cosine"
[motion]
kind = "heave"
frequency_hz = 2.0
amplitude = 0.05
phase_deg = 90
[wake]
model = "prescribed"
core_radius = 0.001
shed_fraction = 0.3
[time]
steps_per_cycle = 40
cycles = 2.5
)",
                                "/x/heave.toml");
  EXPECT_EQ(c.name, "plunge");
  EXPECT_DOUBLE_EQ(c.flow.speed, 3.5);
  EXPECT_DOUBLE_EQ(c.flow.density, 1000.0);
  EXPECT_DOUBLE_EQ(c.flow.alpha, 4.0 * kDeg);
  EXPECT_DOUBLE_EQ(c.flow.beta, -2.0 * kDeg);
  EXPECT_EQ(c.wing.planform, PlanformKind::Ellipse);
  EXPECT_FALSE(c.wing.symmetric);
  EXPECT_EQ(c.wing.wings(), 1);
  EXPECT_DOUBLE_EQ(c.wing.semispan(), 0.5);  // one wing: span is root to tip
  EXPECT_DOUBLE_EQ(c.wing.chord, 0.1);
  EXPECT_EQ(c.lattice.n_chord, 6);
  EXPECT_EQ(c.lattice.n_span, 10);
  EXPECT_EQ(c.lattice.chordwise, Spacing::Cosine);
  EXPECT_EQ(c.lattice.spanwise, Spacing::Cosine);
  EXPECT_EQ(c.motion.kind, MotionKind::Heave);
  EXPECT_DOUBLE_EQ(c.motion.frequency_hz, 2.0);
  EXPECT_DOUBLE_EQ(c.motion.amplitude, 0.05);
  EXPECT_DOUBLE_EQ(c.motion.phase, 0.5 * M_PI);
  EXPECT_EQ(c.wake.model, WakeModel::prescribed);
  EXPECT_DOUBLE_EQ(c.wake.core_radius, 0.001);
  EXPECT_DOUBLE_EQ(c.wake.shed_fraction, 0.3);
  EXPECT_DOUBLE_EQ(c.time.dt, 0.5 / 40);  // period 0.5 s over 40 steps
  EXPECT_EQ(c.time.steps, 101);           // t = 0 and 2.5 cycles of 40 steps
}

TEST(CaseFile, PitchAmplitudeIsInDegreesAtTheEdgeAndRadiansInside) {
  const CaseSpec c = parse_case(R"(
[flow]
speed = 1
[wing]
span = 4
chord = 1
[motion]
kind = "pitch"
frequency_hz = 0.5
amplitude_deg = 10
pivot_chord = 0.25
[time]
dt = 0.05
cycles = 3
)",
                                "/x/pitch.toml");
  EXPECT_EQ(c.motion.kind, MotionKind::Pitch);
  EXPECT_DOUBLE_EQ(c.motion.amplitude, 10 * kDeg);
  EXPECT_DOUBLE_EQ(c.motion.pivot_chord, 0.25);
  EXPECT_DOUBLE_EQ(c.motion.phase, 0.0);
  EXPECT_EQ(c.time.steps, 121);  // t = 0 and 3 periods of 2 s at 0.05 s
}

TEST(CaseFile, InlineRootAnglesAreFourierSeriesInDegrees) {
  const CaseSpec c = parse_case(R"(
[flow]
speed = 3.36
[wing]
span = 0.0968
chord = 0.0184
symmetric = true
[motion]
kind = "root_angles"
frequency_hz = 22.2
twist_deg = -5
[motion.phi_deg]
sin = [50.0]
[motion.theta_deg]
mean = 10
cos = [0.0, 4.0]
[time]
dt = 9.127e-4
steps = 149
)",
                                "/x/flap.toml");
  const double f = 22.2, w = 2 * M_PI * f;
  ASSERT_EQ(c.motion.kind, MotionKind::RootAngles);
  EXPECT_TRUE(c.wing.symmetric);
  EXPECT_EQ(c.wing.wings(), 2);
  EXPECT_DOUBLE_EQ(c.wing.semispan(), 0.0484);  // span is tip to tip of the pair
  EXPECT_DOUBLE_EQ(c.motion.frequency_hz, f);
  EXPECT_TRUE(c.motion.source.empty());
  for (double t : {0.0, 0.003, 0.0171}) {
    const SignalValue phi = c.motion.angles.phi->at(t);  // 50 deg sin(w t)
    EXPECT_NEAR(phi.value, 50 * kDeg * std::sin(w * t), 1e-12);
    EXPECT_NEAR(phi.rate, 50 * kDeg * w * std::cos(w * t), 1e-9);
    EXPECT_NEAR(phi.accel, -50 * kDeg * w * w * std::sin(w * t), 1e-6);
    EXPECT_NEAR(c.motion.angles.theta->at(t).value, (10 + 4 * std::cos(2 * w * t)) * kDeg, 1e-12);
    EXPECT_DOUBLE_EQ(c.motion.angles.psi->at(t).value, 0.0);
    EXPECT_DOUBLE_EQ(c.motion.angles.twist->at(t).value, -5 * kDeg);
  }
}

const char* kFlapFile = R"(
name = "flap"
frequency_hz = 20.0
source = "test"
[phi_deg]
mean = 5
sin = [30.0]
[psi_deg]
cos = [20.0]
[twist_deg]
sin = [0.0, 2.0]
)";

TEST(CaseFile, RootAnglesFromAKinematicsFileTakeItsFrequency) {
  ScratchDir dir;
  dir.write("kin/flap.toml", kFlapFile);
  const auto path = dir.write("case.toml", R"(
[flow]
speed = 2
[wing]
span = 0.05
chord = 0.02
[motion]
kind = "root_angles"
file = "kin/flap.toml"
[time]
steps_per_cycle = 50
steps = 10
)");
  const CaseSpec c = load_case(path);
  const double w = 2 * M_PI * 20.0;
  EXPECT_DOUBLE_EQ(c.motion.frequency_hz, 20.0);
  EXPECT_EQ(c.motion.source, (dir.path() / "kin/flap.toml").lexically_normal());
  EXPECT_DOUBLE_EQ(c.time.dt, 1.0 / (20.0 * 50));
  const double t = 0.0123;
  EXPECT_NEAR(c.motion.angles.phi->at(t).value, (5 + 30 * std::sin(w * t)) * kDeg, 1e-12);
  EXPECT_NEAR(c.motion.angles.psi->at(t).value, 20 * std::cos(w * t) * kDeg, 1e-12);
  EXPECT_NEAR(c.motion.angles.twist->at(t).value, 2 * std::sin(2 * w * t) * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(c.motion.angles.theta->at(t).value, 0.0);
}

TEST(CaseFile, RootAnglesFromACsvTableAreSplinesThroughItsRows) {
  ScratchDir dir;
  std::string csv = "# one period\nt_over_T,psi_deg,theta_deg,phi_deg\n";
  for (int i = 0; i < 16; ++i) {
    const double u = i / 16.0;
    csv += std::to_string(u) + ",0," + std::to_string(10 * std::cos(2 * M_PI * u)) + "," +
           std::to_string(40 * std::sin(2 * M_PI * u)) + "\n";
  }
  dir.write("table.csv", csv);
  const auto path = dir.write("case.toml", R"(
[flow]
speed = 2
[wing]
span = 0.05
chord = 0.02
[motion]
kind = "root_angles"
frequency_hz = 25
csv = "table.csv"
twist_deg = 3
[time]
dt = 0.001
cycles = 2
)");
  const CaseSpec c = load_case(path);
  EXPECT_EQ(c.time.steps, 81);  // t = 0 and 2 periods of 0.04 s
  const double T = 1.0 / 25;
  EXPECT_DOUBLE_EQ(c.motion.angles.phi->period(), T);
  // std::to_string keeps 6 decimals: the rows are the sampled values to within 5e-7 degrees.
  for (int i = 0; i < 16; ++i) {
    const double u = i / 16.0;
    EXPECT_NEAR(c.motion.angles.phi->at(u * T).value, 40 * std::sin(2 * M_PI * u) * kDeg, 2e-8);
    EXPECT_NEAR(c.motion.angles.theta->at(u * T).value, 10 * std::cos(2 * M_PI * u) * kDeg, 2e-8);
  }
  // Between the rows the spline follows the sine it samples (16 rows, quintic: within 1e-4 of the amplitude).
  EXPECT_NEAR(c.motion.angles.phi->at(0.3 * T).value, 40 * std::sin(0.6 * M_PI) * kDeg, 1e-4 * 40 * kDeg);
  EXPECT_DOUBLE_EQ(c.motion.angles.twist->at(0.01).value, 3 * kDeg);
}

TEST(CaseFile, AssetPrefixNamesAShippedFile) {
  ScratchDir dir;
  dir.write("kinematics/k.toml", kFlapFile);
  setenv("FLAPSIM_ASSETS", dir.path().c_str(), 1);
  const CaseSpec c = parse_case(R"(
[flow]
speed = 2
[wing]
span = 0.05
chord = 0.02
[motion]
kind = "root_angles"
file = "asset:kinematics/k.toml"
[time]
dt = 0.001
steps = 3
)",
                                "/nowhere/case.toml");
  unsetenv("FLAPSIM_ASSETS");
  EXPECT_EQ(c.motion.source, (dir.path() / "kinematics/k.toml").lexically_normal());
}

}  // namespace
}  // namespace flapsim
