// Image regression tests of the wing-and-wake frames at 320 x 180 (UI scale 1): the wake figure (Fig. 5)
// and a mid-run frame of `flapsim render` with its veins, panel and force history, both from the shipped forced
// moth case on a coarse lattice and time step so they run in seconds.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "app/figure_scenes.hpp"
#include "core/case/case_panel.hpp"
#include "core/case/case_run.hpp"
#include "core/io/staged_output.hpp"
#include "core/scene/force_history.hpp"
#include "core/scene/wing_scene.hpp"
#include "render/offscreen_renderer.hpp"
#include "tests/render/capture_check.hpp"
#include "tests/support/coarse_moth_case.hpp"

using namespace flapsim;
using namespace flapsim::test_support;

namespace {

constexpr int kWidth = 320, kHeight = 180;

class WingFrames : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    renderer_ = std::make_unique<render::OffscreenRenderer>(render::GlBackend::Auto, kWidth, kHeight);
  }
  static void TearDownTestSuite() { renderer_.reset(); }
  static render::OffscreenRenderer& renderer() { return *renderer_; }

 private:
  static inline std::unique_ptr<render::OffscreenRenderer> renderer_;
};

}  // namespace

TEST_F(WingFrames, WakeFigureAfterOneBeat) {
  const scene::Scene s = app::wake_figure_scene(coarse_forced_moth(), kWidth, kHeight);
  EXPECT_TRUE(matches_capture(renderer().render(s), "wake_figure_moth", renderer().context().description()));
}

// Step 12 of 17 (three quarters of the beat) of the case run as `flapsim render` runs it, Delta Cp on the
// wings with their veins and structural nodes, the iso camera, the panel with the case's rows and the
// force history up to the end of the beat with the cursor at step 12.
TEST_F(WingFrames, MidRunFrameWithPanels) {
  CaseSpec spec = coarse_forced_moth();
  const int shown = 12;
  spec.time.steps = 17;
  CaseRun run(spec);
  std::vector<AeroSnapshot> frames;
  CaseRunOptions run_options;
  run_options.snapshots = false;
  run_options.on_snapshot = [&frames](const AeroSnapshot& s) { frames.push_back(s); };
  std::random_device rd;  // the run's files are staged and never committed: nothing stays
  StagedOutput out(std::filesystem::temp_directory_path() / ("flapsim-wing-frame-" + std::to_string(rd())));
  const RunSummary summary = run.run(out, run_options);
  ASSERT_EQ(frames.size(), 17u);
  ASSERT_TRUE(frames[shown].wings.front().structure);
  scene::WingSceneOptions options;
  options.width_px = kWidth, options.height_px = kHeight;
  options.freestream = run.solver().config().freestream.velocity();
  options.panel = scene::Panel{spec.name, case_panel_rows(spec), {}, scene::force_history_plot(summary.rows)};
  options.panel->plot->cursor_x = frames[shown].time;
  scene::WingSceneScaler scaler(options.field);
  for (const AeroSnapshot& f : frames) scaler.add(f);
  const scene::Scene s = scene::wing_scene(frames[shown], options, scaler.scales());
  EXPECT_TRUE(matches_capture(renderer().render(s), "wing_frame_moth", renderer().context().description()));
}

// The coarse moth with the particle wake after two beats (two lattice rows, the rest particles), the wing
// plain so the colour bar explains the particles, on the default light background and on a dark one:
// shaded balls sized by their cores must read on both.
TEST_F(WingFrames, ParticleWakeOnALightAndADarkBackground) {
  CaseSpec spec = coarse_forced_moth();
  spec.wake.model = WakeModel::particles;
  spec.wake.lattice_rows = 2;
  spec.time.steps = 33;  // two beats of 16 steps, and step 0
  AeroSnapshot last;
  run_steps(spec, [&](const CaseStep& step) {
    last = step.snapshot;
    return true;
  });
  ASSERT_GT(last.particles.size(), 100);
  scene::WingSceneOptions options;
  options.field = WingField::None;
  options.veins = options.nodes = false;
  options.width_px = kWidth, options.height_px = kHeight;
  options.freestream = Freestream{spec.flow.speed, spec.flow.alpha, spec.flow.beta}.velocity();
  scene::WingSceneScaler scaler(options.field);
  scaler.add(last);
  scene::Scene s = scene::wing_scene(last, options, scaler.scales());
  EXPECT_TRUE(matches_capture(renderer().render(s), "particle_wake_moth_light", renderer().context().description()));
  s.background = {0.08f, 0.09f, 0.11f, 1};
  EXPECT_TRUE(matches_capture(renderer().render(s), "particle_wake_moth_dark", renderer().context().description()));
}
