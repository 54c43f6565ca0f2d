// `flapsim figure` and the main job as a user meets them: the image, the printed path, the GL line, and
// a bad option stopping with one line before any work and leaving nothing behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <string>

#include <nlohmann/json.hpp>

#include "core/io/shipped_data.hpp"
#include "tests/render/command_test.hpp"
#include "tests/render/image_compare.hpp"

namespace fs = std::filesystem;

using FigureCommand = flapsim::test_support::CommandTest;

TEST_F(FigureCommand, MeshWritesThePngOfTheRequestedSizeAndPrintsItsPath) {
  const Run r = flapsim("figure mesh -o figs --size 400x300 --lattice 4x8 --gl osmesa");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "figs/mesh.png\n");
  EXPECT_NE(r.err.find("flapsim: OpenGL OSMesa: "), std::string::npos) << r.err;
  const flapsim::render::Image image = flapsim::test_support::read_png(dir() / "figs/mesh.png");
  EXPECT_EQ(image.width, 400);
  EXPECT_EQ(image.height, 300);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir()), fs::directory_iterator()), 1);  // no staging left
}

// A plot figure needs no GL: SVG and PDF of the size in points, the printed path; no OpenGL line.
TEST_F(FigureCommand, RootsWritesSvgAndPdfWithoutGl) {
  for (const char* format : {"svg", "pdf"}) {
    const Run r = flapsim(std::string("figure roots -o figs --size 480x270 --format ") + format);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, std::string("figs/roots.") + format + "\n");
    EXPECT_EQ(r.err.find("OpenGL"), std::string::npos) << r.err;
  }
  const std::string svg = contents(dir() / "figs/roots.svg");
  EXPECT_NE(svg.find("width=\"480pt\" height=\"270pt\""), std::string::npos);
  EXPECT_EQ(contents(dir() / "figs/roots.pdf").rfind("%PDF-", 0), 0u);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir() / "figs"), fs::directory_iterator()), 2);
}

// The README's first command ends in `flapsim`: the figure set, its contact sheet and the wake video.
TEST_F(FigureCommand, MainJobDrawsTheFigureSetAndTheWakeVideo) {
  const Run r = flapsim("");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name : {"mesh", "modes", "roots", "wake", "forces", "contact_sheet"}) {
    const flapsim::render::Image image = flapsim::test_support::read_png(dir() / "flapsim-out" / (std::string(name) + ".png"));
    EXPECT_EQ(image.width, 1280) << name;
    EXPECT_EQ(image.height, 720) << name;
  }
  EXPECT_NE(r.out.find("flapsim-out/contact_sheet.png\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("video -> flapsim-out/wake/manduca_long.mp4\n"), std::string::npos) << r.out;
  EXPECT_GT(fs::file_size(dir() / "flapsim-out/wake/manduca_long.mp4"), 10000u);
  EXPECT_TRUE(fs::exists(dir() / "flapsim-out/wake/frames/frame_00179.png"));  // 4 beats, 1.5 s each at 30 fps
  const auto summary = nlohmann::json::parse(contents(dir() / "flapsim-out/wake/summary.json"));
  EXPECT_EQ(summary["steps"], 161);  // 4 beats of 40 steps, and step 0
  EXPECT_GT(summary["particle_wake"]["particles"].get<int>(), 0);
}

TEST_F(FigureCommand, BadOptionsStopWithOneLineAndNoOutput) {
  struct Case {
    const char* args;
    const char* error;
  };
  const Case cases[] = {
      {"figure wing", "flapsim: error: figure 'wing': no such figure; valid names: mesh, modes, roots, wake, forces\n"},
      {"figure mesh --size 0x720",
       "flapsim: error: --size: expected WIDTHxHEIGHT (pixels, e.g. 1280x720) with two positive whole numbers, got "
       "'0x720'\n"},
      {"figure mesh --size 1280", "got '1280'\n"},
      {"figure mesh --size 1280x720x3", "got '1280x720x3'\n"},
      {"figure mesh --size 10000x10", "--size: 10000x10 is not a usable image size"},
      {"figure mesh --lattice 8x-2", "--lattice: expected NCxNS"},
      {"figure mesh --gl vulkan", "flapsim: error: --gl: expected osmesa, egl or auto, got 'vulkan'\n"},
      {"figure roots --gl vulkan", "flapsim: error: --gl: expected osmesa, egl or auto, got 'vulkan'\n"},
      {"figure roots --format jpeg", "flapsim: error: --format: expected png, svg or pdf, got 'jpeg'\n"},
      {"figure mesh --format pdf",
       "flapsim: error: --format pdf: figure 'mesh' is a 3-D scene, written as png only "
       "(svg and pdf: roots, forces)\n"},
  };
  for (const Case& c : cases) expect_refused(c.args, c.error, 0);
}

// The paper's figure set: every registered figure at the requested size, a progress line each, and the
// contact sheet, all at once in DIR (the staging directory gone).
TEST_F(FigureCommand, FiguresDrawsEveryFigureAndAContactSheet) {
  const Run r = flapsim("figures -o set --size 480x270 --gl osmesa");
  ASSERT_EQ(r.status, 0) << r.err;
  const char* names[] = {"mesh", "modes", "roots", "forces"};
  const int n = static_cast<int>(std::size(names));
  for (int k = 0; k < n; ++k) {
    const std::string line = "[" + std::to_string(k + 1) + "/";
    const std::string target = std::string(names[k]) + " -> set/" + names[k] + ".png (";
    EXPECT_NE(r.out.find(line), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(target), std::string::npos) << r.out;
    const fs::path file = dir() / "set" / (std::string(names[k]) + ".png");
    ASSERT_TRUE(fs::exists(file)) << file;
    EXPECT_GT(fs::file_size(file), 0u);
    const flapsim::render::Image image = flapsim::test_support::read_png(file);
    EXPECT_EQ(image.width, 480) << names[k];
    EXPECT_EQ(image.height, 270) << names[k];
  }
  const flapsim::render::Image sheet = flapsim::test_support::read_png(dir() / "set/contact_sheet.png");
  EXPECT_EQ(sheet.width, 480);
  EXPECT_EQ(sheet.height, 270);
  EXPECT_NE(r.out.find("set/contact_sheet.png\n"), std::string::npos) << r.out;
  EXPECT_EQ(std::distance(fs::directory_iterator(dir()), fs::directory_iterator()), 1);  // no staging left
}

TEST_F(FigureCommand, FiguresChecksEveryOptionBeforeAnyWork) {
  std::ofstream(dir() / "a_file") << "not a directory";
  struct Case {
    const char* args;
    const char* error;
  };
  const Case cases[] = {
      {"figures --size 0x720", "--size: expected WIDTHxHEIGHT"},
      {"figures --size 9000x100", "--size: 9000x100 is not a usable image size"},
      {"figures --gl vulkan", "--gl: expected osmesa, egl or auto, got 'vulkan'"},
      {"figures --lattice 0x4", "--lattice: expected NCxNS"},
      {"figures -o a_file", "a_file"},
  };
  for (const Case& c : cases) expect_refused(c.args, c.error, 1);  // the file a_file only
}

// `flapsim modes --animate K`: one period of mode K in frames_per_cycle frames, PNGs and an MP4; a mode
// beyond those computed, or an odd size, stops before any work.
TEST_F(FigureCommand, ModesAnimateDrawsTheOscillationAndRefusesBadOptions) {
  const Run r = flapsim("modes moth -o out --animate 2 -n 2 --cycles 1 --frames-per-cycle 8 --size 160x90 --gl osmesa");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("wrote out/mode_2.mp4 and 8 frames in out/mode_2/frames\n"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir() / "out/mode_2/frames/frame_00007.png"));
  EXPECT_FALSE(fs::exists(dir() / "out/mode_2/frames/frame_00008.png"));
  EXPECT_GT(fs::file_size(dir() / "out/mode_2.mp4"), 500u);
  const flapsim::render::Image first = flapsim::test_support::read_png(dir() / "out/mode_2/frames/frame_00000.png");
  const flapsim::render::Image half = flapsim::test_support::read_png(dir() / "out/mode_2/frames/frame_00004.png");
  EXPECT_EQ(first.width, 160);
  EXPECT_NE(first.rgba, half.rgba);  // phase 0 and pi: the wing deflected the other way
  fs::remove_all(dir() / "out");
  expect_refused("modes moth -o out --animate 5", "flapsim: error: --animate: mode 5 asked for, but only 4 modes are "
                                                  "computed (raise -n)\n", 0);
  expect_refused("modes moth -o out --animate 1 --size 161x90", "--size: a video needs an even width and height", 0);
}

// `flapsim modes` draws DIR/modes.png for the model it is given: the calibrated moth (plate skin, its own
// zone factors) and the shipped one give different pictures of the paper's Fig. 3 size.
TEST_F(FigureCommand, ModesDrawsThePictureOfTheModelItIsGiven) {
  const Run calibrated =
      flapsim("modes '" + flapsim::asset_path("moth/calibrated/model.toml").string() + "' -o calibrated");
  ASSERT_EQ(calibrated.status, 0) << calibrated.err;
  EXPECT_NE(calibrated.out.find("wrote calibrated/modes.csv, mode_shapes.csv and modes.png\n"), std::string::npos)
      << calibrated.out;
  const Run moth = flapsim("modes moth -o moth");
  ASSERT_EQ(moth.status, 0) << moth.err;
  const flapsim::render::Image a = flapsim::test_support::read_png(dir() / "calibrated/modes.png");
  const flapsim::render::Image b = flapsim::test_support::read_png(dir() / "moth/modes.png");
  EXPECT_EQ(a.width, 1280);
  EXPECT_EQ(a.height, 720);
  EXPECT_NE(a.rgba, b.rgba);
}
