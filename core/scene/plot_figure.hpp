// What a 2-D line plot shows, as plain data: one or more stacked plots sharing the x axis (the paper's
// Figs. 6-8: components, magnitude, direction), their series, labels and shaded x bands, and the "nice"
// (1-2-5) ticks of their axes. render/plot/ draws it with Cairo into PNG, SVG or PDF; a test of a figure
// builder needs neither. Text is UTF-8 and may use any glyph of DejaVu Sans (φ, θ, ψ, α, Γ, Δ, m², °).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/scene/scene.hpp"

namespace flapsim::scene {

enum class LineStyle { Solid, Dashed, Dotted };

struct LineSeries {
  std::string name;          // legend text
  std::vector<double> x, y;  // (n) each, n >= 2, finite
  Colour colour;
  LineStyle style = LineStyle::Solid;
  double width = 1.5;  // at the 640 x 360 reference canvas (px or pt); scales with the canvas like the text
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
  bool legend = true;           // every series name once (first style seen), outside the plots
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
// The minor ticks of `major` inside [lo, hi], majors excluded: a step of 2 x 10^k split in 4, else in 5.
std::vector<double> minor_ticks(const Ticks& major, double lo, double hi);
// `value` with `decimals` decimals, negative numbers with the minus sign U+2212, "-0" printed as "0".
std::string tick_label(double value, int decimals);

// The smallest and largest y (or x) of the plot's series.
AxisRange data_range(const PlotSpec& plot, bool x_axis);

// Throws InputError naming the figure, plot and series for a figure without plots, a plot without
// series, an empty series, x and y of different sizes, fewer than 2 points, a value that is not finite
// or a given range with min >= max: a figure is never drawn blank.
void check_plot_figure(const PlotFigure& figure);

// The x range of the figure's plots: the union of their x_range or else their data, made nice.
AxisRange shared_x_range(const PlotFigure& figure);

// The y range of a plot: its y_range, or else its data widened to whole ticks of at most `max_intervals`.
AxisRange y_range_of(const PlotSpec& plot, int max_intervals);

// The ranges of an overlay's small plot (Plot, scene.hpp): x the series' data, y their values and 0
// widened to whole ticks of at most 4 intervals, so every curve is inside the box. [0, 1] when empty.
AxisRange inset_x_range(const Plot& plot);
AxisRange inset_y_range(const Plot& plot);

// A legend's entries: the first series of each name, in drawing order (pointers into `figure`).
std::vector<const LineSeries*> legend_entries(const PlotFigure& figure);

}  // namespace flapsim::scene
