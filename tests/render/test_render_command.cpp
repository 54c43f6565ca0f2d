// `flapsim render` as a user meets it: the run's files and the frames sampled by simulation time, and a
// bad option stopping with one line before any work, leaving nothing behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/render/command_test.hpp"
#include "tests/render/image_compare.hpp"

namespace fs = std::filesystem;
using RenderCommand = flapsim::test_support::CommandTest;

namespace {

// The forced moth on a 4 x 6 lattice (its kinematics from the shipped asset).
constexpr const char* kCoarseMoth = R"(name = "coarse_moth"
[flow]
speed = 3.36
[wing]
planform = "moth"
symmetric = true
[lattice]
chordwise = 4
spanwise = 6
[motion]
kind = "root_angles"
file = "asset:kinematics/manduca_22hz.toml"
[wake]
model = "free"
[time]
steps_per_cycle = 40
cycles = 2
)";

}  // namespace

// A quarter beat: steps round(40 / 4) + 1 = 11, the last at t = T / 4. The default slowdown puts a beat in
// 1.5 s, 45 frames at 30 fps, so t_k = k T / 45 <= T / 4 gives frames k = 0 .. 11.
TEST_F(RenderCommand, RunsTheCaseAndDrawsFramesSampledBySimulationTime) {
  std::ofstream(dir() / "moth.toml") << kCoarseMoth;
  const Run r = flapsim("render moth.toml -o out --cycles 0.25 --size 160x90 --gl osmesa --camera front_underside");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "coarse_moth: 11 steps, 12 frames (30 fps, slowdown 33.3) -> out/frames\n");
  for (const char* f : {"forces.csv", "snapshots.bin", "summary.json", "frames/frame_00000.png", "frames/frame_00011.png"})
    EXPECT_TRUE(fs::exists(dir() / "out" / f)) << f;
  EXPECT_FALSE(fs::exists(dir() / "out/frames/frame_00012.png"));
  const flapsim::render::Image image = flapsim::test_support::read_png(dir() / "out/frames/frame_00005.png");
  EXPECT_EQ(image.width, 160);
  EXPECT_EQ(image.height, 90);
}

// --video: the same frames also into an MP4 beside them (its decoding is tested in test_video_encoder.cpp),
// and no partial file left.
TEST_F(RenderCommand, VideoBesideTheFrames) {
  std::ofstream(dir() / "moth.toml") << kCoarseMoth;
  const Run r = flapsim("render moth.toml -o out --cycles 0.25 --size 160x90 --gl osmesa --video");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("video -> out/coarse_moth.mp4\n"), std::string::npos) << r.out;
  ASSERT_TRUE(fs::exists(dir() / "out/coarse_moth.mp4"));
  EXPECT_GT(fs::file_size(dir() / "out/coarse_moth.mp4"), 1000u);
  EXPECT_TRUE(fs::exists(dir() / "out/frames/frame_00011.png"));
  for (const auto& entry : fs::directory_iterator(dir() / "out"))
    EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos) << entry.path();
}

// The case's [render] section sets the camera, field and wake style (docs/case-format.md); the command line
// wins over it.
TEST_F(RenderCommand, TheCaseSetsTheViewAndOptionsWin) {
  std::ofstream(dir() / "moth.toml") << kCoarseMoth;
  std::ofstream(dir() / "top.toml") << kCoarseMoth
                                    << "[render]\ncamera = \"top\"\nfield = \"circulation\"\nwake_style = \"surfaces\"\n";
  const std::string common = " --cycles 0.05 --size 160x90 --gl osmesa -q --no-panels";
  auto frame = [&](const std::string& out) { return contents(dir() / out / "frames/frame_00002.png"); };
  ASSERT_EQ(flapsim("render moth.toml -o default" + common).status, 0);
  ASSERT_EQ(flapsim("render moth.toml -o options --camera top --field circulation --wake-style surfaces" + common).status, 0);
  ASSERT_EQ(flapsim("render moth.toml -o lines --camera top --field circulation" + common).status, 0);
  ASSERT_EQ(flapsim("render top.toml -o case" + common).status, 0);
  ASSERT_EQ(flapsim("render top.toml -o overridden --camera iso --field delta_cp --wake-style lines" + common).status, 0);
  EXPECT_NE(frame("options"), frame("lines"));  // the wake's surfaces are drawn
  EXPECT_EQ(frame("case"), frame("options"));
  EXPECT_NE(frame("case"), frame("default"));
  EXPECT_EQ(frame("overridden"), frame("default"));
}

TEST_F(RenderCommand, BadOptionsStopWithOneLineAndNoOutput) {
  std::ofstream(dir() / "moth.toml") << kCoarseMoth;
  struct Case {
    const char* args;
    const char* error;
  };
  const Case cases[] = {
      {"--field pressure", "flapsim: error: --field: unknown field 'pressure'; valid fields: delta_cp, circulation, "
                           "deflection, none\n"},
      {"--wake-style ribbons", "flapsim: error: --wake-style: unknown wake style 'ribbons'; valid styles: lines, "
                               "surfaces\n"},
      {"--camera below", "flapsim: error: --camera: unknown camera preset 'below'; valid presets: iso, "
                         "front_underside, top, side, front\n"},
      {"--size 0x90", "flapsim: error: --size: expected WIDTHxHEIGHT"},
      {"--fps 0", "flapsim: error: --fps: expected a positive number, got 0\n"},
      {"--cycles 1 --duration 0.1", "flapsim: error: --cycles and --duration: give at most one\n"},
      {"--gl vulkan", "flapsim: error: --gl: expected osmesa, egl or auto, got 'vulkan'\n"},
      {"-o /proc/flapsim/out", "flapsim: error: /proc/flapsim"},
      {"--video --size 161x90", "flapsim: error: --size: a video needs an even width and height (4:2:0 chroma), got 161x90\n"},
      {"--video --fps 29.97", "flapsim: error: --fps: a video needs a whole number of frames per second in 1 .. 240, got 29.97\n"},
  };
  for (const Case& c : cases) {
    const Run r = flapsim(std::string("render moth.toml ") + c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_NE(r.err.find(c.error), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.args << ": " << r.err;
    EXPECT_EQ(r.out, "") << c.args;
    EXPECT_EQ(std::distance(fs::directory_iterator(dir()), fs::directory_iterator()), 1) << c.args << " left output";
  }
}
