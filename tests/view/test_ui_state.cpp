// The interactive session's state without pixels: case parameters read from and applied to a case, settings
// applied by a script or the panels, input events and their bounded queue, the run controller's restart,
// and the scene the state drives.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "app/view/input_event.hpp"
#include "app/view/run_controller.hpp"
#include "app/view/session_scene.hpp"
#include "app/view/ui_state.hpp"
#include "core/case/case_spec.hpp"
#include "core/io/staged_output.hpp"
#include "core/kinematics/scaled_signal.hpp"
#include "tests/core/test_case_files.hpp"
#include "tests/support/small_flap_case.hpp"

namespace flapsim {
namespace {

using testing::input_error;
using view::InputEvent;

constexpr double kDeg = M_PI / 180.0;

CaseSpec flap_case(int cycles = 1) { return parse_case(test_support::small_flap_case_toml(cycles), "/cases/flap.toml"); }

TEST(ScaledSignal, ScalesTheSwingAboutTheMeanAndTheTime) {
  // f(t) = 0.3 + sin(2 pi 2 t): mean 0.3, amplitude 1, period 0.5 s.
  const auto base = std::make_shared<FourierSignal>(2.0, 0.3, std::vector<double>{}, std::vector<double>{1.0});
  const ScaledSignal g(base, 1.5, 2.0);  // g(t) = 0.3 + 1.5 sin(2 pi 4 t)
  EXPECT_NEAR(g.period(), 0.25, 1e-15);
  for (double t : {0.01, 0.07, 0.2}) {
    const double w = 2 * M_PI * 4;
    EXPECT_NEAR(g.at(t).value, 0.3 + 1.5 * std::sin(w * t), 1e-12);
    EXPECT_NEAR(g.at(t).rate, 1.5 * w * std::cos(w * t), 1e-9);
    EXPECT_NEAR(g.at(t).accel, -1.5 * w * w * std::sin(w * t), 1e-6);
  }
  const SignalSwing swing = signal_swing(g);
  EXPECT_NEAR(swing.mean, 0.3, 1e-12);
  EXPECT_NEAR(swing.amplitude, 1.5, 1e-4);  // 1024 samples of a sine: the peak within cos(pi/256)
}

TEST(CaseParameters, ReadFromTheCase) {
  const view::CaseParameters p = view::parameters_of(flap_case());
  EXPECT_DOUBLE_EQ(p.frequency_hz, 10.0);
  EXPECT_NEAR(p.flap_amplitude_deg, 30.0, 1e-3);
  EXPECT_NEAR(p.pitch_amplitude_deg, 10.0, 1e-3);
  EXPECT_EQ(p.twist_amplitude_deg, 0.0);
  EXPECT_EQ(p.speed, 3.0);
  EXPECT_EQ(p.stiffness_factor, 0.0);
  EXPECT_EQ(p.wake, WakeModel::free);
  const view::ParameterAvailability a = view::availability_of(flap_case());
  EXPECT_TRUE(a.frequency && a.flap && a.pitch);
  EXPECT_FALSE(a.twist || a.structure);
}

TEST(CaseParameters, AppliedToTheCase) {
  const CaseSpec base = flap_case();
  view::CaseParameters p = view::parameters_of(base);
  p.frequency_hz = 20.0;
  p.flap_amplitude_deg = 45.0;
  p.speed = 4.0;
  p.wake = WakeModel::none;
  const CaseSpec s = view::with_parameters(base, p);
  EXPECT_DOUBLE_EQ(s.motion.frequency_hz, 20.0);
  EXPECT_DOUBLE_EQ(s.time.dt, 0.5 * base.time.dt);  // the same 8 steps per beat
  EXPECT_EQ(s.time.steps, base.time.steps);
  EXPECT_NEAR(s.motion.angles.phi->period(), 0.05, 1e-15);
  // phi(t) = 5 + 45 sin(2 pi 20 t) degrees
  EXPECT_NEAR(s.motion.angles.phi->at(0.01).value, (5 + 45 * std::sin(2 * M_PI * 20 * 0.01)) * kDeg, 1e-12);
  EXPECT_NEAR(s.motion.angles.theta->at(0.01).value, 10 * std::cos(2 * M_PI * 20 * 0.01) * kDeg, 1e-12);
  EXPECT_EQ(s.flow.speed, 4.0);
  EXPECT_EQ(s.wake.model, WakeModel::none);
  EXPECT_EQ(view::parameters_of(s).wake, WakeModel::none);
  // Unchanged parameters leave the signals alone.
  EXPECT_EQ(view::with_parameters(base, view::parameters_of(base)).motion.angles.phi, base.motion.angles.phi);
}

TEST(CaseParameters, OutOfRangeOrUnavailable) {
  const CaseSpec base = flap_case();
  view::CaseParameters p = view::parameters_of(base);
  p.twist_amplitude_deg = 5;
  EXPECT_NE(input_error([&] { view::with_parameters(base, p); }).find("twist_amplitude_deg"), std::string::npos);
  p = view::parameters_of(base);
  p.wing = WingCondition::Free;
  EXPECT_NE(input_error([&] { view::with_parameters(base, p); }).find("[structure]"), std::string::npos);
  p = view::parameters_of(base);
  p.speed = 0;
  EXPECT_NE(input_error([&] { view::with_parameters(base, p); }).find("speed"), std::string::npos);
}

TEST(UiSettings, ApplyNamedKeys) {
  view::UiState s;
  s.parameters = view::parameters_of(flap_case());
  view::apply_settings(s, {{"frequency_hz", 12.5}, {"wake", "prescribed"}, {"playing", true}, {"zoom", 100.0},
                         {"field", "circulation"}, {"elevation_deg", -120.0}, {"veins", false},
                         {"wake_style", "surfaces"}},
                     "demo.json: actions[0]");
  EXPECT_EQ(s.parameters.frequency_hz, 12.5);
  EXPECT_EQ(s.parameters.wake, WakeModel::prescribed);
  EXPECT_TRUE(s.playback.playing);
  EXPECT_EQ(1 / s.orbit.distance, view::kMaxZoom);
  EXPECT_EQ(s.orbit.elevation * kDegPerRad, view::kMinElevationDeg);
  EXPECT_EQ(s.draw.field, WingField::Circulation);
  EXPECT_FALSE(s.draw.veins);
  EXPECT_EQ(s.draw.wake_style, WakeStyle::Surfaces);
  // settings_of gives back what apply_settings reads.
  view::UiState copy;
  view::apply_settings(copy, view::settings_of(s), "copy");
  EXPECT_EQ(copy.parameters, s.parameters);
  EXPECT_EQ(copy.orbit, s.orbit);
  EXPECT_EQ(copy.draw, s.draw);
}

TEST(UiSettings, BadKeysLeaveTheStateAlone) {
  view::UiState s;
  const view::UiState before = s;
  EXPECT_EQ(input_error([&] { view::apply_settings(s, {{"speed", 4.0}, {"sped", 4.0}}, "demo.json: actions[2]"); }),
            "demo.json: actions[2]: unknown setting \"sped\"");
  EXPECT_NE(input_error([&] { view::apply_settings(s, {{"speed", 4.0}, {"wake", "strong"}}, "w"); }).find("wake"),
            std::string::npos);
  EXPECT_NE(input_error([&] { view::apply_settings(s, {{"playing", 1}}, "p"); }).find("true or false"), std::string::npos);
  EXPECT_EQ(input_error([&] { view::apply_settings(s, {{"wake_style", "ribbons"}}, "demo.json: actions[1]"); }),
            "demo.json: actions[1]: wake_style: unknown wake style 'ribbons'; valid styles: lines, surfaces");
  EXPECT_EQ(s.parameters, before.parameters);
}

TEST(UiPlayback, AdvancesAtTheBeatRateAndWraps) {
  view::Playback p;
  p.playing = true;
  p.beats_per_second = 0.5;
  view::advance(p, 1.0, 0.1, 0.3);  // half a beat of 0.1 s
  EXPECT_NEAR(p.time, 0.05, 1e-15);
  view::advance(p, 6.0, 0.1, 0.3);  // 0.05 + 0.3: past the end by 0.05
  EXPECT_NEAR(p.time, 0.05, 1e-12);
  p.playing = false;
  view::advance(p, 1.0, 0.1, 0.3);
  EXPECT_NEAR(p.time, 0.05, 1e-12);
}

TEST(InputEvents, ParsedFromJson) {
  const auto events = view::parse_input_events(
      R"([{"type":"down","x":10,"y":20,"button":0},{"type":"wheel","x":1,"y":2,"dy":-1},)"
      R"({"type":"key","key":"ArrowLeft","down":true,"shift":true},{"type":"text","text":"7"}])",
      64, 4096);
  ASSERT_EQ(events.size(), 4u);
  EXPECT_EQ(events[0].type, InputEvent::Type::PointerDown);
  EXPECT_EQ(events[0].x, 10);
  EXPECT_EQ(events[1].wheel_y, -1);
  EXPECT_EQ(events[2].key, "ArrowLeft");
  EXPECT_TRUE(events[2].shift && events[2].down);
  EXPECT_EQ(events[3].text, "7");
}

TEST(InputEvents, MalformedOrOversizedRejected) {
  EXPECT_NE(input_error([] { view::parse_input_events("[{\"type\":\"move\",\"x\":1}]", 64, 4096); }).find("event.y"),
            std::string::npos);
  EXPECT_NE(input_error([] { view::parse_input_events("{not json", 64, 4096); }).find("JSON array"), std::string::npos);
  EXPECT_NE(input_error([] { view::parse_input_events("[{\"type\":\"fly\"}]", 64, 4096); }).find("fly"), std::string::npos);
  EXPECT_NE(input_error([] { view::parse_input_events(std::string(5000, ' '), 64, 4096); }).find("4096 bytes"),
            std::string::npos);
  EXPECT_NE(input_error([] { view::parse_input_events("[{\"type\":\"text\",\"text\":\"1\"},{\"type\":\"text\",\"text\":\"2\"}]", 1, 4096); })
                .find("at most 1 events"),
            std::string::npos);
}

InputEvent move(double x) {
  InputEvent e;
  e.x = x;
  return e;
}
InputEvent down() {
  InputEvent e;
  e.type = InputEvent::Type::PointerDown;
  return e;
}

TEST(EventQueue, CoalescesMovesAndStaysBounded) {
  view::EventQueue q(3);
  q.push({move(1), move(2), move(3)});
  ASSERT_EQ(q.size(), 1u);
  q.push({down(), move(4), down(), move(5)});  // 5 events, 3 kept: the oldest two dropped
  EXPECT_EQ(q.size(), 3u);
  EXPECT_EQ(q.dropped(), 2u);
  const auto taken = q.take();
  ASSERT_EQ(taken.size(), 3u);
  EXPECT_EQ(taken[0].x, 4);
  EXPECT_EQ(taken[1].type, InputEvent::Type::PointerDown);
  EXPECT_EQ(taken[2].x, 5);
  for (int k = 0; k < 100000; ++k) q.push(k % 2 ? move(k) : down());
  EXPECT_EQ(q.size(), 3u);
  EXPECT_TRUE(q.take().size() == 3u && q.size() == 0u);
}

TEST(RunController, RunsAndKeepsEverySnapshot) {
  view::RunController runs;
  const CaseSpec spec = flap_case(1);
  EXPECT_EQ(runs.start(spec), 1);
  ASSERT_TRUE(runs.wait(std::chrono::seconds(60)));
  const view::RunProgress p = runs.progress();
  EXPECT_EQ(p.state, view::RunProgress::State::Finished) << p.message;
  EXPECT_EQ(p.steps_done, spec.time.steps);
  ASSERT_EQ(runs.snapshot_count(), static_cast<std::size_t>(spec.time.steps));
  EXPECT_NEAR(runs.end_time(), (spec.time.steps - 1) * spec.time.dt, 1e-12);
  // The cursor picks the latest snapshot at or before it.
  EXPECT_EQ(runs.snapshot_at(2.5 * spec.time.dt)->step, 2);
  EXPECT_EQ(runs.snapshot_at(-1)->step, 0);
  EXPECT_EQ(runs.snapshot_at(1e9)->step, spec.time.steps - 1);
}

TEST(RunController, ANewRunCancelsTheOld) {
  view::RunController runs;
  runs.start(flap_case(50));  // 401 steps: long enough to be cancelled midway
  while (runs.progress().steps_done < 2) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  CaseSpec second = flap_case(1);
  second.flow.speed = 4.0;
  EXPECT_EQ(runs.start(second), 2);
  ASSERT_TRUE(runs.wait(std::chrono::seconds(60)));
  const view::RunProgress p = runs.progress();
  EXPECT_EQ(p.generation, 2);
  EXPECT_EQ(p.state, view::RunProgress::State::Finished) << p.message;
  EXPECT_EQ(p.steps, second.time.steps);
  // Only the second run's snapshots, all of them.
  ASSERT_EQ(runs.snapshot_count(), static_cast<std::size_t>(second.time.steps));
  EXPECT_EQ(runs.snapshots().front()->step, 0);
}

TEST(RunController, ABadCaseFails) {
  view::RunController runs;
  CaseSpec spec = flap_case(1);
  spec.structure = StructureOptions{};
  spec.structure->model = "/nonexistent/model.toml";
  runs.start(spec);
  ASSERT_TRUE(runs.wait(std::chrono::seconds(60)));
  EXPECT_EQ(runs.progress().state, view::RunProgress::State::Failed);
  EXPECT_FALSE(runs.progress().message.empty());
  EXPECT_EQ(runs.snapshot_count(), 0u);
}

// A hand-made snapshot: one wing of 2 x 3 flat panels with a 2-row wake.
AeroSnapshot flat_snapshot() {
  WingSnapshot w;
  w.n_chord = 2;
  w.n_span = 3;
  w.wake_rows = 2;
  for (int i = 0; i <= 2; ++i)
    for (int j = 0; j <= 3; ++j) w.corners.emplace_back(0.01 * i, 0.02 * j, 0.0);
  for (int k = 0; k < 6; ++k) {
    w.circulation.push_back(0.1 * k);
    w.delta_cp.push_back(k - 2.0);
  }
  for (int r = 0; r <= 2; ++r)
    for (int j = 0; j <= 3; ++j) w.wake_nodes.emplace_back(0.03 + 0.01 * r, 0.02 * j, 0.0);
  w.wake_circulation = {0.1, -0.2, 0.3, 0.0, 0.05, -0.4};
  AeroSnapshot s;
  s.time = 0.25;
  s.wings = {w};
  return s;
}

scene::WingSceneScales scales_of(const AeroSnapshot& snap) {
  scene::WingSceneScaler scaler(WingField::DeltaCp);
  scaler.add(snap);
  return scaler.scales();
}

const Vec3 kFlow{3, 0, 0};  // V_inf, m/s

TEST(SessionScene, DrawsTheWingAndWakeAsTheStateSays) {
  const AeroSnapshot snap = flat_snapshot();
  view::UiState state;
  const scene::Scene all = view::session_scene(snap, state, scales_of(snap), kFlow, 16.0 / 9);
  ASSERT_EQ(all.colour_bars.size(), 1u);
  EXPECT_EQ(all.colour_bars[0].title, scene::field_title(WingField::DeltaCp));
  EXPECT_EQ(*all.time, 0.25);
  EXPECT_EQ(all.camera.viewport.left, view::kPanelWidthFraction);  // right of the panels

  view::apply_settings(state, {{"wake_visible", false}}, "test");
  const scene::Scene no_wake = view::session_scene(snap, state, scales_of(snap), kFlow, 16.0 / 9);
  // The wake's lines: (wake_rows + 1) n_span spanwise + wake_rows (n_span + 1) streamwise (wing_scene.hpp).
  EXPECT_EQ(all.segments.size() - no_wake.segments.size(), 3u * 3 + 2u * 4);
  view::apply_settings(state, {{"panel_edges", false}, {"field", "circulation"}}, "test");
  const scene::Scene bare = view::session_scene(snap, state, scales_of(snap), kFlow, 16.0 / 9);
  EXPECT_EQ(no_wake.segments.size() - bare.segments.size(), 2u * 4 + 3u * 3);  // n_c (n_s + 1) + n_s (n_c + 1)
  ASSERT_EQ(bare.colour_bars.size(), 1u);
  EXPECT_EQ(bare.colour_bars[0].title, scene::field_title(WingField::Circulation));
  EXPECT_EQ(bare.triangle_count(), all.triangle_count());
}

// The flow arrow is labelled with the case's speed, the one the session passes in.
TEST(SessionScene, TheFlowArrowSaysTheCasesSpeed) {
  const AeroSnapshot snap = flat_snapshot();
  for (const double speed : {4.0, 0.75}) {
    const scene::Scene s = view::session_scene(snap, view::UiState{}, scales_of(snap), Vec3(speed, 0, 0), 16.0 / 9);
    std::vector<std::string> texts;
    for (const scene::Label& label : s.labels) texts.push_back(label.text);
    const std::string expected = speed == 4.0 ? "U = 4 m/s" : "U = 0.75 m/s";
    EXPECT_EQ(std::count(texts.begin(), texts.end(), expected), 1) << ::testing::PrintToString(texts);
  }
}

TEST(SessionScene, VeinsToggleTheStructure) {
  AeroSnapshot snap = flat_snapshot();
  auto structure = std::make_shared<WingStructure>();
  structure->nodes = {Vec3(0.005, 0, 0), Vec3(0.01, 0.06, 0)};
  structure->veins = {{0, 1}};
  snap.wings[0].structure = structure;
  view::UiState state;
  const scene::Scene shown = view::session_scene(snap, state, scales_of(snap), kFlow, 16.0 / 9);
  view::apply_settings(state, {{"veins", false}}, "test");
  EXPECT_FALSE(state.draw.veins);
  const scene::Scene hidden = view::session_scene(snap, state, scales_of(snap), kFlow, 16.0 / 9);
  EXPECT_EQ(shown.segments.size() - hidden.segments.size(), 1u);  // the vein
  EXPECT_EQ(shown.points.size(), 2u);                              // the nodes
  EXPECT_TRUE(hidden.points.empty());
}

TEST(SessionScene, TheCameraFramesTheWingsOverABeat) {
  // The pair of 0.1 m wings flaps with phi = 5 + 30 sin(w t) degrees about x through the root (y = 0):
  // symmetric about y = 0, reaching y = +-0.1 at phi = 0 and z from 0.1 sin(-25 deg) to 0.1 sin(35 deg).
  const scene::Bounds reach = view::wing_reach(flap_case());
  // The 32 poses miss phi = 0 by at most 1/64 beat, 30 deg * 2 pi / 64 = 2.9 deg: 0.1 (1 - cos 2.9 deg) = 1.3e-4 m.
  EXPECT_NEAR(reach.hi.y(), 0.1, 1.3e-4);
  EXPECT_NEAR(reach.lo.y(), -0.1, 1.3e-4);
  // The pitch (10 deg) moves the chord's ends up or down by up to 0.05 sin(10 deg) = 0.009 m; 32 poses a beat.
  EXPECT_NEAR(reach.hi.z(), 0.1 * std::sin(35 * kDeg), 0.01);
  EXPECT_NEAR(reach.lo.z(), 0.1 * std::sin(-25 * kDeg), 0.01);
}

TEST(SessionScene, TheOrbitMovesTheCamera) {
  const AeroSnapshot snap = flat_snapshot();
  view::UiState state;
  const scene::Scene before = view::session_scene(snap, state, scales_of(snap), kFlow, 16.0 / 9);
  view::apply_settings(state, {{"azimuth_deg", 0.0}, {"elevation_deg", 0.0}}, "test");
  const scene::Scene front = view::session_scene(snap, state, scales_of(snap), kFlow, 16.0 / 9);
  // Azimuth 0, elevation 0: in front of the moth, on -x from the target.
  const Vec3 to_eye = (front.camera.eye - front.camera.target).normalized();
  EXPECT_NEAR((to_eye - Vec3(-1, 0, 0)).norm(), 0, 1e-12);
  EXPECT_GT((before.camera.eye - front.camera.eye).norm(), 1e-3);
  view::apply_settings(state, {{"zoom", 2.0}}, "test");
  const scene::Scene near = view::session_scene(snap, state, scales_of(snap), kFlow, 16.0 / 9);
  EXPECT_NEAR((near.camera.eye - near.camera.target).norm(), 0.5 * (front.camera.eye - front.camera.target).norm(), 1e-12);
}

}  // namespace
}  // namespace flapsim
