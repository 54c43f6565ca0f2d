#include "render/plot/plot_layout.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>

#include "core/common/errors.hpp"
#include "render/plot/plot_font.hpp"
#include "render/plot/plot_style.hpp"

namespace flapsim::plot {
namespace {

using scene::AxisRange;
using scene::LineSeries;
using scene::PlotFigure;
using scene::PlotSpec;

enum class Align { Left, Centre, Right };

// Text measured in the plot font on a scratch context (unhinted, so the same on every surface).
class TextMeasure {
 public:
  TextMeasure() : surface_(cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1)), cr_(cairo_create(surface_)) {}
  ~TextMeasure() {
    cairo_destroy(cr_);
    cairo_surface_destroy(surface_);
  }
  TextMeasure(const TextMeasure&) = delete;
  TextMeasure& operator=(const TextMeasure&) = delete;

  cairo_text_extents_t extents(const std::string& text, double size) {
    set_font(cr_, size);
    cairo_text_extents_t e;
    cairo_text_extents(cr_, text.c_str(), &e);
    return e;
  }
  double width(const std::string& text, double size) { return extents(text, size).width; }
  // Ascent plus descent: the height of a line of text.
  double line_height(double size) {
    set_font(cr_, size);
    cairo_font_extents_t f;
    cairo_font_extents(cr_, &f);
    return f.ascent + f.descent;
  }
  double descent(double size) {
    set_font(cr_, size);
    cairo_font_extents_t f;
    cairo_font_extents(cr_, &f);
    return f.descent;
  }
  // The height of a digit: tick labels and legend texts are centred on it.
  double digit_height(double size) { return extents("0", size).height; }
  // `size`, or less if the text would be wider than `max_width`.
  double fitted(const std::string& text, double size, double max_width) {
    const double w = width(text, size);
    return w > max_width && w > 0 ? size * max_width / w : size;
  }
  // The text with its ink's left edge, centre or right edge at x and its baseline at y.
  TextItem place(const std::string& text, double size, double x, double y, Align align) {
    const cairo_text_extents_t e = extents(text, size);
    const double ink_left = align == Align::Left ? x : align == Align::Centre ? x - 0.5 * e.width : x - e.width;
    const double origin = ink_left - e.x_bearing;
    return {text, size, origin, y, {ink_left, y + e.y_bearing, ink_left + e.width, y + e.y_bearing + e.height}};
  }

 private:
  cairo_surface_t* surface_;
  cairo_t* cr_;
};

// The legend's size before it is placed: right of the plots in one column, or above them in rows.
struct LegendPlan {
  std::vector<const LineSeries*> series;
  bool right = true;
  double width = 0, height = 0;
  std::vector<std::vector<std::size_t>> rows;  // entries of each row (above: in rows; right: one a row)
};

double entry_width(TextMeasure& m, const LineSeries& s, double scale) {
  return (style::legend_sample + style::legend_text_gap) * scale + m.width(s.name, style::legend_size * scale);
}

LegendPlan plan_legend(TextMeasure& m, const PlotFigure& figure, double width, double plots_height, double scale) {
  LegendPlan plan;
  if (figure.legend) plan.series = scene::legend_entries(figure);
  if (plan.series.empty()) return plan;
  const double inner = style::legend_inner * scale, row = style::legend_row * scale;
  double widest = 0;
  for (const LineSeries* s : plan.series) widest = std::max(widest, entry_width(m, *s, scale));
  plan.width = widest + 2 * inner;
  plan.height = plan.series.size() * row + 2 * inner;
  const double usable = width - 2 * style::pad * scale;
  plan.right = plan.width + style::legend_gap * scale <= style::legend_max_width_fraction * usable &&
               plan.height <= plots_height;
  if (plan.right) {
    for (std::size_t k = 0; k < plan.series.size(); ++k) plan.rows.push_back({k});
    return plan;
  }
  // Above: entries flow into rows as wide as the canvas allows.
  const double gap = style::legend_entry_gap * scale, room = usable - 2 * inner;
  double line = 0;
  plan.width = 0;
  for (std::size_t k = 0; k < plan.series.size(); ++k) {
    const double w = std::min(entry_width(m, *plan.series[k], scale), room);
    if (plan.rows.empty() || line + gap + w > room) {
      plan.rows.push_back({});
      line = -gap;
    }
    plan.rows.back().push_back(k);
    line += gap + w;
    plan.width = std::max(plan.width, line + 2 * inner);
  }
  plan.height = plan.rows.size() * row + 2 * inner;
  return plan;
}

// Lays out the legend's frame with its top-left corner at (left, top), its samples and texts.
LegendLayout place_legend(TextMeasure& m, const LegendPlan& plan, double left, double top, double scale,
                          std::vector<TextItem>& texts) {
  LegendLayout legend{{left, top, left + plan.width, top + plan.height}, {}};
  const double inner = style::legend_inner * scale, row = style::legend_row * scale;
  const double size = style::legend_size * scale, digit = m.digit_height(size);
  const double sample = style::legend_sample * scale, gap = style::legend_entry_gap * scale;
  for (std::size_t r = 0; r < plan.rows.size(); ++r) {
    const double y = top + inner + (r + 0.5) * row;
    double x = left + inner;
    for (std::size_t k : plan.rows[r]) {
      const LineSeries& s = *plan.series[k];
      legend.entries.push_back({&s, x, x + sample, y});
      const double text_x = x + sample + style::legend_text_gap * scale;
      const double text_size = m.fitted(s.name, size, legend.box.right - inner - text_x);
      texts.push_back(m.place(s.name, text_size, text_x, y + 0.5 * digit, Align::Left));
      x = texts.back().box.right + gap;
    }
  }
  return legend;
}

// The x ticks: at most 5 intervals, fewer while their labels would come closer than x_label_spacing.
scene::Ticks x_ticks_for(TextMeasure& m, const AxisRange& x, double box_width, double scale) {
  for (int intervals = 5;; --intervals) {
    scene::Ticks ticks = scene::nice_ticks(x.min, x.max, intervals);
    double widest = 0;
    for (double v : ticks.values)
      widest = std::max(widest, m.width(scene::tick_label(v, ticks.decimals), style::tick_size * scale));
    const double pitch = ticks.step / (x.max - x.min) * box_width;
    if (intervals == 1 || widest + style::x_label_spacing * scale <= pitch) return ticks;
  }
}

// The header above a box: the plot's title line (if any) over its y label line (if any).
double header_height(TextMeasure& m, const PlotSpec& plot, double scale) {
  const int lines = (plot.title.empty() ? 0 : 1) + (plot.y_label.empty() ? 0 : 1);
  return lines * m.line_height(style::label_size * scale) + style::header_gap * scale;
}

}  // namespace

FigureLayout layout_figure(const PlotFigure& figure, double width, double height) {
  scene::check_plot_figure(figure);
  if (!(width >= 1 && height >= 1)) throw InputError("plot canvas: expected a width and height of at least 1");
  TextMeasure m;
  FigureLayout layout;
  layout.width = width;
  layout.height = height;
  const double u = layout.scale = std::min(width / 640.0, height / 360.0);
  const double pad = style::pad * u, tick = style::tick_size * u, label = style::label_size * u;
  const double major = style::major_tick * u, tick_gap = style::tick_gap * u, digit = m.digit_height(tick);

  // Top down to the plots: the title, then the legend when it goes above.
  double top = pad;
  if (!figure.title.empty()) {
    const double size = m.fitted(figure.title, style::title_size * u, width - 2 * pad);
    const double baseline = top + m.line_height(size) - m.descent(size);
    layout.texts.push_back(m.place(figure.title, size, 0.5 * width, baseline, Align::Centre));
    top += m.line_height(size) + style::title_gap * u;
  }
  // Bottom up to the plots: the x label, then the bottom plot's tick labels under its ticks.
  const std::string& x_label = figure.plots.back().x_label;
  double bottom = height - pad;
  const double x_label_baseline = bottom - m.descent(label);
  if (!x_label.empty()) bottom -= m.line_height(label) + style::label_gap * u;
  bottom -= major + tick_gap + digit;

  const LegendPlan legend = plan_legend(m, figure, width, bottom - top, u);
  const double legend_top = top;
  if (!legend.right) top += legend.height + style::legend_gap * u;

  // The boxes' heights: what the headers and the gaps between plots leave, shared equally.
  const std::size_t n = figure.plots.size();
  double headers = 0;
  for (const PlotSpec& plot : figure.plots) headers += header_height(m, plot, u);
  const double between = major + style::plot_gap * u;
  const double box_height = (bottom - top - headers - (n - 1) * between) / n;
  if (box_height < 2 * tick)
    throw InputError("figure '" + figure.title + "': " + std::to_string(n) + " stacked plots do not fit " +
                     std::to_string(std::lround(width)) + " x " + std::to_string(std::lround(height)));

  // Each plot's y range and ticks, as many intervals (2 to 8) as their labels have room for; the left
  // margin fits the widest y tick label.
  const int y_intervals = std::clamp(static_cast<int>(box_height / (style::y_tick_pitch * tick)), 2, 8);
  const AxisRange x = scene::shared_x_range(figure);
  double y_labels_width = 0;
  for (const PlotSpec& plot : figure.plots) {
    AxesLayout axes;
    axes.plot = &plot;
    axes.x = x;
    axes.y = scene::y_range_of(plot, y_intervals);
    axes.y_ticks = scene::nice_ticks(axes.y.min, axes.y.max, y_intervals);
    axes.y_minor = scene::minor_ticks(axes.y_ticks, axes.y.min, axes.y.max);
    for (double v : axes.y_ticks.values)
      y_labels_width = std::max(y_labels_width, m.width(scene::tick_label(v, axes.y_ticks.decimals), tick));
    layout.axes.push_back(std::move(axes));
  }
  // Half of an x tick label may stand out on either side of the box.
  double x_label_half = 0;
  const scene::Ticks most_x_ticks = scene::nice_ticks(x.min, x.max);
  for (double v : most_x_ticks.values)
    x_label_half = std::max(x_label_half, 0.5 * m.width(scene::tick_label(v, most_x_ticks.decimals), tick));
  const double left = pad + std::max(y_labels_width + major + tick_gap, x_label_half);
  const bool legend_right = legend.right && !legend.series.empty();
  const double right = width - pad - (legend_right ? legend.width + style::legend_gap * u : x_label_half);
  if (right - left < 2 * tick) throw InputError("figure '" + figure.title + "': no room for the plots' width");
  const scene::Ticks x_ticks = x_ticks_for(m, x, right - left, u);
  const std::vector<double> x_minor = scene::minor_ticks(x_ticks, x.min, x.max);

  double y = top;
  for (std::size_t k = 0; k < n; ++k) {
    AxesLayout& axes = layout.axes[k];
    const PlotSpec& plot = *axes.plot;
    const double header_top = y;
    y += header_height(m, plot, u);
    axes.box = {left, y, right, y + box_height};
    axes.x_ticks = x_ticks;
    axes.x_minor = x_minor;
    y = axes.box.bottom + between;

    const double line = m.line_height(label), descent = m.descent(label);
    double baseline = header_top + line - descent;
    if (!plot.title.empty()) {
      const double size = m.fitted(plot.title, label, right - left);
      layout.texts.push_back(m.place(plot.title, size, 0.5 * (left + right), baseline, Align::Centre));
      baseline += line;
    }
    if (!plot.y_label.empty()) {
      const double size = m.fitted(plot.y_label, label, right - left);
      layout.texts.push_back(m.place(plot.y_label, size, left, baseline, Align::Left));
    }
    for (double v : axes.y_ticks.values)
      layout.texts.push_back(m.place(scene::tick_label(v, axes.y_ticks.decimals), tick, left - major - tick_gap,
                                     axes.to_y(v) + 0.5 * digit, Align::Right));
  }
  const AxesLayout& last = layout.axes.back();
  for (double v : x_ticks.values)
    layout.texts.push_back(m.place(scene::tick_label(v, x_ticks.decimals), tick, last.to_x(v),
                                   last.box.bottom + major + tick_gap + digit, Align::Centre));
  if (!x_label.empty()) {
    const double centre = 0.5 * (left + right);
    const double size = m.fitted(x_label, label, 2 * std::min(centre - pad, width - pad - centre));
    layout.texts.push_back(m.place(x_label, size, centre, x_label_baseline, Align::Centre));
  }

  if (!legend.series.empty()) {
    const double centred = std::clamp(0.5 * (left + right - legend.width), pad, width - pad - legend.width);
    const double legend_left = legend.right ? right + style::legend_gap * u : centred;
    layout.legend = place_legend(m, legend, legend_left, legend.right ? layout.axes.front().box.top : legend_top, u,
                                 layout.texts);
  }
  return layout;
}

}  // namespace flapsim::plot
