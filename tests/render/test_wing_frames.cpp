// Image regression tests of the wing-and-wake frames at 320 x 180 (UI scale 1): the wake figure (Fig. 5)
// and a mid-run frame of `flapsim render` with its panel and force history, both from the shipped forced
// moth case on a coarse lattice and time step so they run in seconds.
#include <gtest/gtest.h>

#include "core/aero/aero_solver.hpp"
#include "core/case/case_model.hpp"
#include "core/case/case_run.hpp"
#include "core/io/staged_output.hpp"
#include "core/output/force_row.hpp"
#include "core/scene/case_panel.hpp"
#include "core/scene/wake_figure.hpp"
#include "core/scene/wing_scene.hpp"
#include "render/offscreen_renderer.hpp"
#include "tests/render/capture_check.hpp"

using namespace flapsim;
using namespace flapsim::test_support;

namespace {

constexpr int kWidth = 320, kHeight = 180;

// The forced moth with 4 x 6 panels per wing and 16 steps a beat.
CaseSpec coarse_moth() {
  CaseSpec spec = load_case(asset_path("cases/manduca_forced.toml"));
  spec.lattice.n_chord = 4;
  spec.lattice.n_span = 6;
  spec.time.dt = spec.motion.period() / 16;
  return spec;
}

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
  const scene::Scene s = scene::wake_figure_scene(coarse_moth(), double(kWidth) / kHeight);
  EXPECT_TRUE(matches_capture(renderer().render(s), "wake_figure_moth", renderer().context().description()));
}

// Step 12 of 17 (three quarters of the beat), Delta Cp on the wings, the iso camera, the panel with the
// case's rows and the force history up to the end of the beat with the cursor at step 12.
TEST_F(WingFrames, MidRunFrameWithPanels) {
  const CaseSpec spec = coarse_moth();
  const int steps = 17, shown = 12;
  AeroSolver solver(aero_config(spec, build_case_model(spec)));
  std::vector<AeroSnapshot> frames(steps);
  std::vector<ForceRow> rows;
  for (int k = 0; k < steps; ++k) {
    solver.solve();
    solver.commit(&frames[k]);
    rows.push_back({frames[k].step, frames[k].time, frames[k].totals});
  }
  scene::WingSceneOptions options;
  options.aspect = double(kWidth) / kHeight;
  options.freestream = solver.config().freestream.velocity();
  options.panel = scene::Panel{spec.name, scene::case_panel_rows(spec), {}, scene::force_history_plot(rows)};
  options.panel->plot->cursor_x = frames[shown].time;
  scene::WingSceneScaler scaler(options.field);
  for (const AeroSnapshot& f : frames) scaler.add(f);
  const scene::Scene s = scene::wing_scene(frames[shown], options, scaler.scales());
  EXPECT_TRUE(matches_capture(renderer().render(s), "wing_frame_moth", renderer().context().description()));
}
