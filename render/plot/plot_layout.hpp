// Where everything of a plot figure goes on a canvas of width x height device units (pixels for PNG,
// points for SVG and PDF), x right and y down from the top-left corner. Sizes are those of plot_style.hpp
// times scale = min(width / 640, height / 360), so text and lines follow the canvas. Every text's box is
// Cairo's ink extent of it in the plot font: a test can check what overlaps without drawing.
//
// From the top: the title; the legend in rows when it is too wide for the right (more than 30 % of the
// canvas); the plots stacked, each with its label (and title) above its box, sharing x; the bottom plot's
// x tick labels and the x label. y tick labels left of each box; the legend, framed, right of the top box.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/scene/plot_figure.hpp"
#include "render/image_rect.hpp"

namespace flapsim::plot {

using Box = render::ImageRect;  // a text's ink, an axes' or the legend's frame on the canvas

struct TextItem {
  std::string text;
  double size = 0;      // font size, device units
  double x = 0, y = 0;  // where the baseline starts
  Box box;              // the ink's extent
};

struct AxesLayout {
  const scene::PlotSpec* plot = nullptr;
  Box box;
  scene::AxisRange x, y;
  scene::Ticks x_ticks, y_ticks;
  std::vector<double> x_minor, y_minor;

  double to_x(double value) const { return box.left + (value - x.min) / (x.max - x.min) * box.width(); }
  double to_y(double value) const { return box.bottom - (value - y.min) / (y.max - y.min) * box.height(); }
};

struct LegendEntry {
  const scene::LineSeries* series = nullptr;  // how the sample is drawn
  double x0 = 0, x1 = 0, y = 0;               // the sample line; the entry's text is in FigureLayout::texts
};

struct LegendLayout {
  Box box;  // the frame
  std::vector<LegendEntry> entries;
};

struct FigureLayout {
  double width = 0, height = 0;
  double scale = 1;              // device units per reference unit
  std::vector<AxesLayout> axes;  // top to bottom, pointing into the figure laid out
  std::optional<LegendLayout> legend;
  std::vector<TextItem> texts;
};

// Checks `figure` (InputError as scene::check_plot_figure) and lays it out. Throws InputError for a
// canvas that is not positive or too small for its stacked plots, FontUnavailable without the font.
FigureLayout layout_figure(const scene::PlotFigure& figure, double width, double height);

}  // namespace flapsim::plot
