// The plot layout without drawing: no two texts' boxes (Cairo's ink extents) overlap, no text or legend
// is inside an axes box, everything is on the canvas, the ranges cover every curve, the text follows the
// canvas size, ticks and labels are where a reader looks for them, and a wide legend goes above.
#include <gtest/gtest.h>

#include <string>

#include "core/common/errors.hpp"
#include "render/plot/plot_layout.hpp"
#include "tests/support/plot_figures.hpp"

using namespace flapsim;
using namespace flapsim::plot;
using flapsim::test_support::roots_test_figure;
using flapsim::test_support::synthetic_forces_figure;

namespace {

struct Canvas {
  double width, height;
};
// The image test sizes, and a 4:3 and a wide one.
constexpr Canvas kCanvases[] = {{640, 360}, {1280, 720}, {2560, 1440}, {800, 600}, {1000, 300}};

std::string describe(const Box& b) {
  return "[" + std::to_string(b.left) + ", " + std::to_string(b.top) + " .. " + std::to_string(b.right) + ", " +
         std::to_string(b.bottom) + "]";
}

bool inside(const Box& inner, const Box& outer) {
  return inner.left >= outer.left && inner.right <= outer.right && inner.top >= outer.top &&
         inner.bottom <= outer.bottom;
}

// What every figure's layout keeps to, at any canvas.
void expect_clean_layout(const scene::PlotFigure& figure, Canvas canvas) {
  SCOPED_TRACE(figure.title + " at " + std::to_string(canvas.width) + " x " + std::to_string(canvas.height));
  const FigureLayout layout = layout_figure(figure, canvas.width, canvas.height);
  const Box page{0, 0, canvas.width, canvas.height};
  // One device unit apart at the least (a pixel at 640 x 360), so anti-aliased edges do not meet either.
  const double gap = layout.scale;
  ASSERT_FALSE(layout.texts.empty());
  for (std::size_t a = 0; a < layout.texts.size(); ++a) {
    const TextItem& t = layout.texts[a];
    EXPECT_GT(t.box.width(), 0) << t.text;
    EXPECT_TRUE(inside(t.box, page)) << t.text << " " << describe(t.box);
    for (std::size_t b = a + 1; b < layout.texts.size(); ++b)
      EXPECT_FALSE(t.box.grown(0.5 * gap).overlaps(layout.texts[b].box.grown(0.5 * gap)))
          << "'" << t.text << "' " << describe(t.box) << " and '" << layout.texts[b].text << "' "
          << describe(layout.texts[b].box);
    for (const AxesLayout& axes : layout.axes)
      EXPECT_FALSE(t.box.overlaps(axes.box.grown(gap))) << "'" << t.text << "' in the axes " << describe(axes.box);
  }
  ASSERT_TRUE(layout.legend.has_value());
  EXPECT_TRUE(inside(layout.legend->box, page)) << describe(layout.legend->box);
  for (const AxesLayout& axes : layout.axes) {
    EXPECT_TRUE(inside(axes.box, page)) << describe(axes.box);
    EXPECT_FALSE(layout.legend->box.overlaps(axes.box.grown(gap))) << describe(layout.legend->box);
  }
  for (std::size_t k = 0; k + 1 < layout.axes.size(); ++k)  // stacked top to bottom, apart
    EXPECT_LT(layout.axes[k].box.bottom, layout.axes[k + 1].box.top);
}

}  // namespace

TEST(PlotLayout, TextsAndTheLegendNeverOverlapEachOtherOrThePlots) {
  for (const Canvas& c : kCanvases) {
    expect_clean_layout(roots_test_figure(), c);
    expect_clean_layout(synthetic_forces_figure(), c);
  }
}

TEST(PlotLayout, EveryCurveLiesInsideItsAxesRanges) {
  scene::PlotFigure figure = synthetic_forces_figure();
  // A spike far above the rest, and one ending exactly on a nice value.
  figure.plots[1].series[0].y[20] = 87.3;
  figure.plots[2].series[1].y.back() = 40.0;
  const FigureLayout layout = layout_figure(figure, 1280, 720);
  for (const AxesLayout& axes : layout.axes)
    for (const scene::LineSeries& s : axes.plot->series)
      for (std::size_t k = 0; k < s.y.size(); ++k) {
        EXPECT_GE(s.x[k], axes.x.min);
        EXPECT_LE(s.x[k], axes.x.max);
        EXPECT_GE(s.y[k], axes.y.min) << axes.plot->y_label << " " << s.name << " " << k;
        EXPECT_LE(s.y[k], axes.y.max) << axes.plot->y_label << " " << s.name << " " << k;
      }
  EXPECT_GE(layout.axes[1].y.max, 87.3);
}

TEST(PlotLayout, TextAndLinesScaleWithTheCanvas) {
  const FigureLayout small = layout_figure(roots_test_figure(), 640, 360);
  const FigureLayout large = layout_figure(roots_test_figure(), 1280, 720);
  EXPECT_DOUBLE_EQ(small.scale, 1.0);
  EXPECT_DOUBLE_EQ(large.scale, 2.0);
  ASSERT_EQ(small.texts.size(), large.texts.size());
  for (std::size_t k = 0; k < small.texts.size(); ++k) {
    EXPECT_EQ(small.texts[k].text, large.texts[k].text);
    EXPECT_DOUBLE_EQ(large.texts[k].size, 2 * small.texts[k].size) << small.texts[k].text;
    // Unhinted outlines: the ink scales with the font, to rounding.
    EXPECT_NEAR(large.texts[k].box.left, 2 * small.texts[k].box.left, 1e-6 * 1280) << small.texts[k].text;
    EXPECT_NEAR(large.texts[k].box.top, 2 * small.texts[k].box.top, 1e-6 * 720) << small.texts[k].text;
  }
  EXPECT_NEAR(large.axes[0].box.width(), 2 * small.axes[0].box.width(), 1e-6 * 1280);
}

TEST(PlotLayout, MajorTicksAreLabelledMinorTicksLieBetweenAndOnlyTheBottomPlotLabelsX) {
  const FigureLayout layout = layout_figure(synthetic_forces_figure(), 1280, 720);
  ASSERT_EQ(layout.axes.size(), 4u);
  int x_tick_labels = 0, x_axis_labels = 0;
  for (const TextItem& t : layout.texts) {
    x_tick_labels += t.text == "0.4" ? 1 : 0;  // an x tick: the y ticks here are whole numbers
    x_axis_labels += t.text.rfind("t/T", 0) == 0 ? 1 : 0;
  }
  EXPECT_EQ(x_tick_labels, 1);
  EXPECT_EQ(x_axis_labels, 1);
  for (const AxesLayout& axes : layout.axes) {
    EXPECT_GE(axes.y_ticks.values.size(), 3u) << axes.plot->y_label;
    EXPECT_FALSE(axes.y_minor.empty());
    for (double v : axes.y_ticks.values) {
      // Each major y tick has its label, right of nothing but the margin, level with the tick.
      const std::string label = scene::tick_label(v, axes.y_ticks.decimals);
      bool found = false;
      for (const TextItem& t : layout.texts)
        if (t.text == label && t.box.right < axes.box.left && t.box.top < axes.to_y(v) && t.box.bottom > axes.to_y(v))
          found = true;
      EXPECT_TRUE(found) << axes.plot->y_label << ": " << label;
    }
    EXPECT_EQ(axes.x_ticks.values.size(), 6u);  // 0, 0.2, ... 1
    EXPECT_EQ(axes.x_minor.size(), 5u * 3u);  // steps of 0.2 split in 4
  }
}

TEST(PlotLayout, ALegendTooWideForTheRightGoesAboveThePlots) {
  scene::PlotFigure figure = roots_test_figure();
  figure.plots[0].series[0].name = "φ, the flap angle of the root about the body's x axis, positive up (Eq. 2)";
  const FigureLayout layout = layout_figure(figure, 1280, 720);
  ASSERT_TRUE(layout.legend.has_value());
  EXPECT_LT(layout.legend->box.bottom, layout.axes[0].box.top);
  EXPECT_GT(layout.axes[0].box.right, 0.9 * 1280);  // the plots keep the width
  expect_clean_layout(figure, {1280, 720});
  expect_clean_layout(figure, {640, 360});
}

TEST(PlotLayout, BadCanvasesAreRefused) {
  EXPECT_THROW(layout_figure(roots_test_figure(), 0, 360), InputError);
  scene::PlotFigure tall{"tall", {}, true};
  for (int k = 0; k < 16; ++k)
    for (const scene::PlotSpec& plot : synthetic_forces_figure().plots) tall.plots.push_back(plot);
  try {
    layout_figure(tall, 640, 360);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "figure 'tall': 64 stacked plots do not fit 640 x 360");
  }
  EXPECT_THROW(layout_figure(scene::PlotFigure{"empty", {}, true}, 640, 360), InputError);
}
