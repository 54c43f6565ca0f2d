// Image regression of the plots drawn by Cairo (render/plot/, no GL) against captures/: the roots figure
// of the shipped kinematics and the forces figure of three synthetic runs, each at 640 x 360, 1280 x 720
// and 2560 x 1440 (the text follows the size). Here for the capture harness; logged as drawn by Cairo.
#include <cairo.h>
#include <gtest/gtest.h>

#include <string>

#include "render/plot/plot_output.hpp"
#include "tests/render/capture_check.hpp"
#include "tests/support/plot_figures.hpp"

using namespace flapsim;
using namespace flapsim::test_support;

namespace {

struct Size {
  int width, height;
};
constexpr Size kSizes[] = {{640, 360}, {1280, 720}, {2560, 1440}};

void expect_matches(const scene::PlotFigure& figure, const std::string& name) {
  const std::string drawn_by = std::string("none: drawn by Cairo ") + cairo_version_string();
  for (const Size& s : kSizes) {
    const std::string capture = name + "_" + std::to_string(s.width) + "x" + std::to_string(s.height);
    EXPECT_TRUE(matches_capture(plot::plot_image(figure, s.width, s.height), capture, drawn_by));
  }
}

}  // namespace

TEST(PlotRegression, RootsFigure) { expect_matches(roots_test_figure(), "roots_plot"); }

TEST(PlotRegression, ForcesFigureSynthetic) { expect_matches(synthetic_forces_figure(), "forces_plot_synthetic"); }
