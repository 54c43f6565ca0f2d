// `flapsim figure` and the main job as a user meets them: the image, the printed path, the GL line, and
// a bad option stopping with one line before any work and leaving nothing behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <nlohmann/json.hpp>

#include "core/io/shipped_data.hpp"
#include "tests/render/command_test.hpp"
#include "tests/render/image_compare.hpp"
#include "tests/support/small_flap_case.hpp"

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

// The README's first command ends in `flapsim`: the figure set and its contact sheet into out/figures, the
// wake video into out/manduca_long (the directories `figures` and `render` choose themselves).
TEST_F(FigureCommand, MainJobDrawsTheFigureSetAndTheWakeVideo) {
  const Run r = flapsim("");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name : {"mesh", "modes", "roots", "wake", "forces", "contact_sheet"}) {
    const flapsim::render::Image image = flapsim::test_support::read_png(dir() / "out/figures" / (std::string(name) + ".png"));
    EXPECT_EQ(image.width, 1280) << name;
    EXPECT_EQ(image.height, 720) << name;
  }
  EXPECT_NE(r.out.find("out/figures/contact_sheet.png\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("video -> out/manduca_long/manduca_long.mp4\n"), std::string::npos) << r.out;
  EXPECT_GT(fs::file_size(dir() / "out/manduca_long/manduca_long.mp4"), 10000u);
  EXPECT_TRUE(fs::exists(dir() / "out/manduca_long/frames/frame_00179.png"));  // 4 beats, 1.5 s each at 30 fps
  const auto summary = nlohmann::json::parse(contents(dir() / "out/manduca_long/summary.json"));
  EXPECT_EQ(summary["steps"], 161);  // 4 beats of 40 steps, and step 0
  EXPECT_GT(summary["particle_wake"]["particles"].get<int>(), 0);
}

// Issue 14: the figures of a user's case (--case), and of a finished run drawn from its files without
// running it again (--run): the same wing beat, so the same image (within the image tests' tolerance,
// docs/rendering.md); without the file a figure needs, the run
// cannot make it. What a case cannot make (mesh and modes: no wing model) is refused before any work, and
// `figures` skips it with a line.
TEST_F(FigureCommand, FiguresOfACaseAndOfAFinishedRunAreTheSame) {
  std::ofstream(dir() / "flap.toml") << flapsim::test_support::small_flap_case_toml(2);
  const Run run = flapsim("run flap.toml -q --no-plot");
  ASSERT_EQ(run.status, 0) << run.err;
  for (const char* figure : {"forces", "wake"}) {
    SCOPED_TRACE(figure);
    const std::string common = std::string("figure ") + figure + " --size 320x180 --gl osmesa -q";
    const Run of_case = flapsim(common + " --case flap.toml -o of_case");
    ASSERT_EQ(of_case.status, 0) << of_case.err;
    EXPECT_EQ(of_case.out, std::string("of_case/") + figure + ".png\n");
    const Run of_run = flapsim(common + " --run out/flap -o of_run");
    ASSERT_EQ(of_run.status, 0) << of_run.err;
    const std::string png = std::string(figure) + ".png";
    const flapsim::render::Image a = flapsim::test_support::read_png(dir() / "of_case" / png);
    const flapsim::render::Image b = flapsim::test_support::read_png(dir() / "of_run" / png);
    EXPECT_EQ(a.width, 320);
    // The run's wake is read back from snapshots.bin, not kept in memory: a few edge pixels may differ.
    const flapsim::test_support::ImageDifference d = flapsim::test_support::compare_images(b, a, {});
    EXPECT_TRUE(d.matches) << "the run's " << figure << " differs from the case's: " << d.summary();
  }
  const Run roots = flapsim("figure roots --case flap.toml --size 320x180");  // default: out/<case name>
  ASSERT_EQ(roots.status, 0) << roots.err;
  EXPECT_EQ(roots.out, "out/flap/roots.png\n");
  fs::remove_all(dir() / "of_case");
  fs::remove_all(dir() / "of_run");
  fs::remove(dir() / "out/flap/wing_beat.csv");
  expect_refused("figure forces --run out/flap", "flapsim: error: figure forces: the run has no wing_beat.csv\n", 2);
  expect_refused("figure mesh --case flap.toml",
                 "flapsim: error: figure mesh: the case names no wing model (a [structure] section, or [wing] "
                 "planform = \"moth\")\n",
                 2);

  const Run figures = flapsim("figures --case flap.toml --size 320x180 --gl osmesa -o all -q");
  ASSERT_EQ(figures.status, 0) << figures.err;
  EXPECT_NE(figures.out.find("mesh: skipped: the case names no wing model"), std::string::npos) << figures.out;
  EXPECT_NE(figures.out.find("modes: skipped: the case names no wing model"), std::string::npos) << figures.out;
  for (const char* name : {"roots", "wake", "forces", "contact_sheet"})
    EXPECT_TRUE(fs::exists(dir() / "all" / (std::string(name) + ".png"))) << name;
  EXPECT_FALSE(fs::exists(dir() / "all/mesh.png"));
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

// The forces figure runs the moth cases in the system's temporary directory: a TMPDIR that names no
// directory stops it with a line saying so (exit 2), before any run and with nothing written.
TEST_F(FigureCommand, ForcesSaysSoWhenTmpdirNamesNoDirectory) {
  const std::string missing = (dir() / "no_such_dir").string();
  const char* saved = std::getenv("TMPDIR");
  const std::string previous = saved ? saved : "";
  setenv("TMPDIR", missing.c_str(), 1);
  const Run r = flapsim("figure forces -o figs --size 320x180 -q");
  if (saved) setenv("TMPDIR", previous.c_str(), 1); else unsetenv("TMPDIR");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("no temporary directory for the forces figure's runs (TMPDIR, else /tmp): "), std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir() / "figs"));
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

// `flapsim modes --animate K`: one period of mode K in frames_per_period frames, PNGs and an MP4, beside the
// figure of the modes at the same --size; a mode beyond those computed, or an odd size, stops before any work.
TEST_F(FigureCommand, ModesAnimateDrawsTheOscillationAndRefusesBadOptions) {
  const Run r = flapsim("modes moth -o out --animate 2 -n 2 --periods 1 --frames-per-period 8 --size 160x90 --gl osmesa");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("wrote out/modes.csv, mode_shapes.csv and modes.png\nwrote out/mode_2.mp4 and 8 frames in "
                       "out/mode_2/frames\n"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(flapsim::test_support::read_png(dir() / "out/modes.png").width, 160);  // --size draws it too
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
