#include "render/plot/plot_painter.hpp"

#include <algorithm>
#include <cmath>

#include "render/plot/plot_font.hpp"
#include "render/plot/plot_style.hpp"

namespace flapsim::plot {
namespace {

using scene::Colour;

void set_colour(cairo_t* cr, const Colour& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

// Axis-parallel lines of `width`, on a pixel grid snapped to whole pixels (at least one wide, centred on
// a pixel for an odd width, on a pixel edge for an even one).
class Rule {
 public:
  Rule(cairo_t* cr, double width, bool pixel_grid)
      : cr_(cr), pixel_grid_(pixel_grid), width_(pixel_grid ? std::max(1.0, std::round(width)) : width) {}

  double at(double v) const {
    if (!pixel_grid_) return v;
    return static_cast<long>(width_) % 2 ? std::floor(v) + 0.5 : std::round(v);
  }
  void horizontal(double x0, double x1, double y) const { line(x0, at(y), x1, at(y)); }
  void vertical(double x, double y0, double y1) const { line(at(x), y0, at(x), y1); }
  void rectangle(const Box& b) const {
    cairo_rectangle(cr_, at(b.left), at(b.top), at(b.right) - at(b.left), at(b.bottom) - at(b.top));
    stroke();
  }

 private:
  void line(double x0, double y0, double x1, double y1) const {
    cairo_move_to(cr_, x0, y0);
    cairo_line_to(cr_, x1, y1);
    stroke();
  }
  void stroke() const {
    cairo_set_line_width(cr_, width_);
    cairo_set_line_cap(cr_, CAIRO_LINE_CAP_BUTT);
    cairo_stroke(cr_);
  }

  cairo_t* cr_;
  bool pixel_grid_;
  double width_;
};

// The series' line style: width, dashes, caps and joins.
void set_line_style(cairo_t* cr, const scene::LineSeries& s, double scale) {
  set_colour(cr, s.colour);
  cairo_set_line_width(cr, s.width * scale);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  switch (s.style) {
    case scene::LineStyle::Solid:
      cairo_set_dash(cr, nullptr, 0, 0);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
      break;
    case scene::LineStyle::Dashed: {
      const double dashes[2] = {style::dash_on * scale, style::dash_off * scale};
      cairo_set_dash(cr, dashes, 2, 0);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
      break;
    }
    case scene::LineStyle::Dotted: {
      const double dashes[2] = {0, style::dot_pitch * scale};
      cairo_set_dash(cr, dashes, 2, 0);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
      break;
    }
  }
}

void paint_bands(cairo_t* cr, const AxesLayout& axes) {
  set_colour(cr, style::band);
  for (const scene::AxisRange& band : axes.plot->x_bands) {
    const double a = std::clamp(band.min, axes.x.min, axes.x.max), b = std::clamp(band.max, axes.x.min, axes.x.max);
    if (b > a) cairo_rectangle(cr, axes.to_x(a), axes.box.top, axes.to_x(b) - axes.to_x(a), axes.box.height());
  }
  cairo_fill(cr);
}

void paint_grid(cairo_t* cr, const AxesLayout& axes, double scale, bool pixel_grid) {
  set_colour(cr, style::grid);
  const Rule grid(cr, style::grid_width * scale, pixel_grid);
  for (double v : axes.x_ticks.values) grid.vertical(axes.to_x(v), axes.box.top, axes.box.bottom);
  for (double v : axes.y_ticks.values) grid.horizontal(axes.box.left, axes.box.right, axes.to_y(v));
  if (axes.y.min < 0 && axes.y.max > 0) {
    set_colour(cr, style::zero_line);
    Rule(cr, style::zero_width * scale, pixel_grid).horizontal(axes.box.left, axes.box.right, axes.to_y(0));
  }
}

// Each series clipped to its box, widened by half its line so a curve along an edge shows whole.
void paint_curves(cairo_t* cr, const AxesLayout& axes, double scale) {
  for (const scene::LineSeries& s : axes.plot->series) {
    cairo_save(cr);
    const Box clip = axes.box.grown(0.5 * s.width * scale);
    cairo_rectangle(cr, clip.left, clip.top, clip.width(), clip.height());
    cairo_clip(cr);
    cairo_move_to(cr, axes.to_x(s.x[0]), axes.to_y(s.y[0]));
    for (std::size_t k = 1; k < s.x.size(); ++k) cairo_line_to(cr, axes.to_x(s.x[k]), axes.to_y(s.y[k]));
    set_line_style(cr, s, scale);
    cairo_stroke(cr);
    cairo_restore(cr);
  }
}

// The frame, and the ticks outwards from its left and bottom edges.
void paint_axes(cairo_t* cr, const AxesLayout& axes, double scale, bool pixel_grid) {
  set_colour(cr, style::frame);
  Rule(cr, style::frame_width * scale, pixel_grid).rectangle(axes.box);
  const Rule tick(cr, style::tick_width * scale, pixel_grid);
  const Box& b = axes.box;
  const double major = style::major_tick * scale, minor = style::minor_tick * scale;
  for (double v : axes.y_ticks.values) tick.horizontal(b.left - major, b.left, axes.to_y(v));
  for (double v : axes.y_minor) tick.horizontal(b.left - minor, b.left, axes.to_y(v));
  for (double v : axes.x_ticks.values) tick.vertical(axes.to_x(v), b.bottom, b.bottom + major);
  for (double v : axes.x_minor) tick.vertical(axes.to_x(v), b.bottom, b.bottom + minor);
}

void paint_legend(cairo_t* cr, const LegendLayout& legend, double scale, bool pixel_grid) {
  set_colour(cr, style::legend_frame);
  Rule(cr, style::legend_frame_width * scale, pixel_grid).rectangle(legend.box);
  for (const LegendEntry& e : legend.entries) {
    cairo_move_to(cr, e.x0, e.y);
    cairo_line_to(cr, e.x1, e.y);
    set_line_style(cr, *e.series, scale);
    cairo_stroke(cr);
  }
  cairo_set_dash(cr, nullptr, 0, 0);
}

void paint_text(cairo_t* cr, const std::vector<TextItem>& texts) {
  set_colour(cr, style::text);
  for (const TextItem& t : texts) {
    set_font(cr, t.size);
    cairo_move_to(cr, t.x, t.y);
    cairo_show_text(cr, t.text.c_str());
  }
}

}  // namespace

void paint_figure(cairo_t* cr, const FigureLayout& layout, unsigned layers, bool pixel_grid) {
  const double scale = layout.scale;
  if (layers & kBackground) {
    set_colour(cr, style::background);
    cairo_paint(cr);
  }
  for (const AxesLayout& axes : layout.axes) {
    if (layers & kBands) paint_bands(cr, axes);
    if (layers & kGrid) paint_grid(cr, axes, scale, pixel_grid);
  }
  for (const AxesLayout& axes : layout.axes) {
    if (layers & kCurves) paint_curves(cr, axes, scale);
    if (layers & kAxes) paint_axes(cr, axes, scale, pixel_grid);
  }
  if ((layers & kLegend) && layout.legend) paint_legend(cr, *layout.legend, scale, pixel_grid);
  if (layers & kText) paint_text(cr, layout.texts);
}

}  // namespace flapsim::plot
