// A case's solver configuration: every setting of the case reaches AeroConfig, and the defaults are the
// documented ones (docs/case-format.md). The run loop: every step handed on in order, a stop on request,
// and what it hands on is what `flapsim run` writes.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <vector>

#include "core/case/case_run.hpp"
#include "core/case/case_warnings.hpp"
#include "core/common/stop_request.hpp"
#include "core/io/csv_table.hpp"
#include "tests/core/test_case_files.hpp"
#include "tests/support/small_flap_case.hpp"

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

TEST(RunSteps, HandsOnEveryStepInOrder) {
  const CaseSpec spec = spec_with("");
  std::vector<int> indices, steps;
  std::vector<double> times;
  const int done = run_steps(spec, [&](const CaseStep& s) {
    indices.push_back(s.index);
    steps.push_back(s.snapshot.step);
    times.push_back(s.forces.t);
    EXPECT_EQ(s.coupling, nullptr);  // a rigid wing: no free-wing iteration
    EXPECT_EQ(s.beat.iterations, 1);
    return true;
  });
  EXPECT_EQ(done, 7);
  ASSERT_EQ(indices.size(), 7u);
  for (int k = 0; k < 7; ++k) {
    EXPECT_EQ(indices[k], k);
    EXPECT_EQ(steps[k], k);
    EXPECT_NEAR(times[k], k * 0.002, 1e-15);  // step k solves at t = k dt
  }
}

TEST(RunSteps, StopsAfterTheStepWhoseCallbackSaysSo) {
  CaseRun run(spec_with(""));
  int seen = 0;
  EXPECT_EQ(run.run_steps([&](const CaseStep& s) { return ++seen, s.index < 2; }), 3);
  EXPECT_EQ(seen, 3);
  EXPECT_EQ(run.solver().step(), 3);
}

// The loop hands on the rows `flapsim run` writes: the same runs give the same numbers, to the bit.
TEST(RunSteps, HandsOnWhatTheRunWrites) {
  const CaseSpec spec = parse_case(test_support::small_flap_case_toml(1), "/cases/flap.toml");
  std::vector<ForceRow> handed;
  std::vector<double> phi;
  run_steps(spec, [&](const CaseStep& s) {
    handed.push_back(s.forces);
    phi.push_back(s.beat.phi);
    return true;
  });
  testing::ScratchDir dir;
  StagedOutput out(dir.path() / "run");
  CaseRun run(spec);
  CaseRunOptions options;
  options.snapshots = false;
  const RunSummary summary = run.run(out, options);
  ASSERT_EQ(summary.rows.size(), handed.size());
  ASSERT_EQ(handed.size(), static_cast<std::size_t>(spec.time.steps));
  for (std::size_t k = 0; k < handed.size(); ++k) {
    EXPECT_EQ(summary.rows[k].columns(), handed[k].columns()) << "step " << k;
    EXPECT_EQ(phi[k], spec.motion.angles.phi->at(handed[k].t).value);  // the wing-beat row of the same step
  }
}

// A signal while a StopRequest exists ends the run before the next step: the summary says "interrupted"
// with the signal and the last step, and the files hold every step before it, each row whole.
TEST(CaseRun, AStopRequestEndsTheRunWithTheStepsSoFar) {
  testing::ScratchDir dir;
  StagedOutput out(dir.path() / "run");
  CaseRun run(spec_with(""));
  CaseRunOptions options;
  options.on_step = [](int done) {
    if (done == 3) std::raise(SIGHUP);
  };
  const StopRequest stop;
  const RunSummary summary = run.run(out, options);
  EXPECT_EQ(summary.status, "interrupted");
  EXPECT_EQ(summary.signal, SIGHUP);
  EXPECT_EQ(summary.error, "interrupted by SIGHUP after step 2 (t = 0.004 s)");
  EXPECT_EQ(summary.rows.size(), 3u);  // steps 0, 1, 2 of 7
  EXPECT_EQ(CsvTable::read(out.file("forces.csv").string()).rows(), 3u);
}

TEST(RunSteps, WithoutAStopRequestASignalIsNotPolled) {
  EXPECT_NO_THROW(throw_if_stop_requested());  // no request: nothing recorded, nothing thrown
}

// What a run can know before its first step (docs/outputs.md): one step of a root-angle motion leaves the
// wing-beat plot without its two points; a dt above half the period cannot follow the motion.
TEST(CaseWarnings, TooFewStepsForTheWingBeatAreFoundBeforeTheRun) {
  CaseSpec one = parse_case(test_support::small_flap_case_toml(1), "/cases/flap.toml");  // 10 Hz, 8 steps a beat
  EXPECT_EQ(last_period_steps(one), 9);  // t = 0 .. T: 9 steps of T/8
  EXPECT_TRUE(case_warnings(one).empty());
  one.time.steps = 1;
  EXPECT_EQ(last_period_steps(one), 1);
  EXPECT_EQ(case_warnings(one), (std::vector<std::string>{
                                    "the run is shorter than one cycle: the statistics cover every step",
                                    "the last wing beat has 1 step: wing_beat.png needs two, so there will be none"}));
  CaseSpec coarse = parse_case(test_support::small_flap_case_toml(3), "/cases/flap.toml");
  coarse.time.dt = 0.15;  // 1.5 periods of 0.1 s
  EXPECT_EQ(last_period_steps(coarse), 1);
  const std::vector<std::string> w = case_warnings(coarse);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0], "[time] dt = 0.15 s is more than half the motion's period (0.1 s): fewer than two steps a period "
                  "cannot follow the motion");
  EXPECT_EQ(w[1], "the last wing beat has 1 step: wing_beat.png needs two, so there will be none");
}

}  // namespace
}  // namespace flapsim
