// sweep.png's figure (core/scene/sweep_figure.hpp): the chosen columns against the first varied key, a line
// per value of the others, points in x order, failed cases left out, and a first key that is no number
// refused.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/scene/sweep_figure.hpp"
#include "tests/core/test_case_files.hpp"

namespace flapsim::scene {
namespace {

// A row of two varied values whose outputs are all `value`.
SweepRow row(int index, const std::string& x, const std::string& other, double value, const std::string& status = "ok") {
  return {index, {x, other}, status, std::vector<double>(sweep_output_columns().size(), value), {}};
}

TEST(SweepFigure, ALinePerValueOfTheOtherKeysInXOrder) {
  const std::vector<SweepRow> rows = {row(0, "5", "2", 1.0), row(1, "5", "4", 2.0), row(2, "3", "2", 3.0),
                                      row(3, "3", "4", 4.0), row(4, "4", "2", 9.0, "numerical_error"),
                                      row(5, "4", "4", std::numeric_limits<double>::quiet_NaN())};
  const PlotFigure f = sweep_figure("t", {"flow.speed", "lattice.spanwise"}, rows, {"mean_Fz", "speed"});
  ASSERT_EQ(f.plots.size(), 2u);
  EXPECT_EQ(f.plots[0].y_label, "mean_Fz (N)");
  EXPECT_EQ(f.plots[1].y_label, "speed (m/s)");
  EXPECT_EQ(f.plots[0].x_label, "flow.speed");
  ASSERT_EQ(f.plots[0].series.size(), 2u);
  EXPECT_EQ(f.plots[0].series[0].name, "lattice.spanwise = 2");
  EXPECT_EQ(f.plots[0].series[0].x, (std::vector<double>{3, 5}));  // the failed case 4 left out
  EXPECT_EQ(f.plots[0].series[0].y, (std::vector<double>{3, 1}));
  EXPECT_EQ(f.plots[0].series[1].x, (std::vector<double>{3, 5}));  // case 5's NaN left out
  EXPECT_NE(f.plots[0].series[0].colour, f.plots[0].series[1].colour);
  EXPECT_TRUE(f.legend);
}

TEST(SweepFigure, AFirstKeyThatIsNoNumberOrTooFewPointsGiveNoFigure) {
  const std::vector<SweepRow> words = {row(0, "free", "2", 1.0), row(1, "none", "2", 2.0)};
  EXPECT_EQ(testing::input_error([&] { sweep_figure("t", {"wake.model", "x"}, words, {"mean_Fz"}); }),
            "sweep.png: wake.model = free is not a number (the x axis is the first varied key)");
  const std::vector<SweepRow> one = {row(0, "3", "2", 1.0), row(1, "4", "3", 2.0)};
  EXPECT_EQ(testing::input_error([&] { sweep_figure("t", {"flow.speed", "x"}, one, {"mean_Fz"}); }),
            "sweep.png: mean_Fz: no two finished cases along flow.speed with a value");
}

}  // namespace
}  // namespace flapsim::scene
