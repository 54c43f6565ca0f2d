// The drawn plot, layer by layer (render/plot/plot_layers.hpp): the text drawn alone never shares a pixel
// with everything else drawn alone, each text's ink lies in its layout box, no curve crosses the legend,
// the curves stay in their boxes, line styles and bands show as asked.
#include <gtest/gtest.h>

#include <string>

#include "render/plot/plot_layout.hpp"
#include "render/plot/plot_output.hpp"
#include "tests/support/plot_figures.hpp"

using namespace flapsim;
using namespace flapsim::plot;
using flapsim::test_support::roots_test_figure;
using flapsim::test_support::synthetic_forces_figure;

namespace {

// Drawn on transparent black (no background layer): any coverage at all counts.
bool inked(const render::Image& image, int x, int y) { return image.pixel(x, y)[3] > 0; }

bool in_box(const Box& box, int x, int y) {
  const double cx = x + 0.5, cy = y + 0.5;  // the pixel's centre
  return cx >= box.left && cx <= box.right && cy >= box.top && cy <= box.bottom;
}

struct Size {
  int width, height;
};
constexpr Size kSizes[] = {{640, 360}, {1280, 720}};

void expect_text_apart_from_drawing(const scene::PlotFigure& figure, Size size) {
  SCOPED_TRACE(figure.title + " at " + std::to_string(size.width) + " x " + std::to_string(size.height));
  const render::Image text = plot_image(figure, size.width, size.height, kText);
  const render::Image rest = plot_image(figure, size.width, size.height, kAllLayers & ~kText & ~kBackground);
  const FigureLayout layout = layout_figure(figure, size.width, size.height);
  long text_pixels = 0, shared = 0, outside_boxes = 0;
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x) {
      if (!inked(text, x, y)) continue;
      ++text_pixels;
      shared += inked(rest, x, y) ? 1 : 0;
      bool boxed = false;  // anti-aliasing may reach a pixel beyond the ink's extent
      for (const TextItem& t : layout.texts) boxed = boxed || in_box(t.box.grown(1.0), x, y);
      outside_boxes += boxed ? 0 : 1;
    }
  EXPECT_GT(text_pixels, 1000);
  EXPECT_EQ(shared, 0) << "text pixels drawn over lines, curves, bands or the legend";
  EXPECT_EQ(outside_boxes, 0) << "text ink outside every layout box";
}

}  // namespace

TEST(PlotPixels, TextDrawnAloneNeverMeetsTheDrawing) {
  for (const Size& s : kSizes) {
    expect_text_apart_from_drawing(roots_test_figure(), s);
    expect_text_apart_from_drawing(synthetic_forces_figure(), s);
  }
}

TEST(PlotPixels, CurvesStayInTheirBoxesAndOutOfTheLegend) {
  for (const scene::PlotFigure& figure : {roots_test_figure(), synthetic_forces_figure()}) {
    const render::Image curves = plot_image(figure, 1280, 720, kCurves);
    const FigureLayout layout = layout_figure(figure, 1280, 720);
    ASSERT_TRUE(layout.legend.has_value());
    long in_legend = 0, outside = 0, drawn = 0;
    for (int y = 0; y < 720; ++y)
      for (int x = 0; x < 1280; ++x) {
        if (!inked(curves, x, y)) continue;
        ++drawn;
        in_legend += in_box(layout.legend->box, x, y) ? 1 : 0;
        bool boxed = false;  // half the widest line (1.5 at scale 2) and a pixel of anti-aliasing
        for (const AxesLayout& axes : layout.axes) boxed = boxed || in_box(axes.box.grown(2.5), x, y);
        outside += boxed ? 0 : 1;
      }
    EXPECT_GT(drawn, 5000) << figure.title;
    EXPECT_EQ(in_legend, 0) << figure.title;
    EXPECT_EQ(outside, 0) << figure.title;
  }
}

// Three level lines, solid, dashed and dotted, across one plot, 1.5 wide at scale 1: along its row the
// solid one covers every pixel; the dashed one comes in dashes of 6 every 9.5 px, the dotted one in dots
// every 3 px (plot_style.hpp).
TEST(PlotPixels, SolidDashedAndDottedLinesAreToldApart) {
  scene::PlotSpec plot{"", "x", "y", {}, scene::AxisRange{0, 1}, scene::AxisRange{0, 4}, {}};
  const scene::LineStyle styles[] = {scene::LineStyle::Solid, scene::LineStyle::Dashed, scene::LineStyle::Dotted};
  for (int k = 0; k < 3; ++k)
    plot.series.push_back({"s" + std::to_string(k), {0, 1}, {3.0 - k, 3.0 - k}, {0, 0, 0, 1}, styles[k], 1.5});
  const scene::PlotFigure figure{"", {plot}, false};
  const render::Image curves = plot_image(figure, 640, 360, kCurves);
  const AxesLayout axes = layout_figure(figure, 640, 360).axes[0];
  const int from = static_cast<int>(axes.box.left) + 2, to = static_cast<int>(axes.box.right) - 2;
  double covered[3], pitch[3];
  for (int k = 0; k < 3; ++k) {
    const int y = static_cast<int>(axes.to_y(3.0 - k));  // the row the line is centred in
    int on = 0, runs = 0;
    bool previous = false;
    for (int x = from; x < to; ++x) {
      const bool now = curves.pixel(x, y)[3] > 128;
      on += now ? 1 : 0;
      runs += now && !previous ? 1 : 0;
      previous = now;
    }
    covered[k] = static_cast<double>(on) / (to - from);
    pitch[k] = static_cast<double>(to - from) / runs;
  }
  EXPECT_GT(covered[0], 0.99);
  EXPECT_NEAR(covered[1], 6.0 / 9.5, 0.05);
  EXPECT_NEAR(pitch[1], 9.5, 0.5);
  EXPECT_LT(covered[2], 0.8);
  EXPECT_NEAR(pitch[2], 3.0, 0.2);
}

TEST(PlotPixels, BandsShadeTheirSpanOnly) {
  const scene::PlotFigure figure = roots_test_figure();
  const render::Image bands = plot_image(figure, 640, 360, kBands);
  const FigureLayout layout = layout_figure(figure, 640, 360);
  const AxesLayout& axes = layout.axes[0];
  const scene::AxisRange band = axes.plot->x_bands.at(0);  // the downstroke, 0 .. about 0.55
  const int y = static_cast<int>(0.5 * (axes.box.top + axes.box.bottom));
  EXPECT_EQ(bands.pixel(static_cast<int>(axes.to_x(0.5 * (band.min + band.max))), y)[3], 255);
  EXPECT_EQ(bands.pixel(static_cast<int>(axes.to_x(0.5 * (band.max + axes.x.max))), y)[3], 0);
}
