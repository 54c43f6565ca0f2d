// The interactive session with pixels: a scripted drag on a panel slider re-runs the case and changes the
// frame, the camera drag changes the frame without a re-run, and the frame and PNG sequence saves.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "app/view/view_session.hpp"
#include "core/case/case_spec.hpp"
#include "core/common/errors.hpp"
#include "tests/render/image_compare.hpp"
#include "tests/support/small_flap_case.hpp"
#include "tests/view/pointer_events.hpp"

namespace flapsim::view {
namespace {

namespace fs = std::filesystem;
using render::GlBackend;
using render::Image;

using test_support::pointer;

// How many pixels differ between two images of the same size.
int differing_pixels(const Image& a, const Image& b) {
  int n = 0;
  for (std::size_t k = 0; k < a.rgba.size(); k += 4)
    n += a.rgba[k] != b.rgba[k] || a.rgba[k + 1] != b.rgba[k + 1] || a.rgba[k + 2] != b.rgba[k + 2];
  return n;
}

class ViewSessionTest : public ::testing::Test {
 protected:
  ViewSessionTest() {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("flapsim-view-test-" + std::to_string(rd()) + std::to_string(rd()));
    options_.width = 320;
    options_.height = 180;
    options_.backend = GlBackend::OSMesa;
    options_.output_dir = dir_ / "out";
    options_.recording_fps = 8;
  }
  ~ViewSessionTest() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
  ViewOptions options_;
};

TEST_F(ViewSessionTest, DraggingTheSpeedSliderRerunsAndChangesTheFrame) {
  ViewSession session(parse_case(test_support::small_flap_case_toml(1), "/cases/flap.toml"), options_);
  session.settle();
  session.frame({}, 0);  // lays the panels out
  const Image before = session.frame({}, 0);
  EXPECT_EQ(before.width, 320);
  EXPECT_EQ(session.runs().progress().generation, 1);

  const WidgetRect speed = session.layout().at("speed (m/s)");
  const double y = speed.centre_y();
  session.frame({pointer(InputEvent::Type::PointerDown, speed.centre_x(), y),
                 pointer(InputEvent::Type::PointerMove, speed.x1 + 20, y),
                 pointer(InputEvent::Type::PointerUp, speed.x1 + 20, y)},
                0);
  EXPECT_EQ(session.runs().progress().generation, 2);  // the run restarted
  EXPECT_DOUBLE_EQ(session.state().parameters.speed, 9.0);  // the slider's top: three times the case's
  session.settle();
  EXPECT_EQ(session.runs().progress().state, RunProgress::State::Finished);
  const Image after = session.frame({}, 0);
  EXPECT_GT(differing_pixels(before, after), 100);

  // A camera drag on the 3-D view: a new frame, the same run.
  session.frame({pointer(InputEvent::Type::PointerDown, 250, 90), pointer(InputEvent::Type::PointerMove, 280, 90),
                 pointer(InputEvent::Type::PointerUp, 280, 90)},
                0);
  const Image turned = session.frame({}, 0);
  EXPECT_EQ(session.runs().progress().generation, 2);
  EXPECT_GT(differing_pixels(after, turned), 100);
}

TEST_F(ViewSessionTest, SavesTheFrameAndASequence) {
  ViewSession session(parse_case(test_support::small_flap_case_toml(1), "/cases/flap.toml"), options_);
  session.settle();
  session.frame({}, 0);
  const fs::path frame = session.save_frame();
  EXPECT_EQ(frame, options_.output_dir / "frame-0000.png");
  EXPECT_EQ(test_support::read_png(frame).width, 320);

  session.apply({{"beats_per_second", 1.0}}, "test");
  session.save_sequence();
  int frames = 0;
  while (session.recording() && frames < 100) {
    session.frame({}, 0.125);
    ++frames;
  }
  EXPECT_FALSE(session.recording());
  // 8 frames a second at one beat a second over the run's one beat (steps 0..8, t = 0 .. T): 9 frames.
  const fs::path dir = options_.output_dir / "sequence-0000" / "frames";
  int files = 0;
  for (const auto& f : fs::directory_iterator(dir)) files += f.path().extension() == ".png";
  EXPECT_EQ(files, 9);
  EXPECT_TRUE(fs::exists(dir / "frame_00008.png"));

  session.save_video();
  for (int k = 0; session.recording() && k < 100; ++k) session.frame({}, 0.125);
  EXPECT_FALSE(session.recording());
  EXPECT_GT(fs::file_size(options_.output_dir / "video-0000.mp4"), 0u);
  std::size_t entries = 0;
  for (const auto& f : fs::directory_iterator(options_.output_dir)) entries += f.path().filename().string().starts_with(".");
  EXPECT_EQ(entries, 0u);  // no partial file or staging directory left
}

TEST_F(ViewSessionTest, ABadSettingIsRefusedAndTheRunKept) {
  ViewSession session(parse_case(test_support::small_flap_case_toml(1), "/cases/flap.toml"), options_);
  session.settle();
  EXPECT_THROW(session.apply({{"wing", "free"}}, "demo.json: actions[1]"), InputError);
  EXPECT_EQ(session.state().parameters.wing, WingCondition::Forced);
  EXPECT_EQ(session.runs().progress().generation, 1);
}

}  // namespace
}  // namespace flapsim::view
