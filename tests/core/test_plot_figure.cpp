// The plot description without drawing it: 1-2-5 ticks and their minor ticks for known ranges, ranges
// widened to whole ticks, tick labels, the legend's entries, and bad figures refused rather than drawn
// blank. How it is drawn is tested in tests/plot/.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/common/errors.hpp"
#include "core/scene/plot_figure.hpp"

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

void expect_values(const std::vector<double>& actual, const std::vector<double>& expected, double step) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) EXPECT_NEAR(actual[k], expected[k], 1e-12 * step) << k;
}

void expect_ticks(const Ticks& t, double step, const std::vector<double>& values, int decimals) {
  EXPECT_DOUBLE_EQ(t.step, step);
  expect_values(t.values, values, step);
  EXPECT_EQ(t.decimals, decimals);
}

PlotFigure figure_with(const LineSeries& s) {
  return PlotFigure{"", {PlotSpec{"", "", "F (mN)", {s}, {}, {}, {}}}, true};
}

}  // namespace

TEST(PlotFigure, NiceTicksAreOneTwoOrFiveTimesAPowerOfTen) {
  expect_ticks(nice_ticks(0, 1), 0.2, {0, 0.2, 0.4, 0.6, 0.8, 1.0}, 1);
  expect_ticks(nice_ticks(0, 100), 20, {0, 20, 40, 60, 80, 100}, 0);
  expect_ticks(nice_ticks(-37, 52), 20, {-20, 0, 20, 40}, 0);
  expect_ticks(nice_ticks(-0.013, 0.031), 0.01, {-0.01, 0, 0.01, 0.02, 0.03}, 2);
  expect_ticks(nice_ticks(0, 360, 8), 50, {0, 50, 100, 150, 200, 250, 300, 350}, 0);
  expect_ticks(nice_ticks(1200, 1300), 20, {1200, 1220, 1240, 1260, 1280, 1300}, 0);
}

TEST(PlotFigure, MinorTicksSplitAStepOfTwoInFourAndOthersInFive) {
  expect_values(minor_ticks(nice_ticks(0, 1), 0, 1), {0.05, 0.1, 0.15, 0.25, 0.3, 0.35, 0.45, 0.5, 0.55, 0.65, 0.7,
                                                      0.75, 0.85, 0.9, 0.95},
                0.2);
  expect_values(minor_ticks(nice_ticks(-50, 100, 3), -50, 100), {-40, -30, -20, -10, 10, 20, 30, 40, 60, 70, 80, 90},
                50);
  // Below the first major and above the last, as far as the range goes.
  expect_values(minor_ticks(nice_ticks(-37, 52), -37, 52), {-35, -30, -25, -15, -10, -5, 5, 10, 15, 25, 30, 35, 45, 50},
                20);
}

TEST(PlotFigure, NiceRangeWidensToWholeTicksAndNoMoreIntervalsThanAsked) {
  const AxisRange r = nice_range(-37, 52);
  EXPECT_DOUBLE_EQ(r.min, -40);
  EXPECT_DOUBLE_EQ(r.max, 60);
  const AxisRange exact = nice_range(0, 1);
  EXPECT_DOUBLE_EQ(exact.min, 0);
  EXPECT_DOUBLE_EQ(exact.max, 1);
  // Steps of 20 would need -60 .. 60 (6 intervals): steps of 50 give -50 .. 100 (3).
  const AxisRange wider = nice_range(-41, 52);
  EXPECT_DOUBLE_EQ(wider.min, -50);
  EXPECT_DOUBLE_EQ(wider.max, 100);
  const AxisRange three = nice_range(-41, 52, 3);
  EXPECT_DOUBLE_EQ(three.min, -50);
  EXPECT_DOUBLE_EQ(three.max, 100);
  const AxisRange flat = nice_range(5, 5);  // a constant series still gets an axis around it
  EXPECT_LT(flat.min, 5);
  EXPECT_GT(flat.max, 5);
}

TEST(PlotFigure, TickLabelsPrintTheStepsDecimalsWithAMinusSignAndNoNegativeZero) {
  EXPECT_EQ(tick_label(0.4, 1), "0.4");
  EXPECT_EQ(tick_label(-20, 0), "\u221220");
  EXPECT_EQ(tick_label(-0.05, 2), "\u22120.05");
  EXPECT_EQ(tick_label(-1e-17, 2), "0.00");
}

TEST(PlotFigure, StackedPlotsShareOneXRangeAndTheLegendNamesEachSeriesOnce) {
  PlotFigure figure{"Forces", {}, true};
  figure.plots.push_back(
      {"", "t/T", "a", {line("forced", 11, 2.0), line("free", 11, 1.0, LineStyle::Dashed)}, {}, {}, {}});
  LineSeries later = line("free", 5, 1.0, LineStyle::Dotted);
  for (double& x : later.x) x = 0.2 + 1.1 * x;  // 0.2 .. 1.3
  figure.plots.push_back({"", "t/T", "b", {later}, {}, {}, {}});
  const AxisRange x = shared_x_range(figure);
  EXPECT_DOUBLE_EQ(x.min, 0.0);
  EXPECT_DOUBLE_EQ(x.max, 1.5);  // 0 .. 1.3 in whole ticks of 0.5 (at most 5 intervals)
  const std::vector<const LineSeries*> legend = legend_entries(figure);
  ASSERT_EQ(legend.size(), 2u);
  EXPECT_EQ(legend[0]->name, "forced");
  EXPECT_EQ(legend[1]->style, LineStyle::Dashed);  // the first "free" drawn
  figure.plots[1].x_range = AxisRange{0, 0.9};
  EXPECT_DOUBLE_EQ(shared_x_range(figure).max, 1.0);  // a given range stands for its plot's data, not widened
}

TEST(PlotFigure, EmptyOrBrokenSeriesAreRefusedNotDrawnBlank) {
  LineSeries empty{"forced", {}, {}, {}, LineStyle::Solid};
  try {
    check_plot_figure(figure_with(empty));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("plot 'F (mN)': series 'forced': no points"), std::string::npos) << e.what();
  }
  LineSeries mismatched = line("m", 4, 1.0);
  mismatched.y.pop_back();
  EXPECT_THROW(check_plot_figure(figure_with(mismatched)), InputError);
  LineSeries single = line("s", 2, 1.0);
  single.x.pop_back();
  single.y.pop_back();
  EXPECT_THROW(check_plot_figure(figure_with(single)), InputError);
  LineSeries nan = line("n", 4, 1.0);
  nan.y[2] = std::nan("");
  EXPECT_THROW(check_plot_figure(figure_with(nan)), InputError);
  PlotFigure bad_range = figure_with(line("r", 4, 1.0));
  bad_range.plots[0].y_range = AxisRange{2, 2};
  EXPECT_THROW(check_plot_figure(bad_range), InputError);
  EXPECT_THROW(check_plot_figure(PlotFigure{"none", {}, true}), InputError);
  EXPECT_THROW(check_plot_figure(PlotFigure{"", {PlotSpec{"", "", "y", {}, {}, {}, {}}}, true}), InputError);
  EXPECT_NO_THROW(check_plot_figure(figure_with(line("ok", 2, 1.0))));
}
