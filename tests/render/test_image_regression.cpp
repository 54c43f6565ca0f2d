// Image regression tests: scenes drawn offscreen at 640 x 360 (UI scale 1), compared with captures/.
// The renderer is shared by the suite (one context per process); each result logs its GL renderer.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "core/case/input/kinematics_file.hpp"
#include "core/case/input/wing_model_file.hpp"
#include "core/geometry/lattice.hpp"
#include "core/io/shipped_data.hpp"
#include "core/model/mass_properties.hpp"
#include "core/scene/forces_figure.hpp"
#include "core/scene/mesh_figure.hpp"
#include "core/scene/modes_figure.hpp"
#include "core/scene/roots_figure.hpp"
#include "core/structure/fe_model.hpp"
#include "core/structure/modal_analysis.hpp"
#include "render/offscreen_renderer.hpp"
#include "tests/render/capture_check.hpp"
#include "tests/render/test_scenes.hpp"

using namespace flapsim;
using namespace flapsim::test_support;

namespace {

constexpr int kWidth = 640, kHeight = 360;

class ImageRegression : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { renderer_ = std::make_unique<render::OffscreenRenderer>(render::GlBackend::Auto, kWidth, kHeight); }
  static void TearDownTestSuite() { renderer_.reset(); }
  static render::OffscreenRenderer& renderer() { return *renderer_; }

 private:
  static inline std::unique_ptr<render::OffscreenRenderer> renderer_;
};

}  // namespace

TEST_F(ImageRegression, Primitives) {
  const render::Image image = renderer().render(primitives_scene());
  EXPECT_TRUE(matches_capture(image, "primitives", renderer().context().description()));
}

// `flapsim figure mesh` at 640 x 360: the built-in moth with the default 8 x 16 lattice.
TEST_F(ImageRegression, MeshFigureMoth) {
  const WingModel model = load_wing_model(asset_path("moth/model.toml"));
  const Lattice lattice = make_lattice(model.planform, {8, 16});
  const render::Image image =
      renderer().render(scene::mesh_figure_scene(model, lattice, mass_properties(model).mass));
  EXPECT_TRUE(matches_capture(image, "mesh_figure_moth", renderer().context().description()));
}

// `flapsim figure roots` at 640 x 360: the shipped Manduca sexta kinematics.
TEST_F(ImageRegression, RootsFigure) {
  const KinematicsFile k = load_kinematics_toml(asset_path("kinematics/manduca_22hz.toml"));
  const render::Image image = renderer().render(scene::roots_figure_scene(k.name, k.angles, k.frequency_hz));
  EXPECT_TRUE(matches_capture(image, "roots_figure", renderer().context().description()));
}

// `flapsim figure modes` at 640 x 360: the moth model's first four modes.
TEST_F(ImageRegression, ModesFigureMoth) {
  const FeModel model = assemble_fe_model(load_wing_model(asset_path("moth/model.toml")), StructureOptions{});
  const render::Image image = renderer().render(scene::modes_figure_scene(model, modal_analysis(model, {.modes = 4})));
  EXPECT_TRUE(matches_capture(image, "modes_figure_moth", renderer().context().description()));
}

// A frame of `flapsim modes --animate 1` at 640 x 360: the panel's long row names leave no room for a value
// column, so each value goes under its name and all four rows show.
TEST_F(ImageRegression, ModeAnimationFrame) {
  const FeModel model = assemble_fe_model(load_wing_model(asset_path("moth/model.toml")), StructureOptions{});
  const std::vector<Mode> modes = modal_analysis(model, {.modes = 1});
  const double exaggeration = 0.25 * model.wing.planform.span();
  const render::Image image = renderer().render(scene::mode_scene(model, modes[0], exaggeration, 2.0 * std::numbers::pi / 3));
  EXPECT_TRUE(matches_capture(image, "mode_animation_frame", renderer().context().description()));
}

// The forces figure's layout on three synthetic runs (closed-form curves, no solver), so the test is fast;
// `flapsim figures` draws it from the shipped cases (tests/render/test_figure_command.cpp).
TEST_F(ImageRegression, ForcesFigureSynthetic) {
  std::vector<scene::ForceHistory> runs;
  const char* names[] = {"forced", "free", "no wake"};
  for (int r = 0; r < 3; ++r) {
    scene::ForceHistory h{names[r], {}, {}, {}, {}, {}, {{0.0, 0.55}}};
    for (int k = 0; k <= 40; ++k) {
      const double s = k / 40.0, w = 2 * std::numbers::pi * s;
      h.t_over_T.push_back(s);
      h.vertical.push_back((8.0 - 2.0 * r) * 1e-3 * std::sin(w) + 4e-3);
      h.horizontal.push_back((3.0 + r) * 1e-3 * std::cos(w));
      h.magnitude.push_back(std::hypot(h.vertical.back(), h.horizontal.back()));
      h.direction_deg.push_back(std::atan2(h.vertical.back(), -h.horizontal.back()) * 180.0 / std::numbers::pi);
    }
    runs.push_back(h);
  }
  const render::Image image = renderer().render(scene::forces_figure_scene("Synthetic forces", runs));
  EXPECT_TRUE(matches_capture(image, "forces_figure_synthetic", renderer().context().description()));
}
