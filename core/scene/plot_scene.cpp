#include "core/scene/plot_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include "core/common/errors.hpp"

namespace flapsim::scene {
namespace {

namespace style {
constexpr Colour text{0.15f, 0.15f, 0.15f, 1.0f};
constexpr Colour frame{0.25f, 0.25f, 0.25f, 1.0f};
constexpr Colour grid{0.86f, 0.86f, 0.86f, 1.0f};
constexpr Colour zero_line{0.55f, 0.55f, 0.55f, 1.0f};
constexpr Colour band{0.93f, 0.93f, 0.95f, 1.0f};
constexpr float frame_px = 1.0f, grid_px = 1.0f, zero_px = 1.0f, series_px = 2.0f;
// Dash patterns along a series, world units (the figure is 1 high): on, off.
constexpr double dash_on = 0.024, dash_off = 0.014;
constexpr double dot_on = 0.005, dot_off = 0.011;
// The figure's margins and gaps around the axes boxes, world units.
constexpr double left = 0.17, right = 0.05, legend_width = 0.5;
constexpr double top = 0.05, title_height = 0.06, header = 0.06, bottom = 0.14;
constexpr double legend_row = 0.065, legend_sample = 0.08;
constexpr double y_tick_pitch = 0.035;  // least room per y interval
}  // namespace style

Vec3 at(double x, double y) { return Vec3(x, y, 0.0); }

std::string where(const PlotSpec& plot) { return "plot '" + (plot.title.empty() ? plot.y_label : plot.title) + "'"; }

void check_series(const PlotSpec& plot) {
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

// Maps data (x, y) into the box.
struct Mapping {
  Rect box;
  AxisRange x, y;

  Vec3 operator()(double u, double v) const {
    return at(box.left + (u - x.min) / (x.max - x.min) * (box.right - box.left),
              box.bottom + (v - y.min) / (y.max - y.min) * (box.top - box.bottom));
  }
};

// Liang-Barsky: the part of a-b inside the box, if any.
bool clip(const Rect& box, Vec3& a, Vec3& b) {
  double t0 = 0, t1 = 1;
  const Vec3 d = b - a;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {a.x() - box.left, box.right - a.x(), a.y() - box.bottom, box.top - a.y()};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return false;
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
  }
  if (t0 >= t1) return false;  // outside, or touching the box at one point
  const Vec3 start = a + t0 * d;
  b = a + t1 * d;
  a = start;
  return true;
}

// Appends the polyline through `points` in `line_style`; the dash pattern runs on across its vertices.
void add_polyline(Scene& scene, const std::vector<Vec3>& points, const Colour& colour, LineStyle line_style,
                  float width_px) {
  if (line_style == LineStyle::Solid) {
    for (std::size_t k = 0; k + 1 < points.size(); ++k)
      scene.segments.push_back({points[k], points[k + 1], colour, width_px});
    return;
  }
  const double on = line_style == LineStyle::Dashed ? style::dash_on : style::dot_on;
  const double off = line_style == LineStyle::Dashed ? style::dash_off : style::dot_off;
  bool drawing = true;
  double left_in_phase = on;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const Vec3 a = points[k], d = points[k + 1] - points[k];
    const double length = d.norm();
    double s = 0;
    while (s < length) {
      const double step = std::min(left_in_phase, length - s);
      if (drawing) scene.segments.push_back({a + (s / length) * d, a + ((s + step) / length) * d, colour, width_px});
      s += step;
      left_in_phase -= step;
      if (left_in_phase <= 0) {
        drawing = !drawing;
        left_in_phase = drawing ? on : off;
      }
    }
  }
}

// The series' segments inside the box; a run of points leaving the box ends one polyline.
void add_series(Scene& scene, const LineSeries& s, const Mapping& map) {
  std::vector<Vec3> run;
  for (std::size_t k = 0; k + 1 < s.x.size(); ++k) {
    Vec3 a = map(s.x[k], s.y[k]), b = map(s.x[k + 1], s.y[k + 1]);
    const Vec3 a_in = a;
    if (!clip(map.box, a, b)) continue;
    if (run.empty() || a != run.back() || a != a_in) {
      add_polyline(scene, run, s.colour, s.style, style::series_px);
      run.assign({a});
    }
    run.push_back(b);
  }
  add_polyline(scene, run, s.colour, s.style, style::series_px);
}

void add_label(Scene& scene, const Vec3& anchor, const std::string& text, Vec2 offset_px, TextAlign align) {
  scene.labels.push_back({anchor, text, style::text, offset_px, align});
}

struct LegendItem {
  std::string name;
  Colour colour;
  LineStyle line_style;
};

std::vector<LegendItem> legend_items(const PlotFigure& figure) {
  std::vector<LegendItem> items;
  std::set<std::string> seen;
  for (const PlotSpec& plot : figure.plots)
    for (const LineSeries& s : plot.series)
      if (seen.insert(s.name).second) items.push_back({s.name, s.colour, s.style});
  return items;
}

void add_legend(Scene& scene, const std::vector<LegendItem>& items, double left, double top) {
  for (std::size_t k = 0; k < items.size(); ++k) {
    const double y = top - 0.5 * style::legend_row - k * style::legend_row;
    add_polyline(scene, {at(left, y), at(left + style::legend_sample, y)}, items[k].colour, items[k].line_style,
                 style::series_px);
    add_label(scene, at(left + style::legend_sample + 0.015, y), items[k].name, {0, 6}, TextAlign::Left);
  }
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
  const double step = nice_ticks(lo, hi, max_intervals).step;
  const double tolerance = 1e-9 * step;
  return {std::floor((lo + tolerance) / step) * step, std::ceil((hi - tolerance) / step) * step};
}

std::string tick_label(double value, int decimals) {
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  std::string s = text;
  if (s.find_first_not_of("-0.") == std::string::npos && s.front() == '-') s.erase(0, 1);
  return s;
}

AxisRange shared_x_range(const PlotFigure& figure) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  bool given = false;
  for (const PlotSpec& plot : figure.plots) {
    check_series(plot);
    const AxisRange r = plot.x_range.value_or(data_range(plot, true));
    given = given || plot.x_range.has_value();
    lo = std::min(lo, r.min);
    hi = std::max(hi, r.max);
  }
  if (given && hi > lo) return {lo, hi};
  return nice_range(lo, hi);
}

PlotLayout add_plot(Scene& scene, const PlotSpec& plot, const Rect& box, const AxisRange& x, bool x_tick_labels) {
  check_series(plot);
  PlotLayout layout{box, x, {}, {}, {}, {}};
  // A short box gets fewer y intervals, so its tick labels (about 0.035 of the figure high) do not touch.
  const int y_intervals = std::clamp(static_cast<int>((box.top - box.bottom) / style::y_tick_pitch), 2, 5);
  if (plot.y_range) {
    if (!(plot.y_range->max > plot.y_range->min)) throw InputError(where(plot) + ": y range must have min < max");
    layout.y = *plot.y_range;
  } else {
    const AxisRange data = data_range(plot, false);
    layout.y = nice_range(data.min, data.max, y_intervals);
  }
  layout.x_ticks = nice_ticks(x.min, x.max);
  layout.y_ticks = nice_ticks(layout.y.min, layout.y.max, y_intervals);
  const Mapping map{box, x, layout.y};

  for (const AxisRange& band : plot.x_bands) {
    const double a = std::clamp(band.min, x.min, x.max), b = std::clamp(band.max, x.min, x.max);
    if (b > a)
      add_quad(scene, map(a, layout.y.min), map(b, layout.y.min), map(b, layout.y.max), map(a, layout.y.max),
               style::band);
  }
  for (double v : layout.x_ticks.values) {
    scene.segments.push_back({map(v, layout.y.min), map(v, layout.y.max), style::grid, style::grid_px});
    if (x_tick_labels)
      add_label(scene, map(v, layout.y.min), tick_label(v, layout.x_ticks.decimals), {0, 17}, TextAlign::Centre);
  }
  for (double v : layout.y_ticks.values) {
    scene.segments.push_back({map(x.min, v), map(x.max, v), style::grid, style::grid_px});
    add_label(scene, map(x.min, v), tick_label(v, layout.y_ticks.decimals), {-5, 6}, TextAlign::Right);
  }
  if (layout.y.min < 0 && layout.y.max > 0)
    scene.segments.push_back({map(x.min, 0), map(x.max, 0), style::zero_line, style::zero_px});
  const Vec3 corners[4] = {at(box.left, box.bottom), at(box.right, box.bottom), at(box.right, box.top),
                           at(box.left, box.top)};
  for (int k = 0; k < 4; ++k)
    scene.segments.push_back({corners[k], corners[(k + 1) % 4], style::frame, style::frame_px});

  for (const LineSeries& s : plot.series) {
    const std::size_t begin = scene.segments.size();
    add_series(scene, s, map);
    layout.series_segments.emplace_back(begin, scene.segments.size());
  }
  if (!plot.y_label.empty()) add_label(scene, at(box.left, box.top), plot.y_label, {0, -4}, TextAlign::Left);
  if (!plot.title.empty())
    add_label(scene, at(0.5 * (box.left + box.right), box.top), plot.title, {0, -4}, TextAlign::Centre);
  return layout;
}

Scene plot_figure_scene(const PlotFigure& figure) {
  if (figure.plots.empty()) throw InputError("figure '" + figure.title + "': no plots to draw");
  const AxisRange x = shared_x_range(figure);
  const std::vector<LegendItem> legend = figure.legend ? legend_items(figure) : std::vector<LegendItem>{};

  Scene scene;
  const double top = 1.0 - style::top - (figure.title.empty() ? 0.0 : style::title_height);
  const double right = kFigureWidth - (legend.empty() ? style::right : style::legend_width);
  const std::size_t n = figure.plots.size();
  const double height = (top - style::bottom - n * style::header) / n;
  for (std::size_t k = 0; k < n; ++k) {
    const double box_top = top - style::header - k * (height + style::header);
    add_plot(scene, figure.plots[k], {style::left, box_top - height, right, box_top}, x, k + 1 == n);
  }
  const PlotSpec& last = figure.plots.back();
  if (!last.x_label.empty())
    add_label(scene, at(0.5 * (style::left + right), style::bottom), last.x_label, {0, 34}, TextAlign::Centre);
  if (!figure.title.empty()) add_label(scene, at(0.5 * kFigureWidth, 1.0), figure.title, {0, 17}, TextAlign::Centre);
  add_legend(scene, legend, right + 0.04, top - style::header);

  scene.camera.projection = Projection::Orthographic;
  scene.camera.target = at(0.5 * kFigureWidth, 0.5);
  scene.camera.eye = at(0.5 * kFigureWidth, 0.5) + Vec3(0, 0, 1);
  scene.camera.up = Vec3(0, 1, 0);
  scene.camera.visible_extent = Vec2(kFigureWidth, 1.0);
  return scene;
}

}  // namespace flapsim::scene
