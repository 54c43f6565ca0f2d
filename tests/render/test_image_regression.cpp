// Image regression tests: scenes drawn offscreen at 640 x 360 (UI scale 1), compared with captures/.
// The renderer is shared by the suite (one context per process); each result logs its GL renderer.
#include <gtest/gtest.h>

#include <memory>
#include <numbers>

#include "core/case/input/kinematics_file.hpp"
#include "core/case/input/wing_model_file.hpp"
#include "core/geometry/lattice.hpp"
#include "core/io/shipped_data.hpp"
#include "core/model/mass_properties.hpp"
#include "core/model/wing_model.hpp"
#include "core/scene/mesh_figure.hpp"
#include "core/scene/modes_figure.hpp"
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
  const Lattice lattice = make_lattice(*model.planform, {8, 16});
  const render::Image image =
      renderer().render(scene::mesh_figure_scene(model, lattice, mass_properties(model).mass));
  EXPECT_TRUE(matches_capture(image, "mesh_figure_moth", renderer().context().description()));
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
  const double exaggeration = 0.25 * model.wing.span();
  const render::Image image = renderer().render(scene::mode_scene(model, modes[0], exaggeration, 2.0 * std::numbers::pi / 3));
  EXPECT_TRUE(matches_capture(image, "mode_animation_frame", renderer().context().description()));
}
