// The wing-and-wake frames at 640 x 360, 1280 x 720 and 2560 x 1440 (UI scale 1, 2 and 4): the wake figure
// (Fig. 5, 4 samples a pixel as figures are drawn) and a mid-run frame of `flapsim render` (1 sample, as
// animation frames are) with its veins, panel and force history, from the
// shipped forced moth case on a coarse lattice and time step so they run in seconds. Each is compared with
// its reference in captures/, and its layout is checked against its own pixels: the frame is drawn once
// whole and once without its labels and time, and no label (nor the time) may cover a pixel of that (the
// drawing, the panel, the plot, a colour bar) or meet another label, every pixel the labels add must lie
// in a label's box, each label must read on the background (WCAG contrast), and the force plot's texts
// stay off its data box. Last, the particle wake at 640 x 360 on a light and a dark background, its colour
// bar in the view's corner, checked the same way.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>

#include "app/figure_scenes.hpp"
#include "core/case/case_panel.hpp"
#include "core/case/case_run.hpp"
#include "core/io/staged_output.hpp"
#include "core/scene/colour_contrast.hpp"
#include "core/scene/force_history.hpp"
#include "core/scene/wing_scene.hpp"
#include "render/label_placement.hpp"
#include "render/offscreen_renderer.hpp"
#include "render/overlay.hpp"
#include "tests/render/capture_check.hpp"
#include "tests/support/coarse_moth_case.hpp"

using namespace flapsim;
using namespace flapsim::test_support;

namespace {

struct Size {
  int width, height;
  std::string name() const { return std::to_string(width) + "x" + std::to_string(height); }
};

// Step 12 of 17 (three quarters of the beat) of the case run as `flapsim render` runs it, ΔCp on the
// wings with their veins and structural nodes, the wake in `style`, the iso camera, the panel with the
// case's rows and the force history up to the end of the beat with the cursor at step 12.
scene::Scene mid_run_frame(const Size& size, WakeStyle style = WakeStyle::Lines) {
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
  EXPECT_EQ(frames.size(), 17u);
  EXPECT_TRUE(frames[shown].wings.front().structure);
  scene::WingSceneOptions options;
  options.width_px = size.width, options.height_px = size.height;
  options.wake_style = style;
  options.freestream = run.solver().config().freestream.velocity();
  options.panel = scene::Panel{spec.name, case_panel_rows(spec), {}, scene::force_history_plot(summary.rows)};
  options.panel->plot->cursor_x = frames[shown].time;
  scene::WingSceneScaler scaler(options.field);
  for (const AeroSnapshot& f : frames) scaler.add(f);
  return scene::wing_scene(frames[shown], options, scaler.scales());
}

// The scene's 3-D part alone, drawn by the same camera: no label text, time, panel or colour bars.
scene::Scene drawing_of(scene::Scene s) {
  for (scene::Label& l : s.labels) l.text.clear();  // the anchors stay: the depth range is the same
  s.time.reset();
  s.panel.reset();
  s.colour_bars.clear();
  s.plot_area.reset();
  return s;
}

// The scene without its labels' text and the time: the drawing and the windows (panel, plot, colour bar).
scene::Scene without_labels(scene::Scene s) {
  for (scene::Label& l : s.labels) l.text.clear();
  s.time.reset();
  return s;
}

bool differs(const std::uint8_t* a, const std::uint8_t* b) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(int(a[c]) - int(b[c])) > 24) return true;
  return false;
}

// The pixels of `image` inside `box` that differ from `colour`.
int pixels_unlike(const render::Image& image, const render::ImageRect& box, const std::uint8_t* colour) {
  int n = 0;
  for (int y = std::max(0, int(std::floor(box.top))); y < std::min(image.height, int(std::ceil(box.bottom))); ++y)
    for (int x = std::max(0, int(std::floor(box.left))); x < std::min(image.width, int(std::ceil(box.right))); ++x)
      n += differs(image.pixel(x, y), colour);
  return n;
}

scene::Colour colour_of(const std::uint8_t* p) { return {p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f, 1.0f}; }

// The highest contrast a pixel of `box` has against `background`: a text's fully covered pixels have its
// colour, so this is the contrast of the text as drawn.
double text_contrast(const render::Image& image, const render::ImageRect& box, const scene::Colour& background) {
  double best = 1;
  for (int y = std::max(0, int(std::floor(box.top))); y < std::min(image.height, int(std::ceil(box.bottom))); ++y)
    for (int x = std::max(0, int(std::floor(box.left))); x < std::min(image.width, int(std::ceil(box.right))); ++x)
      best = std::max(best, scene::contrast_ratio(colour_of(image.pixel(x, y)), background));
  return best;
}

void expect_texts_clear(render::OffscreenRenderer& renderer, const scene::Scene& s, const std::string& name) {
  const render::Image whole = renderer.render(s);
  const render::OverlayLayout layout = renderer.overlay_layout();
  const render::Image rest = renderer.render(without_labels(s));
  const render::ViewTransform view = render::view_transform(s.camera, scene::scene_bounds(s), whole.width, whole.height);
  const render::ImageRect viewport = render::to_rect(view.viewport);
  auto byte = [](float c) { return static_cast<std::uint8_t>(std::lround(255 * c)); };
  const std::uint8_t background[3] = {byte(s.background.r), byte(s.background.g), byte(s.background.b)};
  ASSERT_EQ(layout.labels.size(), s.labels.size() + (s.time ? 1 : 0)) << name;
  for (std::size_t k = 0; k < layout.labels.size(); ++k) {
    const render::ImageRect& box = layout.labels[k];
    const std::string what = name + ": " + (k < s.labels.size() ? "label '" + s.labels[k].text + "'" : "the time");
    EXPECT_TRUE(viewport.contains(box)) << what;
    EXPECT_EQ(pixels_unlike(rest, box, background), 0) << what << " covers the drawing or a window";
    for (const render::ImageRect& w : layout.windows) EXPECT_FALSE(box.overlaps(w)) << what << " meets a window";
    for (std::size_t j = 0; j < k; ++j) EXPECT_FALSE(box.overlaps(layout.labels[j])) << what << " meets box " << j;
    EXPECT_GE(text_contrast(whole, box, s.background), scene::kMinTextContrast) << what << " does not read";
  }
  // Everything the labels add to the image is text in their boxes.
  int stray = 0;
  for (int y = 0; y < whole.height; ++y)
    for (int x = 0; x < whole.width; ++x) {
      if (!differs(whole.pixel(x, y), rest.pixel(x, y))) continue;
      const bool boxed = std::any_of(layout.labels.begin(), layout.labels.end(), [&](const render::ImageRect& b) {
        return b.grown(1.0).contains({x + 0.5, y + 0.5, x + 0.5, y + 0.5});
      });
      stray += !boxed;
    }
  EXPECT_EQ(stray, 0) << name << ": label pixels outside every label's box";
  if (!s.plot_area) return;
  ASSERT_TRUE(layout.plot_box) << name;
  const render::ImageRect curves = layout.plot_box->grown(1.5 * renderer.ui_scale());
  for (std::size_t k = 0; k < layout.plot_texts.size(); ++k) {
    EXPECT_FALSE(layout.plot_texts[k].overlaps(curves)) << name << ": plot text " << k << " on the curves";
    for (std::size_t j = 0; j < k; ++j) EXPECT_FALSE(layout.plot_texts[k].overlaps(layout.plot_texts[j])) << name;
  }
}

// The share of the viewport's width and height spanned by the drawn (non-background) pixels.
std::pair<double, double> drawn_span(const render::Image& drawing, const render::PixelRect& viewport) {
  const std::uint8_t background[3] = {255, 255, 255};
  int x0 = viewport.x + viewport.width, x1 = viewport.x, y0 = viewport.y + viewport.height, y1 = viewport.y;
  for (int y = viewport.y; y < viewport.y + viewport.height; ++y)
    for (int x = viewport.x; x < viewport.x + viewport.width; ++x)
      if (differs(drawing.pixel(x, y), background)) x0 = std::min(x0, x), x1 = std::max(x1, x + 1), y0 = std::min(y0, y), y1 = std::max(y1, y + 1);
  return {double(x1 - x0) / viewport.width, double(y1 - y0) / viewport.height};
}

class WingFrames : public ::testing::TestWithParam<Size> {};

}  // namespace

TEST_P(WingFrames, WakeFigureAfterOneBeat) {
  const Size size = GetParam();
  render::OffscreenRenderer renderer(render::GlBackend::Auto, size.width, size.height);
  const scene::Scene s = app::wake_figure_scene(coarse_forced_moth(), size.width, size.height);
  EXPECT_TRUE(matches_capture(renderer.render(s), "wake_figure_moth_" + size.name(), renderer.context().description()));
  expect_texts_clear(renderer, s, "wake figure " + size.name());
  // The wake and wings fill their area: the wider of the two spans within the 4 % margin and the wake's
  // white (near zero circulation) fringe.
  const render::Image drawing = renderer.render(drawing_of(s));
  const auto [across, down] =
      drawn_span(drawing, render::view_transform(s.camera, scene::scene_bounds(s), size.width, size.height).viewport);
  EXPECT_GT(std::max(across, down), 0.85) << across << " x " << down;
}

TEST_P(WingFrames, MidRunFrameWithPanels) {
  const Size size = GetParam();
  render::OffscreenRenderer renderer(render::GlBackend::Auto, size.width, size.height, render::kAnimationSamples);
  const scene::Scene s = mid_run_frame(size);
  EXPECT_TRUE(matches_capture(renderer.render(s), "wing_frame_moth_" + size.name(), renderer.context().description()));
  expect_texts_clear(renderer, s, "mid-run frame " + size.name());
}

// The same frame with the lattice wake as translucent, lit surfaces coloured by each ring's circulation:
// the panel holds the wing's ΔCp bar and the wake's, over the animation's fixed range.
TEST(WakeSurfacesFrame, TranslucentRingsWithTheWakesColourBar) {
  const Size size{640, 360};
  render::OffscreenRenderer renderer(render::GlBackend::Auto, size.width, size.height, render::kAnimationSamples);
  const scene::Scene s = mid_run_frame(size, WakeStyle::Surfaces);
  ASSERT_EQ(s.colour_bars.size(), 2u);
  EXPECT_EQ(s.colour_bars[1].title, "wake circulation Γ (m²/s)");
  EXPECT_TRUE(matches_capture(renderer.render(s), "wake_surfaces_moth", renderer.context().description()));
  expect_texts_clear(renderer, s, "wake surfaces");
  // The surfaces are what the lines were: the same frame with lines has no translucent triangle.
  const scene::Scene lines = mid_run_frame(size);
  const auto translucent = [](const scene::Scene& x) {
    return std::count_if(x.triangles.begin(), x.triangles.end(), [](const scene::Vertex& v) { return v.colour.a < 1; });
  };
  EXPECT_EQ(translucent(lines), 0);
  EXPECT_GT(translucent(s), 0);
}

INSTANTIATE_TEST_SUITE_P(, WingFrames, ::testing::Values(Size{640, 360}, Size{1280, 720}, Size{2560, 1440}),
                         [](const ::testing::TestParamInfo<Size>& info) { return info.param.name(); });

// The coarse moth with the particle wake after two beats (two lattice rows, the rest particles), the wing
// plain so the colour bar explains the particles, on the default light background and on a dark one:
// shaded balls sized by their cores must read on both.
TEST(ParticleWakeFrame, OnALightAndADarkBackground) {
  const Size size{640, 360};
  render::OffscreenRenderer renderer(render::GlBackend::Auto, size.width, size.height, render::kAnimationSamples);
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
  options.width_px = size.width, options.height_px = size.height;
  options.freestream = Freestream{spec.flow.speed, spec.flow.alpha, spec.flow.beta}.velocity();
  scene::WingSceneScaler scaler(options.field);
  scaler.add(last);
  scene::Scene s = scene::wing_scene(last, options, scaler.scales());
  ASSERT_EQ(s.colour_bars.size(), 1u);
  ASSERT_FALSE(s.panel);  // the colour bar has its window in the view's bottom-right corner
  EXPECT_TRUE(matches_capture(renderer.render(s), "particle_wake_moth_light", renderer.context().description()));
  expect_texts_clear(renderer, s, "particle wake, light");
  s.background = {0.08f, 0.09f, 0.11f, 1};
  EXPECT_TRUE(matches_capture(renderer.render(s), "particle_wake_moth_dark", renderer.context().description()));
  expect_texts_clear(renderer, s, "particle wake, dark");
}
