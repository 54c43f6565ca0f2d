// The shipped demo scripts replayed by `flapsim view --script` at a small size: one frame of each compared
// with its reference capture, the frame count checked against the script's fps and duration, and a bad
// script stopping with one line and no output. The many-beat wake demo runs its case coarsened, so that
// it takes seconds, not minutes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/render/capture_check.hpp"
#include "tests/render/command_test.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kDemos = fs::path(FLAPSIM_CAPTURES_DIR) / ".." / "assets" / "demos";

class ViewDemo : public flapsim::test_support::CommandTest {
 protected:
  // The GL line the command printed: "flapsim: OpenGL <description>".
  static std::string gl_line(const std::string& err) {
    const std::string tag = "flapsim: OpenGL ";
    const std::size_t at = err.find(tag);
    return at == std::string::npos ? "" : err.substr(at + tag.size(), err.find('\n', at) - at - tag.size());
  }
  static int frames_in(const fs::path& dir) {
    int n = 0;
    for (const auto& f : fs::directory_iterator(dir)) n += f.path().extension() == ".png";
    return n;
  }
};

TEST_F(ViewDemo, WhyTheWakeMatters) {
  const Run r = flapsim("view --script '" + (kDemos / "why_the_wake_matters.json").string() +
                        "' --size 480x270 --gl osmesa -o demo");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.substr(r.out.rfind('\n', r.out.size() - 2) + 1), "demo/frames\n");
  EXPECT_EQ(frames_in(dir() / "demo/frames"), 80);  // 8 s at 10 frames a second
  // 3.5 s into the wake-free half: the free wake of 1.75 beats; and the same moment without a wake.
  const auto wake = flapsim::test_support::read_png(dir() / "demo/frames/frame_00035.png");
  EXPECT_TRUE(flapsim::test_support::matches_capture(wake, "demo_wake_free", gl_line(r.err)));
  const auto none = flapsim::test_support::read_png(dir() / "demo/frames/frame_00075.png");
  EXPECT_TRUE(flapsim::test_support::matches_capture(none, "demo_wake_none", gl_line(r.err)));
}

TEST_F(ViewDemo, Flexibility) {
  const Run r = flapsim("view --script '" + (kDemos / "flexibility.json").string() +
                        "' --size 480x270 --gl osmesa -o demo");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(frames_in(dir() / "demo/frames"), 120);
  // The stiffest free wing, 2.5 s into its part.
  const auto stiff = flapsim::test_support::read_png(dir() / "demo/frames/frame_00115.png");
  EXPECT_TRUE(flapsim::test_support::matches_capture(stiff, "demo_flexibility_stiff", gl_line(r.err)));
}

// The demo's own case, manduca_long.toml (20 beats on a 6 x 12 lattice, 40 steps a beat: minutes), is run
// by the main job's test; here the same case on a 4 x 6 lattice with 16 steps a beat, two lattice rows
// and 4 beats, given on the command line, which wins over the script's case. The script is replayed
// whole: 14 s at 10 frames a second, the playback wrapping to the start after the last beat.
TEST_F(ViewDemo, WakeOverManyBeats) {
  std::string coarse = contents(kDemos / ".." / "cases" / "manduca_long.toml");
  for (const auto& [from, to] : {std::pair{"chordwise = 6", "chordwise = 4"}, std::pair{"spanwise = 12", "spanwise = 6"},
                                 std::pair{"lattice_rows = 4", "lattice_rows = 2"},
                                 std::pair{"steps_per_cycle = 40", "steps_per_cycle = 16"},
                                 std::pair{"cycles = 20", "cycles = 4"}}) {
    const std::size_t at = coarse.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    coarse.replace(at, std::string(from).size(), to);
  }
  std::ofstream(dir() / "manduca_long.toml") << coarse;
  const Run r = flapsim("view --script '" + (kDemos / "wake_over_many_beats.json").string() +
                        "' manduca_long.toml --size 480x270 --gl osmesa -o demo");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(frames_in(dir() / "demo/frames"), 140);
  // 2.6 s in, at 1.5 beats a second: the wake of nearly 4 beats, just before the playback wraps.
  const auto frame = flapsim::test_support::read_png(dir() / "demo/frames/frame_00026.png");
  EXPECT_TRUE(flapsim::test_support::matches_capture(frame, "demo_wake_many_beats", gl_line(r.err)));
}

TEST_F(ViewDemo, ABadScriptStopsWithOneLineAndNoOutput) {
  std::ofstream(dir() / "bad.json") << R"({"duration_s": 1, "actions": [{"at_s": 0, "set": {"sped": 3}}]})";
  const Run r = flapsim("view --script bad.json --size 480x270 --gl osmesa -o demo");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("flapsim: error: bad.json: actions[0]: unknown setting \"sped\""), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir() / "demo"));
}

// --video: the demo also as an MP4 at the script's fps (decoding is tested in test_video_encoder.cpp), no
// partial file left; a video needs a whole fps and --script.
TEST_F(ViewDemo, VideoBesideTheFrames) {
  std::ofstream(dir() / "short.json") << R"({"case": ")" << (kDemos / ".." / "cases" / "manduca_nowake.toml").string()
                                      << R"(", "fps": 10, "duration_s": 0.5, "actions": [{"at_s": 0, "set": {"playing": true}}]})";
  const Run r = flapsim("view --script short.json --size 160x90 --gl osmesa -o demo --video");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("demo/short.mp4\n"), std::string::npos) << r.out;
  EXPECT_EQ(frames_in(dir() / "demo/frames"), 5);
  ASSERT_TRUE(fs::exists(dir() / "demo/short.mp4"));
  EXPECT_GT(fs::file_size(dir() / "demo/short.mp4"), 1000u);
  for (const auto& entry : fs::directory_iterator(dir() / "demo"))
    EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos) << entry.path();

  std::ofstream(dir() / "odd.json") << R"({"fps": 7.5, "duration_s": 1, "actions": []})";
  expect_refused("view --script odd.json --size 160x90 --gl osmesa -o odd --video",
                 "flapsim: error: odd.json: fps: a video needs a whole number of frames per second in 1 .. 240", 3);
  expect_refused("view --video -o none", "flapsim: error: --video: only with --script", 3);
}

// A TOML script is the same demo as its JSON form: the same frames, byte for byte; its syntax errors name
// the line.
TEST_F(ViewDemo, TomlScriptsAreTheSameDemo) {
  const std::string nowake = (kDemos / ".." / "cases" / "manduca_nowake.toml").string();
  std::ofstream(dir() / "demo.json") << R"({"case": ")" << nowake << R"(", "fps": 10, "duration_s": 0.3, "actions": [)"
                                     << R"({"at_s": 0, "set": {"playing": true}, "caption": "Playing"},)"
                                     << R"({"at_s": 0.2, "set": {"field": "circulation", "zoom": 1.5}}]})";
  std::ofstream(dir() / "demo.toml") << "case = \"" << nowake << "\"\nfps = 10\nduration_s = 0.3\n"
                                     << "[[actions]]\nat_s = 0\ncaption = \"Playing\"\n[actions.set]\nplaying = true\n"
                                     << "[[actions]]\nat_s = 0.2\n[actions.set]\nfield = \"circulation\"\nzoom = 1.5\n";
  ASSERT_EQ(flapsim("view --script demo.json --size 160x90 --gl osmesa -o from_json").status, 0);
  const Run r = flapsim("view --script demo.toml --size 160x90 --gl osmesa -o from_toml");
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(frames_in(dir() / "from_toml/frames"), 3);
  for (const char* frame : {"frame_00000.png", "frame_00002.png"})
    EXPECT_EQ(contents(dir() / "from_toml/frames" / frame), contents(dir() / "from_json/frames" / frame)) << frame;

  std::ofstream(dir() / "bad.toml") << "fps = 10\nduration_s = = 1\n";
  expect_refused("view --script bad.toml --size 160x90 --gl osmesa -o bad", "flapsim: error: bad.toml:2:", 5);
}

}  // namespace
