// A case's solver configuration: every setting of the case reaches AeroConfig, and the defaults are the
// documented ones (docs/case-format.md). The run loop: every step handed on in order, a stop on request,
// and what it hands on is what `flapsim run` writes.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <fstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/case/case_run.hpp"
#include "core/case/case_warnings.hpp"
#include "core/case/run_recorder.hpp"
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

// wings.csv: one row per wing and step whose sum over the wings is the step's forces.csv row (moments about
// the {i} origin in both), the mirror image's side force and roll and yaw moments opposite to the right
// wing's; summary.json's per-wing means add up to the totals' means.
TEST(CaseRun, WingRowsAddUpToTheTotals) {
  testing::ScratchDir dir;
  {
    StagedOutput out(dir.path() / "run");
    CaseRunOptions options;
    options.snapshots = false;
    CaseRun(parse_case(test_support::small_flap_case_toml(1), "/cases/flap.toml")).run(out, options);
    out.commit();
  }
  const CsvTable forces = CsvTable::read((dir.path() / "run/forces.csv").string());
  const CsvTable wings = CsvTable::read((dir.path() / "run/wings.csv").string());
  ASSERT_EQ(wings.rows(), 2 * forces.rows());
  const std::vector<std::string> columns = {"Fx", "Fy", "Fz", "Mx", "My", "Mz", "L", "D", "Y", "power"};
  for (std::size_t r = 0; r < forces.rows(); ++r) {
    const std::size_t right = 2 * r, left = 2 * r + 1;
    ASSERT_EQ(wings.integer(right, "step"), forces.integer(r, "step"));
    EXPECT_EQ(wings.text(right, "wing"), "right");
    EXPECT_EQ(wings.text(left, "wing"), "right (mirror)");
    for (const std::string& c : columns) {
      const double a = wings.number(right, c), b = wings.number(left, c), total = forces.number(r, c);
      EXPECT_NEAR(a + b, total, 1e-9 * (std::abs(a) + std::abs(b)) + 1e-15) << c << ", step " << r;
      const bool odd = c == "Fy" || c == "Mx" || c == "Mz" || c == "Y";  // change sign under y -> -y
      EXPECT_NEAR(odd ? a + b : a - b, 0.0, 1e-9 * (std::abs(a) + std::abs(b)) + 1e-15) << c << ", step " << r;
    }
  }
  const auto summary = nlohmann::json::parse(std::ifstream(dir.path() / "run/summary.json"));
  ASSERT_EQ(summary["wings"].size(), 2u);
  EXPECT_EQ(summary["wings"][1]["name"], "right (mirror)");
  for (const std::string& c : columns) {
    const double sum = summary["wings"][0]["mean"][c].get<double>() + summary["wings"][1]["mean"][c].get<double>();
    EXPECT_NEAR(sum, summary["mean"][c].get<double>(), 1e-12 * summary["rms"][c].get<double>() + 1e-18) << c;
  }
}

// summary.json states the flight condition: U, f and k = pi f c / U, c the mean chord (one wing's area over
// its span: the rectangle's chord, 0.05 m), so k = pi 10 0.05 / 3; and it names every number's unit.
TEST(RunRecorder, TheSummaryStatesTheFlightConditionAndTheUnits) {
  const CaseSpec spec = parse_case(test_support::small_flap_case_toml(1), "/cases/flap.toml");
  CaseRun run(spec);
  RunRecorder recorder(run, 1);
  run.run_steps([&](const CaseStep& s) { return recorder.record(s), true; });
  const auto j = summary_json(recorder.summary(0.0));
  EXPECT_EQ(j["speed"], 3.0);
  EXPECT_EQ(j["frequency"], 10.0);
  EXPECT_NEAR(j["reference"]["mean_chord"].get<double>(), 0.05, 1e-15);
  EXPECT_NEAR(j["reduced_frequency"].get<double>(), M_PI * 10 * 0.05 / 3, 1e-12);
  EXPECT_EQ(j["units"]["Fz"], "N");
  EXPECT_EQ(j["units"]["My"], "N m");
  EXPECT_EQ(j["units"]["CL"], "1");
  EXPECT_EQ(j["units"]["work"], "J");
  EXPECT_EQ(j["units"]["frequency"], "Hz");
  for (const auto& [field, value] : j["mean"].items()) EXPECT_TRUE(j["units"].contains(field)) << field;

  const auto fixed = summary_json(RunRecorder(CaseRun(spec_with("")), 1).summary(0.0));
  EXPECT_TRUE(fixed["frequency"].is_null());
  EXPECT_TRUE(fixed["reduced_frequency"].is_null());
}

// CaseRun::run builds its summary.json with the same recorder: but for the wall time and the files
// written, the summary of a run in memory is the one written.
TEST(RunRecorder, AnInMemoryRunHasTheSummaryRunWrites) {
  const CaseSpec spec = parse_case(test_support::small_flap_case_toml(2), "/cases/flap.toml");
  CaseRun memory(spec);
  RunRecorder recorder(memory, 1);
  memory.run_steps([&](const CaseStep& s) { return recorder.record(s), true; });
  testing::ScratchDir dir;
  StagedOutput out(dir.path() / "run");
  CaseRun written(spec);
  CaseRunOptions options;
  options.snapshots = false;
  auto expected = summary_json(written.run(out, options));
  auto got = summary_json(recorder.summary(0.0));
  for (auto* j : {&expected, &got}) j->erase("wall_time_s"), j->erase("outputs");
  EXPECT_EQ(got, expected);
  EXPECT_FALSE(got["wing_beat"].is_null());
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
