// The plot scene's draw data, without GL: 1-2-5 ticks for known ranges, one segment per data interval,
// everything inside its axes box, stacked plots sharing x, and bad series refused rather than drawn blank.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/common/errors.hpp"
#include "core/scene/plot_scene.hpp"

using namespace flapsim;
using namespace flapsim::scene;

namespace {

LineSeries line(const std::string& name, int points, double slope, LineStyle style = LineStyle::Solid) {
  LineSeries s{name, {}, {}, Colour{0.1f, 0.2f, 0.9f, 1.0f}, style};
  for (int k = 0; k < points; ++k) {
    s.x.push_back(k / double(points - 1));
    s.y.push_back(slope * s.x.back());
  }
  return s;
}

bool inside(const Rect& box, const Vec3& p) {
  const double eps = 1e-12;
  return p.x() >= box.left - eps && p.x() <= box.right + eps && p.y() >= box.bottom - eps && p.y() <= box.top + eps;
}

void expect_ticks(const Ticks& t, double step, std::vector<double> values, int decimals) {
  EXPECT_DOUBLE_EQ(t.step, step);
  ASSERT_EQ(t.values.size(), values.size());
  for (std::size_t k = 0; k < values.size(); ++k) EXPECT_NEAR(t.values[k], values[k], 1e-12 * step) << k;
  EXPECT_EQ(t.decimals, decimals);
}

}  // namespace

TEST(PlotScene, NiceTicksAreOneTwoOrFiveTimesAPowerOfTen) {
  expect_ticks(nice_ticks(0, 1), 0.2, {0, 0.2, 0.4, 0.6, 0.8, 1.0}, 1);
  expect_ticks(nice_ticks(0, 100), 20, {0, 20, 40, 60, 80, 100}, 0);
  expect_ticks(nice_ticks(-37, 52), 20, {-20, 0, 20, 40}, 0);
  expect_ticks(nice_ticks(-0.013, 0.031), 0.01, {-0.01, 0, 0.01, 0.02, 0.03}, 2);
  expect_ticks(nice_ticks(0, 360, 8), 50, {0, 50, 100, 150, 200, 250, 300, 350}, 0);
  expect_ticks(nice_ticks(1200, 1300), 20, {1200, 1220, 1240, 1260, 1280, 1300}, 0);
}

TEST(PlotScene, NiceRangeWidensToWholeTicks) {
  const AxisRange r = nice_range(-37, 52);
  EXPECT_DOUBLE_EQ(r.min, -40);
  EXPECT_DOUBLE_EQ(r.max, 60);
  const AxisRange exact = nice_range(0, 1);
  EXPECT_DOUBLE_EQ(exact.min, 0);
  EXPECT_DOUBLE_EQ(exact.max, 1);
  const AxisRange flat = nice_range(5, 5);  // a constant series still gets an axis around it
  EXPECT_LT(flat.min, 5);
  EXPECT_GT(flat.max, 5);
}

TEST(PlotScene, TickLabelsPrintTheStepsDecimalsAndNoNegativeZero) {
  EXPECT_EQ(tick_label(0.4, 1), "0.4");
  EXPECT_EQ(tick_label(-20, 0), "-20");
  EXPECT_EQ(tick_label(-1e-17, 2), "0.00");
}

TEST(PlotScene, ASolidSeriesHasOneSegmentPerIntervalInsideTheBox) {
  Scene scene;
  PlotSpec plot{"", "t/T", "y", {line("a", 11, 3.0), line("b", 21, -2.0)}, {}, {}, {}};
  const Rect box{0.2, 0.1, 1.5, 0.9};
  const PlotLayout layout = add_plot(scene, plot, box, {0, 1}, true);
  ASSERT_EQ(layout.series_segments.size(), 2u);
  EXPECT_EQ(layout.series_segments[0].second - layout.series_segments[0].first, 10u);
  EXPECT_EQ(layout.series_segments[1].second - layout.series_segments[1].first, 20u);
  EXPECT_DOUBLE_EQ(layout.y.min, -2.0);  // data -2 .. 3, ticks of 1
  EXPECT_DOUBLE_EQ(layout.y.max, 3.0);
  for (const Segment& s : scene.segments) {
    EXPECT_TRUE(inside(box, s.from)) << s.from.transpose();
    EXPECT_TRUE(inside(box, s.to)) << s.to.transpose();
  }
  // Series a's first point (0, 0) and last (1, 3) land on the box's left edge and top-right corner.
  const Segment& first = scene.segments[layout.series_segments[0].first];
  const Segment& last = scene.segments[layout.series_segments[0].second - 1];
  EXPECT_NEAR(first.from.x(), box.left, 1e-12);
  EXPECT_NEAR(first.from.y(), box.bottom + 2.0 / 5.0 * (box.top - box.bottom), 1e-12);
  EXPECT_NEAR(last.to.x(), box.right, 1e-12);
  EXPECT_NEAR(last.to.y(), box.top, 1e-12);
}

TEST(PlotScene, AGivenRangeClipsTheSeriesToTheBox) {
  Scene scene;
  PlotSpec plot{"", "", "", {line("steep", 5, 10.0)}, {}, AxisRange{0, 5}, {}};
  const Rect box{0, 0, 1, 1};
  const PlotLayout layout = add_plot(scene, plot, box, {0, 1}, true);
  const auto [begin, end] = layout.series_segments[0];
  ASSERT_EQ(end - begin, 2u);  // y = 0, 2.5, 5 stay; the intervals to 7.5 and 10 lie above the box
  for (std::size_t k = begin; k < end; ++k) {
    EXPECT_TRUE(inside(box, scene.segments[k].from));
    EXPECT_TRUE(inside(box, scene.segments[k].to));
  }
}

TEST(PlotScene, DashedAndDottedSeriesAreBrokenInsideTheirSpan) {
  for (LineStyle style : {LineStyle::Dashed, LineStyle::Dotted}) {
    Scene scene;
    PlotSpec plot{"", "", "", {line("d", 11, 1.0, style)}, {}, {}, {}};
    const PlotLayout layout = add_plot(scene, plot, {0, 0, 1, 1}, {0, 1}, false);
    const auto [begin, end] = layout.series_segments[0];
    EXPECT_GT(end - begin, 10u);
    double drawn = 0;
    for (std::size_t k = begin; k < end; ++k) drawn += (scene.segments[k].to - scene.segments[k].from).norm();
    EXPECT_GT(drawn, 0.2 * std::sqrt(2.0));
    EXPECT_LT(drawn, 0.7 * std::sqrt(2.0));  // the diagonal of the unit box, partly drawn
  }
}

TEST(PlotScene, StackedPlotsShareTheXAxisAndOnlyTheBottomOneLabelsIt) {
  PlotFigure figure{"Forces", {}, true};
  for (const char* name : {"vertical (mN)", "horizontal (mN)", "direction (deg)"})
    figure.plots.push_back(
        {"", "t/T", name, {line("forced", 11, 2.0), line("free", 11, 1.0, LineStyle::Dashed)}, {}, {}, {}});
  const Scene scene = plot_figure_scene(figure);
  int x_tick_labels = 0, legend_labels = 0, x_axis_labels = 0;
  for (const Label& l : scene.labels) {
    x_tick_labels += l.text == "0.4" ? 1 : 0;  // an x tick: the y ticks here are 0, 0.5, 1, ...
    legend_labels += l.text == "forced" || l.text == "free" ? 1 : 0;
    x_axis_labels += l.text == "t/T" ? 1 : 0;
  }
  EXPECT_EQ(x_tick_labels, 1);
  EXPECT_EQ(legend_labels, 2);
  EXPECT_EQ(x_axis_labels, 1);
  const Bounds b = scene_bounds(scene);
  EXPECT_GE(b.lo.x(), 0.0);
  EXPECT_LE(b.hi.x(), kFigureWidth);
  EXPECT_GE(b.lo.y(), 0.0);
  EXPECT_LE(b.hi.y(), 1.0);
  EXPECT_EQ(scene.camera.projection, Projection::Orthographic);
}

TEST(PlotScene, EmptyOrBrokenSeriesAreRefusedNotDrawnBlank) {
  auto figure_with = [](LineSeries s) { return PlotFigure{"", {PlotSpec{"", "", "F (mN)", {s}, {}, {}, {}}}, true}; };
  LineSeries empty{"forced", {}, {}, {}, LineStyle::Solid};
  EXPECT_THROW(plot_figure_scene(figure_with(empty)), InputError);
  try {
    plot_figure_scene(figure_with(empty));
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("series 'forced': no points"), std::string::npos) << e.what();
  }
  LineSeries mismatched = line("m", 4, 1.0);
  mismatched.y.pop_back();
  EXPECT_THROW(plot_figure_scene(figure_with(mismatched)), InputError);
  LineSeries single = line("s", 2, 1.0);
  single.x.pop_back();
  single.y.pop_back();
  EXPECT_THROW(plot_figure_scene(figure_with(single)), InputError);
  LineSeries nan = line("n", 4, 1.0);
  nan.y[2] = std::nan("");
  EXPECT_THROW(plot_figure_scene(figure_with(nan)), InputError);
  EXPECT_THROW(plot_figure_scene(PlotFigure{"none", {}, true}), InputError);
  EXPECT_THROW(plot_figure_scene(PlotFigure{"", {PlotSpec{"", "", "y", {}, {}, {}, {}}}, true}), InputError);
}
