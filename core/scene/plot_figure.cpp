#include "core/scene/plot_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include "core/common/errors.hpp"

namespace flapsim::scene {
namespace {

std::string where(const PlotSpec& plot) { return "plot '" + (plot.title.empty() ? plot.y_label : plot.title) + "'"; }

void check_range(const std::optional<AxisRange>& range, const std::string& what) {
  if (range && !(range->max > range->min)) throw InputError(what + " range must have min < max");
}

void check_plot(const PlotSpec& plot) {
  if (plot.series.empty()) throw InputError(where(plot) + ": no series to draw");
  for (const LineSeries& s : plot.series) {
    const std::string name = where(plot) + ": series '" + s.name + "'";
    if (s.x.empty() || s.y.empty())
      throw InputError(name + ": no points (an empty series is never drawn as a blank plot)");
    if (s.x.size() != s.y.size())
      throw InputError(name + ": " + std::to_string(s.x.size()) + " x values but " + std::to_string(s.y.size()) +
                       " y values");
    if (s.x.size() < 2) throw InputError(name + ": a line needs at least 2 points, got 1");
    for (std::size_t k = 0; k < s.x.size(); ++k)
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k]))
        throw InputError(name + ": point " + std::to_string(k) + " is not a finite number");
  }
  check_range(plot.x_range, where(plot) + ": x");
  check_range(plot.y_range, where(plot) + ": y");
}

}  // namespace

Ticks nice_ticks(double lo, double hi, int max_intervals) {
  if (!(hi > lo) || max_intervals < 1) throw InputError("nice_ticks: expected lo < hi and at least 1 interval");
  const double raw = (hi - lo) / max_intervals;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  Ticks ticks;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    ticks.step = m * decade;
    if (ticks.step >= raw * (1 - 1e-9)) break;
  }
  const double tolerance = 1e-9 * ticks.step;
  for (long k = std::lround(std::ceil((lo - tolerance) / ticks.step)); k * ticks.step <= hi + tolerance; ++k)
    ticks.values.push_back(k == 0 ? 0.0 : k * ticks.step);
  ticks.decimals = std::max(0, -static_cast<int>(std::floor(std::log10(ticks.step) + 1e-9)));
  return ticks;
}

AxisRange nice_range(double lo, double hi, int max_intervals) {
  if (hi <= lo) {
    const double pad = lo != 0 ? 0.1 * std::abs(lo) : 1.0;
    lo -= pad;
    hi += pad;
  }
  // Widening may add an interval at each end: then the next larger step, until the range has at most
  // max_intervals of them.
  for (double step = nice_ticks(lo, hi, max_intervals).step;;) {
    const double tolerance = 1e-9 * step;
    const AxisRange range{std::floor((lo + tolerance) / step) * step, std::ceil((hi - tolerance) / step) * step};
    if ((range.max - range.min) / step <= max_intervals + 1e-9) return range;
    const double decade = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    const long mantissa = std::lround(step / decade);
    step = (mantissa == 1 ? 2 : mantissa == 2 ? 5 : 10) * decade;
  }
}

std::vector<double> minor_ticks(const Ticks& major, double lo, double hi) {
  const double mantissa = major.step / std::pow(10.0, std::floor(std::log10(major.step) + 1e-9));
  const int parts = std::lround(mantissa) == 2 ? 4 : 5;
  const double step = major.step / parts, tolerance = 1e-9 * major.step;
  std::vector<double> values;
  for (long k = std::lround(std::ceil((lo - tolerance) / step)); k * step <= hi + tolerance; ++k)
    if (k % parts != 0) values.push_back(k * step);
  return values;
}

std::string tick_label(double value, int decimals) {
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  std::string s = text;
  if (s.front() != '-') return s;
  if (s.find_first_not_of("-0.") == std::string::npos) return s.substr(1);
  return "\u2212" + s.substr(1);
}

AxisRange data_range(const PlotSpec& plot, bool x_axis) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const LineSeries& s : plot.series) {
    const auto& v = x_axis ? s.x : s.y;
    const auto [min, max] = std::minmax_element(v.begin(), v.end());
    lo = std::min(lo, *min);
    hi = std::max(hi, *max);
  }
  return {lo, hi};
}

void check_plot_figure(const PlotFigure& figure) {
  if (figure.plots.empty()) throw InputError("figure '" + figure.title + "': no plots to draw");
  for (const PlotSpec& plot : figure.plots) check_plot(plot);
}

AxisRange shared_x_range(const PlotFigure& figure) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  bool given = false;
  for (const PlotSpec& plot : figure.plots) {
    const AxisRange r = plot.x_range.value_or(data_range(plot, true));
    given = given || plot.x_range.has_value();
    lo = std::min(lo, r.min);
    hi = std::max(hi, r.max);
  }
  if (given && hi > lo) return {lo, hi};
  return nice_range(lo, hi);
}

AxisRange y_range_of(const PlotSpec& plot, int max_intervals) {
  if (plot.y_range) return *plot.y_range;
  const AxisRange data = data_range(plot, false);
  return nice_range(data.min, data.max, max_intervals);
}

std::vector<const LineSeries*> legend_entries(const PlotFigure& figure) {
  std::vector<const LineSeries*> entries;
  std::set<std::string> seen;
  for (const PlotSpec& plot : figure.plots)
    for (const LineSeries& s : plot.series)
      if (seen.insert(s.name).second) entries.push_back(&s);
  return entries;
}

AxisRange inset_x_range(const Plot& plot) {
  double lo = INFINITY, hi = -INFINITY;
  for (const PlotSeries& s : plot.series)
    for (double x : s.x)
      if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
  return hi > lo ? AxisRange{lo, hi} : AxisRange{0, 1};
}

AxisRange inset_y_range(const Plot& plot) {
  double lo = 0, hi = 0;
  for (const PlotSeries& s : plot.series)
    for (double y : s.y)
      if (std::isfinite(y)) lo = std::min(lo, y), hi = std::max(hi, y);
  return hi > lo ? nice_range(lo, hi, 4) : AxisRange{0, 1};
}

}  // namespace flapsim::scene
