// 2-D line plots as a Scene: axes boxes with "nice" (1-2-5) ticks and their labels, a grid, shaded
// x bands, the series as segments (solid, dashed or dotted) and a legend. A figure stacks one or more plots
// that share the x axis (the paper's Figs. 6-8: components, magnitude, direction).
//
// World frame: the figure is kFigureWidth x 1 (16:9) on z = 0, x to the right, y up, seen by an
// orthographic camera from +z. Text is drawn by the overlay at the 13 px font; the layout leaves room for
// it at 480 x 270 pixels and above (at UI scale 1; larger images scale the text with the image).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/scene/scene.hpp"

namespace flapsim::scene {

inline constexpr double kFigureWidth = 16.0 / 9.0;

enum class LineStyle { Solid, Dashed, Dotted };

struct LineSeries {
  std::string name;          // legend text
  std::vector<double> x, y;  // (n) each, n >= 2, finite
  Colour colour;
  LineStyle style = LineStyle::Solid;
};

struct AxisRange {
  double min = 0, max = 1;
};

struct PlotSpec {
  std::string title;    // centred above the axes box; may be empty
  std::string x_label;  // with its unit, e.g. "t/T"; drawn under the bottom plot of a figure
  std::string y_label;  // with its unit, e.g. "vertical force (mN)"; above the box's top-left corner
  std::vector<LineSeries> series;
  std::optional<AxisRange> x_range, y_range;  // unset: the data's range widened to whole ticks
  std::vector<AxisRange> x_bands;             // spans of x shaded behind the data (e.g. the downstroke)
};

struct PlotFigure {
  std::string title;            // at the top of the image; may be empty
  std::vector<PlotSpec> plots;  // stacked top to bottom, sharing the x range, ticks and the bottom's x label
  bool legend = true;           // every series name once (first style seen), right of the top plot
};

// Tick values k * step for the integers k with lo <= k step <= hi, where step is 1, 2 or 5 times a power
// of ten, the smallest giving at most `max_intervals` intervals over [lo, hi]; `decimals` prints the step.
struct Ticks {
  double step = 1;
  std::vector<double> values;
  int decimals = 0;
};
Ticks nice_ticks(double lo, double hi, int max_intervals = 5);
// [lo, hi] widened outwards to whole ticks of nice_ticks; an empty range (lo == hi) is widened first.
AxisRange nice_range(double lo, double hi, int max_intervals = 5);
// `value` with `decimals` decimals, "-0" printed as "0".
std::string tick_label(double value, int decimals);

// A rectangle of the world plane z = 0.
struct Rect {
  double left = 0, bottom = 0, right = 1, top = 1;
};

// What add_plot drew where, for the figure's layout and for tests.
struct PlotLayout {
  Rect box;
  AxisRange x, y;
  Ticks x_ticks, y_ticks;
  std::vector<std::pair<std::size_t, std::size_t>> series_segments;  // per series: [begin, end) in scene.segments
};

// The x range of the figure's plots: the union of their x_range or else their data, made nice.
// Throws InputError naming the plot and series for an empty series, x and y of different sizes, fewer
// than 2 points or a value that is not finite.
AxisRange shared_x_range(const PlotFigure& figure);

// Draws `plot` into `box` over `x` (the shared range): bands, grid, zero line, frame, the series clipped
// to the box, tick labels (those of x only if `x_tick_labels`), the y label and the title. The y axis has
// at most 5 intervals, fewer (at least 2) in a box too short for their labels.
PlotLayout add_plot(Scene& scene, const PlotSpec& plot, const Rect& box, const AxisRange& x, bool x_tick_labels);

// The whole figure with its camera; throws as shared_x_range, and InputError for a figure without plots.
Scene plot_figure_scene(const PlotFigure& figure);

}  // namespace flapsim::scene
