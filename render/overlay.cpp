#include "render/overlay.hpp"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/scene/colour_contrast.hpp"
#include "core/scene/plot_figure.hpp"

namespace flapsim::render {
namespace {

constexpr ImGuiWindowFlags kFixedWindow = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                          ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoInputs |
                                          ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav;

ImU32 to_imgui(const scene::Colour& c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, c.a)); }
// The rim of a marker and the border of a fill sample, as the point shader draws it.
ImU32 rim(const scene::Colour& c) { return to_imgui({0.45f * c.r, 0.45f * c.g, 0.45f * c.b, c.a}); }

ImVec2 snapped(float x, float y) { return ImVec2(std::round(x), std::round(y)); }

void draw_marker(ImDrawList* list, ImVec2 c, float radius, scene::Marker marker, const scene::Colour& colour,
                 float rim_width) {
  const float inner = std::max(0.0f, radius - rim_width);
  auto shape = [&](float r, ImU32 col) {
    switch (marker) {
      case scene::Marker::Disc: list->AddCircleFilled(c, r, col, 24); break;
      case scene::Marker::Square: list->AddRectFilled(ImVec2(c.x - r, c.y - r), ImVec2(c.x + r, c.y + r), col); break;
      case scene::Marker::Diamond:
        list->AddQuadFilled(ImVec2(c.x, c.y - r), ImVec2(c.x + r, c.y), ImVec2(c.x, c.y + r), ImVec2(c.x - r, c.y), col);
        break;
    }
  };
  shape(radius, rim(colour));
  shape(inner, to_imgui(colour));
}

// A sample of how the entry's items are drawn, in a box two and a half text lines wide.
void legend_sample(const scene::LegendEntry& e, float scale) {
  ImDrawList* list = ImGui::GetWindowDrawList();
  const float h = ImGui::GetTextLineHeight();
  const ImVec2 box(2.5f * h, h);
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const ImVec2 centre(p.x + 0.5f * box.x, p.y + 0.5f * box.y);
  switch (e.kind) {
    case scene::LegendEntry::Kind::Fill:
      list->AddRectFilled(ImVec2(p.x + 1, p.y + 1), ImVec2(p.x + box.x - 1, p.y + box.y - 1), to_imgui(e.colour));
      list->AddRect(ImVec2(p.x + 1, p.y + 1), ImVec2(p.x + box.x - 1, p.y + box.y - 1), rim(e.colour), 0, 0, scale);
      break;
    case scene::LegendEntry::Kind::Line:
      list->AddLine(ImVec2(p.x + 1, centre.y), ImVec2(p.x + box.x - 1, centre.y), to_imgui(e.colour), e.size_px * scale);
      break;
    case scene::LegendEntry::Kind::Point:
      draw_marker(list, centre, 0.5f * e.size_px * scale, e.marker, e.colour, scale);
      break;
  }
  ImGui::Dummy(box);
}

// Three significant digits, negative numbers with the minus sign (U+2212), as the legend's texts.
std::string format_value(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", std::abs(v));
  return (v < 0 ? "\u2212" : "") + std::string(text);
}

ImageRect text_rect(ImVec2 at, const std::string& text) {
  const ImVec2 size = ImGui::CalcTextSize(text.c_str());
  return {at.x, at.y, at.x + size.x, at.y + size.y};
}

ImVec2 top_left(const ImageRect& r) { return ImVec2(static_cast<float>(r.left), static_cast<float>(r.top)); }

// The window being built (between Begin and End), as it is drawn.
ImageRect window_rect() {
  const ImVec2 at = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
  return {at.x, at.y, at.x + size.x, at.y + size.y};
}

// The colour ramp in a box of `size` at the cursor.
void colour_ramp(const scene::ColourBar& bar, ImVec2 size, float scale) {
  const ImVec2 p = ImGui::GetCursorScreenPos();
  ImDrawList* list = ImGui::GetWindowDrawList();
  const std::size_t n = bar.stops.size();
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const float x0 = p.x + size.x * k / (n - 1), x1 = p.x + size.x * (k + 1) / (n - 1);
    const ImU32 left = to_imgui(bar.stops[k]), right = to_imgui(bar.stops[k + 1]);
    list->AddRectFilledMultiColor(ImVec2(x0, p.y), ImVec2(x1, p.y + size.y), left, right, right, left);
  }
  list->AddRect(p, ImVec2(p.x + size.x, p.y + size.y), IM_COL32(60, 60, 60, 255), 0, 0, scale);
  ImGui::Dummy(size);
}

// In the panel: the bar's title, then its low end, the ramp (at most 160 px wide) and its high end on
// one line as wide as the panel.
void panel_colour_bar(const scene::ColourBar& bar, float scale) {
  ImGui::TextWrapped("%s", bar.title.c_str());
  const std::string lo = format_value(bar.min), hi = format_value(bar.max);
  const float spacing = ImGui::GetStyle().ItemSpacing.x;
  const float room = ImGui::GetContentRegionAvail().x - ImGui::CalcTextSize(lo.c_str()).x -
                     ImGui::CalcTextSize(hi.c_str()).x - 2 * spacing;
  ImGui::TextUnformatted(lo.c_str());
  ImGui::SameLine();
  colour_ramp(bar, ImVec2(std::max(std::min(160.0f * scale, room), 8.0f * scale), ImGui::GetTextLineHeight()), scale);
  ImGui::SameLine();
  ImGui::TextUnformatted(hi.c_str());
}

void section_break() {
  ImGui::Spacing();
  ImGui::Separator();
}

}  // namespace

// In the top-right corner; as wide as the part of the image right of the viewport when that is at least
// 100 px (at UI scale 1) wide, with the texts wrapped to it, else as wide as its contents. Values wrap in
// their column. The rows from `fit.rows_shown` on are left out; the first ImGui frame measures how many
// must be for the panel to fit the image's height (Overlay::draw).
void Overlay::panel_window(const scene::Panel& panel, const std::vector<const scene::ColourBar*>& bars,
                           bool plot_elsewhere, const PixelRect& viewport) {
  const float scale = ui_scale_;
  const ImGuiIO& io = ImGui::GetIO();
  const ImGuiStyle& style = ImGui::GetStyle();
  const float margin = 8.0f * scale;
  const float beside_viewport = io.DisplaySize.x - static_cast<float>(viewport.x + viewport.width);
  ImGuiWindowFlags flags = kFixedWindow;
  if (beside_viewport >= 100.0f * scale) {
    flags &= ~ImGuiWindowFlags_AlwaysAutoResize;
    // Height 0: fitted to the contents, as the previous frame measured them, unless something was left out.
    const bool shrunk = fit_.rows_shown < panel.rows.size() || !fit_.legend_shown;
    ImGui::SetNextWindowSize(ImVec2(beside_viewport - 2.0f * margin, shrunk ? fit_.height : 0.0f));
  }
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - margin, margin), ImGuiCond_Always, ImVec2(1, 0));
  ImGui::Begin("##panel", nullptr, flags);
  layout_.windows.push_back(window_rect());
  ImGui::TextWrapped("%s", panel.title.c_str());
  ImGui::Separator();
  float name_width = 0;
  for (const auto& row : panel.rows) name_width = std::max(name_width, ImGui::CalcTextSize(row.first.c_str()).x);
  fit_.row_heights.clear();
  // A value column narrower than this share of the panel would wrap word by word: each value then goes
  // under its name instead.
  constexpr float kMinValueShare = 0.4f;
  const float name_column = name_width + 2.0f * style.ItemSpacing.x;
  const float content_width = ImGui::GetContentRegionAvail().x;
  const bool stacked = content_width - name_column < kMinValueShare * content_width;
  const std::size_t shown = std::min(fit_.rows_shown, panel.rows.size());
  for (std::size_t k = 0; k < shown; ++k) {
    const float top = ImGui::GetCursorPosY();
    ImGui::TextUnformatted(panel.rows[k].first.c_str());
    const char* value = panel.rows[k].second.c_str();
    if (stacked) {
      ImGui::Indent();
      ImGui::TextWrapped("%s", value);
      ImGui::Unindent();
    } else {
      ImGui::SameLine(style.WindowPadding.x + name_column);
      // A value that fits if it may reach into the window's padding is left whole; a longer one wraps.
      if (ImGui::CalcTextSize(value).x <= ImGui::GetContentRegionAvail().x + style.WindowPadding.x) ImGui::TextUnformatted(value);
      else ImGui::TextWrapped("%s", value);
    }
    fit_.row_heights.push_back(ImGui::GetCursorPosY() - top);
  }
  if (!panel.legend.empty() && fit_.legend_shown) {
    const float top = ImGui::GetCursorPosY();
    section_break();
    for (const scene::LegendEntry& e : panel.legend) {
      legend_sample(e, scale);
      ImGui::SameLine();
      ImGui::TextWrapped("%s", e.text.c_str());
    }
    fit_.legend_height = ImGui::GetCursorPosY() - top;
  }
  for (const scene::ColourBar* bar : bars) {
    section_break();
    panel_colour_bar(*bar, scale);
  }
  if (panel.plot && !plot_elsewhere) {
    section_break();
    plot_box(*panel.plot, 90.0f * scale);
  }
  fit_.height = ImGui::GetCursorPosY() - style.ItemSpacing.y + style.WindowPadding.y;
  fit_.overflow = fit_.height - (io.DisplaySize.y - 2 * margin);
  ImGui::End();
}

void Overlay::PanelFit::shrink_to_fit() {
  while (overflow > 0 && !row_heights.empty()) {
    overflow -= row_heights.back(), height -= row_heights.back();
    row_heights.pop_back();
  }
  rows_shown = row_heights.size();
  if (overflow > 0 && legend_height > 0) overflow -= legend_height, height -= legend_height, legend_shown = false;
}

// The plot's title with the series' names in their colours right of it (on a line of their own when they
// do not fit beside it), then the data box, `box_height` high (default: down to the window's bottom less
// a line for the x range): the series as polylines over inset_x_range x inset_y_range, a light zero line,
// the cursor as a vertical line; left of the box the y range's ends (and 0) level with their ticks, under
// it the x range's ends. No text is inside the box, so none sits on a curve.
void Overlay::plot_box(const scene::Plot& plot, std::optional<float> box_height) {
  const float scale = ui_scale_;
  const float line = ImGui::GetTextLineHeight(), gap = 4.0f * scale, tick = 3.0f * scale;
  const ImU32 number = IM_COL32(70, 70, 70, 255);
  ImDrawList* list = ImGui::GetWindowDrawList();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float width = ImGui::GetContentRegionAvail().x;
  auto add_text = [&](ImVec2 at, ImU32 colour, const std::string& text) {
    at = snapped(at.x, at.y);
    list->AddText(at, colour, text.c_str());
    layout_.plot_texts.push_back(text_rect(at, text));
  };

  // The title row: the names right-aligned, each after a short sample of its line.
  const float sample = 1.5f * line;
  float names_width = 0;
  for (const scene::PlotSeries& s : plot.series) names_width += sample + gap + ImGui::CalcTextSize(s.name.c_str()).x + gap;
  const float title_width = ImGui::CalcTextSize(plot.title.c_str()).x;
  const bool own_line = title_width + 2 * gap + names_width > width;
  add_text(origin, IM_COL32(20, 20, 20, 255), plot.title);
  float x = origin.x + width - names_width + gap;
  const float names_y = origin.y + (own_line ? line : 0.0f);
  for (const scene::PlotSeries& s : plot.series) {
    list->AddLine(ImVec2(x, names_y + 0.5f * line), ImVec2(x + sample, names_y + 0.5f * line), to_imgui(s.colour), 1.5f * scale);
    layout_.plot_texts.push_back({x, names_y, x + sample, names_y + line});
    add_text(ImVec2(x + sample + gap, names_y), to_imgui(s.colour), s.name);
    x += sample + gap + ImGui::CalcTextSize(s.name.c_str()).x + gap;
  }
  const float header = (own_line ? 2.0f : 1.0f) * line + 0.5f * line;  // half a line for the top tick's label

  const scene::AxisRange xr = scene::inset_x_range(plot), yr = scene::inset_y_range(plot);
  std::vector<double> y_marks = {yr.max, yr.min};
  if (yr.min < 0 && yr.max > 0) y_marks.push_back(0.0);
  float gutter = 0;
  for (double v : y_marks) gutter = std::max(gutter, ImGui::CalcTextSize(format_value(v).c_str()).x);
  gutter += tick + gap;
  const float top = origin.y + header;
  const float height = std::max(box_height.value_or(ImGui::GetContentRegionAvail().y - header - line - 0.25f * line), line);
  const ImVec2 lo(origin.x + gutter, top), hi(origin.x + width, top + height);
  auto at = [&](double px, double py) {
    return ImVec2(lo.x + static_cast<float>((px - xr.min) / (xr.max - xr.min)) * (hi.x - lo.x),
                  lo.y + static_cast<float>((yr.max - py) / (yr.max - yr.min)) * (hi.y - lo.y));
  };
  layout_.plot_box = ImageRect{lo.x, lo.y, hi.x, hi.y};

  list->AddRectFilled(lo, hi, IM_COL32(255, 255, 255, 255));
  if (yr.min < 0 && yr.max > 0) list->AddLine(at(xr.min, 0), at(xr.max, 0), IM_COL32(200, 200, 200, 255), scale);
  const float curve_width = 1.5f * scale;
  // Clipped to the box widened by half a line, so a curve at the range's end is drawn whole.
  list->PushClipRect(ImVec2(lo.x - curve_width, lo.y - curve_width), ImVec2(hi.x + curve_width, hi.y + curve_width), true);
  std::vector<ImVec2> points;
  for (const scene::PlotSeries& s : plot.series) {
    points.clear();
    for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) points.push_back(at(s.x[k], s.y[k]));
    list->AddPolyline(points.data(), static_cast<int>(points.size()), to_imgui(s.colour), 0, curve_width);
  }
  if (plot.cursor_x) list->AddLine(at(*plot.cursor_x, yr.min), at(*plot.cursor_x, yr.max), IM_COL32(30, 30, 30, 255), scale);
  list->PopClipRect();
  list->AddRect(lo, hi, IM_COL32(60, 60, 60, 255), 0, 0, scale);

  for (double v : y_marks) {
    const float y = at(xr.min, v).y;
    list->AddLine(ImVec2(lo.x - tick, y), ImVec2(lo.x, y), IM_COL32(60, 60, 60, 255), scale);
    const std::string text = format_value(v);
    add_text(ImVec2(lo.x - tick - gap - ImGui::CalcTextSize(text.c_str()).x, y - 0.5f * line), number, text);
  }
  const std::string x_lo = format_value(xr.min), x_hi = format_value(xr.max);
  const float x_labels = hi.y + 0.25f * line;
  add_text(ImVec2(lo.x, x_labels), number, x_lo);
  add_text(ImVec2(hi.x - ImGui::CalcTextSize(x_hi.c_str()).x, x_labels), number, x_hi);
  ImGui::Dummy(ImVec2(width, header + height + 1.25f * line));
}

// The plot in its own window filling `area` (fractions of the image) inside a margin.
void Overlay::plot_window(const scene::Plot& plot, const scene::Viewport& area) {
  const float scale = ui_scale_;
  const ImGuiIO& io = ImGui::GetIO();
  const float margin = 8.0f * scale;
  const ImVec2 lo(static_cast<float>(area.left) * io.DisplaySize.x + margin, static_cast<float>(area.top) * io.DisplaySize.y + margin);
  const ImVec2 hi(static_cast<float>(area.right) * io.DisplaySize.x - margin, static_cast<float>(area.bottom) * io.DisplaySize.y - margin);
  ImGui::SetNextWindowPos(lo, ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(hi.x - lo.x, hi.y - lo.y), ImGuiCond_Always);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(6.0f * scale, 4.0f * scale));
  ImGui::Begin("##plot", nullptr, kFixedWindow & ~ImGuiWindowFlags_AlwaysAutoResize);
  layout_.windows.push_back(window_rect());
  plot_box(plot, std::nullopt);
  ImGui::End();
  ImGui::PopStyleVar();
}

namespace {

// The bars one above the other, each its title, its ramp and its ends. Returns the window's rectangle.
ImageRect colour_bar_window(const std::vector<const scene::ColourBar*>& bars, float scale) {
  const ImGuiIO& io = ImGui::GetIO();
  const float margin = 8.0f * scale;
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - margin, io.DisplaySize.y - margin), ImGuiCond_Always,
                          ImVec2(1, 1));
  ImGui::Begin("##colour_bar", nullptr, kFixedWindow);
  const ImageRect rect = window_rect();
  for (const scene::ColourBar* bar : bars) {
    if (bar != bars.front()) ImGui::Spacing();
    ImGui::TextUnformatted(bar->title.c_str());
    colour_ramp(*bar, ImVec2(160.0f * scale, 12.0f * scale), scale);
    const std::string lo = format_value(bar->min), hi = format_value(bar->max);
    ImGui::TextUnformatted(lo.c_str());
    ImGui::SameLine(ImGui::GetStyle().WindowPadding.x + 160.0f * scale - ImGui::CalcTextSize(hi.c_str()).x);
    ImGui::TextUnformatted(hi.c_str());
  }
  ImGui::End();
  return rect;
}

std::string time_text(double t) {
  char text[48];
  std::snprintf(text, sizeof text, "t = %.4f s", t);
  return text;
}

}  // namespace

Overlay::Overlay(float ui_scale) : ui_scale_(ui_scale) {
  IMGUI_CHECKVERSION();
  context_ = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  try {
    fonts_ = add_ui_fonts(*io.Fonts, 12.0f * ui_scale);
  } catch (const FontUnavailable&) {
    ImGui::DestroyContext(context_);
    throw;
  }
  ImGui::StyleColorsLight();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0;
  style.WindowBorderSize = 1;
  style.Colors[ImGuiCol_WindowBg].w = 0.92f;
  style.ScaleAllSizes(ui_scale);
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    ImGui::DestroyContext(context_);
    throw std::runtime_error("Dear ImGui's OpenGL 3 backend did not initialise");
  }
}

Overlay::~Overlay() {
  ImGui::SetCurrentContext(context_);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(context_);
}

void Overlay::draw(const scene::Scene& scene, const ViewTransform& view, int width, int height) {
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DeltaTime = 1.0f / 60.0f;
  // An auto-sized window measures its contents in one frame and is drawn at that size in the next; the
  // panel leaves out in the second what did not fit in the first. The labels go in the second, clear of
  // the windows as drawn.
  fit_ = {};
  for (int frame = 0; frame < 2; ++frame) {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    layout_ = {};
    build_windows(scene, view);
    if (frame == 1) {
      layout_.labels = place_labels(scene, view, layout_.windows);
      draw_labels(scene, layout_.labels);
    }
    ImGui::Render();
    if (frame == 0) fit_.shrink_to_fit();
  }
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

// Each label's box near its anchor, then the time's in a corner of the view, clear of the drawing, the
// windows and each other where there is room.
std::vector<ImageRect> Overlay::place_labels(const scene::Scene& scene, const ViewTransform& view,
                                             const std::vector<ImageRect>& windows) {
  std::vector<std::vector<ImageRect>> places;
  const double gap = 3.0 * ui_scale_;
  for (const scene::Label& label : scene.labels) {
    const ImVec2 size = ImGui::CalcTextSize(label.text.c_str());
    places.push_back(
        places_around(view.to_image(label.anchor), Vec2(size.x, size.y), double{ui_scale_} * label.offset_px, gap));
  }
  if (scene.time) {
    ImGui::PushFont(fonts_.mono);
    const ImVec2 size = ImGui::CalcTextSize(time_text(*scene.time).c_str());
    ImGui::PopFont();
    places.push_back(corners_of(to_rect(view.viewport), Vec2(size.x, size.y), 8.0 * ui_scale_));
  }
  if (places.empty()) return {};
  std::vector<ImageRect> obstacles;
  for (const ImageRect& w : windows) obstacles.push_back(w.grown(1.0));  // the half pixel a box is snapped by
  std::vector<ImageRect> boxes =
      place_boxes(places, SceneFootprint(scene, view, ui_scale_), to_rect(view.viewport), obstacles);
  for (ImageRect& b : boxes) {  // on whole pixels, as the text is drawn crisp there
    const double dx = std::round(b.left) - b.left, dy = std::round(b.top) - b.top;
    b = {b.left + dx, b.top + dy, b.right + dx, b.bottom + dy};
  }
  return boxes;
}

// Under the windows (ImGui's background list), each in its colour made readable on the scene's background.
void Overlay::draw_labels(const scene::Scene& scene, const std::vector<ImageRect>& boxes) {
  // The enhanced contrast (7:1) for the colour, so that the anti-aliased strokes of a 12 px text, which
  // never quite reach its colour, still read at 4.5:1.
  auto readable = [&](const scene::Colour& c) {
    return to_imgui(scene::readable_on(c, scene.background, scene::kEnhancedTextContrast));
  };
  constexpr scene::Colour kTimeColour{30 / 255.0f, 30 / 255.0f, 30 / 255.0f, 1.0f};
  ImDrawList* list = ImGui::GetBackgroundDrawList();
  for (std::size_t k = 0; k < scene.labels.size(); ++k)
    list->AddText(top_left(boxes[k]), readable(scene.labels[k].colour), scene.labels[k].text.c_str());
  if (scene.time)
    list->AddText(fonts_.mono, fonts_.mono->FontSize, top_left(boxes.back()), readable(kTimeColour),
                  time_text(*scene.time).c_str());
}

void Overlay::build_windows(const scene::Scene& scene, const ViewTransform& view) {
  std::vector<const scene::ColourBar*> bars;
  for (const scene::ColourBar& b : scene.colour_bars)
    if (b.stops.size() >= 2) bars.push_back(&b);
  if (scene.panel) {
    panel_window(*scene.panel, bars, scene.plot_area.has_value(), view.viewport);
    if (scene.panel->plot && scene.plot_area) plot_window(*scene.panel->plot, *scene.plot_area);
  } else if (!bars.empty()) {
    layout_.windows.push_back(colour_bar_window(bars, ui_scale_));
  }
}

}  // namespace flapsim::render
