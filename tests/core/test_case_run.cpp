// A case's solver configuration: every setting of the case reaches AeroConfig, and the defaults are the
// documented ones (docs/case-format.md).
#include <gtest/gtest.h>

#include <cmath>

#include "core/case/case_run.hpp"

namespace flapsim {
namespace {

const char* kCase = R"(
[flow]
speed = 4.0
density = 1.1
alpha_deg = 3.0
[wing]
span = 0.6
chord = 0.1
symmetric = true
[lattice]
chordwise = 3
spanwise = 4
[wake]
model = "prescribed"
%s
[time]
dt = 0.002
steps = 7
)";

CaseSpec spec_with(const std::string& wake_keys) {
  char text[1024];
  std::snprintf(text, sizeof text, kCase, wake_keys.c_str());
  return parse_case(text, "/cases/run.toml");
}

TEST(CaseRun, EveryCaseSettingReachesTheSolver) {
  const CaseSpec spec = spec_with("core_radius = 0.002\nshed_fraction = 0.3");
  const CaseModel model = build_case_model(spec);
  const AeroConfig c = aero_config(spec, model);
  ASSERT_EQ(c.wings.size(), 1u);
  EXPECT_EQ(c.wings[0].lattice.panels(), 12);
  EXPECT_TRUE(c.symmetric);
  EXPECT_DOUBLE_EQ(c.freestream.speed, 4.0);
  EXPECT_DOUBLE_EQ(c.freestream.alpha, 3.0 * M_PI / 180);
  EXPECT_DOUBLE_EQ(c.density, 1.1);
  EXPECT_DOUBLE_EQ(c.dt, 0.002);
  EXPECT_EQ(c.steps, 7);
  EXPECT_EQ(c.wake, WakeModel::prescribed);
  EXPECT_DOUBLE_EQ(c.wake_core_radius, 0.002);  // the bound rings keep their default
  EXPECT_NEAR(c.core_radius, 0.25 * 0.1 / 3, 1e-15);
  EXPECT_DOUBLE_EQ(c.shed_fraction, 0.3);
  EXPECT_NEAR(c.reference_area, 0.6 * 0.1, 1e-15);  // both wings
}

TEST(CaseRun, CoreRadiusDefaultsToAQuarterOfTheShortestPanelSide) {
  const CaseSpec spec = spec_with("");
  const AeroConfig c = aero_config(spec, build_case_model(spec));
  // Panels 0.1 / 3 m chordwise by 0.3 / 4 m spanwise: a quarter of 0.0333 m.
  EXPECT_NEAR(c.core_radius, 0.25 * 0.1 / 3, 1e-15);
  EXPECT_EQ(c.wake_core_radius, 0.0);  // the solver's default (AeroSolver.WakeCoreFollowsTheMedianPanel)
  EXPECT_DOUBLE_EQ(c.shed_fraction, 0.25);
}

TEST(CaseRun, MakingARunBuildsTheSolverAtStepZero) {
  const CaseRun run(spec_with(""));
  EXPECT_EQ(run.solver().step(), 0);
  EXPECT_EQ(run.solver().wing_count(), 1);
  EXPECT_NEAR(run.solver().reference_area(), 0.06, 1e-15);
  EXPECT_NEAR(run.solver().reference_speed(), 4.0, 1e-15);
}

}  // namespace
}  // namespace flapsim
