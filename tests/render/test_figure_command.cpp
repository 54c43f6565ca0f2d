// `flapsim figure` and the main job as a user meets them: the image, the printed path, the GL line, and
// a bad option stopping with one line before any work and leaving nothing behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <string>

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

TEST_F(FigureCommand, MainJobWritesTheMeshFigureIntoFlapsimOut) {
  const Run r = flapsim("");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "flapsim-out/mesh.png\n");
  const flapsim::render::Image image = flapsim::test_support::read_png(dir() / "flapsim-out/mesh.png");
  EXPECT_EQ(image.width, 1280);
  EXPECT_EQ(image.height, 720);
}

TEST_F(FigureCommand, BadOptionsStopWithOneLineAndNoOutput) {
  struct Case {
    const char* args;
    const char* error;
  };
  const Case cases[] = {
      {"figure wing", "flapsim: error: figure 'wing': no such figure; valid names: mesh, wake\n"},
      {"figure mesh --size 0x720",
       "flapsim: error: --size: expected WIDTHxHEIGHT (pixels, e.g. 1280x720) with two positive whole numbers, got "
       "'0x720'\n"},
      {"figure mesh --size 1280", "got '1280'\n"},
      {"figure mesh --size 1280x720x3", "got '1280x720x3'\n"},
      {"figure mesh --size 10000x10", "--size: 10000x10 is not a usable image size"},
      {"figure mesh --lattice 8x-2", "--lattice: expected NCxNS"},
      {"figure mesh --gl vulkan", "flapsim: error: --gl: expected osmesa, egl or auto, got 'vulkan'\n"},
  };
  for (const Case& c : cases) {
    const Run r = flapsim(c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_NE(r.err.find(c.error), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.args << ": " << r.err;
    EXPECT_EQ(r.out, "") << c.args;
    EXPECT_TRUE(empty()) << c.args << " left output behind";
  }
}
