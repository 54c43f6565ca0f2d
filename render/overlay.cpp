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

std::string format_value(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

// Text at `at` (its top left) on a light backing, so that it reads over the curves.
void boxed_text(ImDrawList* list, ImVec2 at, ImU32 colour, const std::string& text) {
  const ImVec2 size = ImGui::CalcTextSize(text.c_str());
  list->AddRectFilled(at, ImVec2(at.x + size.x, at.y + size.y), IM_COL32(255, 255, 255, 210));
  list->AddText(at, colour, text.c_str());
}

// The plot's title, then a framed box `box_height` high (default: down to the window's bottom) as wide
// as the window with the series as polylines over the data's range (y including 0, a light zero line),
// the cursor as a vertical line, and inside it the ranges' ends as numbers (y top-left and bottom-left,
// x bottom-right) and the series' names in their colours (top right).
void plot_box(const scene::Plot& plot, std::optional<float> box_height, float scale) {
  ImGui::TextWrapped("%s", plot.title.c_str());
  const float height = std::max(box_height.value_or(ImGui::GetContentRegionAvail().y), ImGui::GetTextLineHeight());
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = 0, y_hi = 0;
  for (const scene::PlotSeries& s : plot.series) {
    for (double x : s.x) x_lo = std::min(x_lo, x), x_hi = std::max(x_hi, x);
    for (double y : s.y) y_lo = std::min(y_lo, y), y_hi = std::max(y_hi, y);
  }
  if (!(x_lo < x_hi)) x_lo = 0, x_hi = 1;
  if (!(y_lo < y_hi)) y_hi = y_lo + 1;
  const ImVec2 size(ImGui::GetContentRegionAvail().x, height);
  const ImVec2 p = ImGui::GetCursorScreenPos();
  auto at = [&](double x, double y) {
    return ImVec2(p.x + static_cast<float>((x - x_lo) / (x_hi - x_lo)) * size.x,
                  p.y + static_cast<float>((y_hi - y) / (y_hi - y_lo)) * size.y);
  };
  ImDrawList* list = ImGui::GetWindowDrawList();
  list->PushClipRect(p, ImVec2(p.x + size.x, p.y + size.y), true);
  list->AddRectFilled(p, ImVec2(p.x + size.x, p.y + size.y), IM_COL32(255, 255, 255, 255));
  list->AddLine(at(x_lo, 0), at(x_hi, 0), IM_COL32(190, 190, 190, 255), scale);
  std::vector<ImVec2> points;
  for (const scene::PlotSeries& s : plot.series) {
    points.clear();
    for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) points.push_back(at(s.x[k], s.y[k]));
    list->AddPolyline(points.data(), static_cast<int>(points.size()), to_imgui(s.colour), 0, 1.5f * scale);
  }
  if (plot.cursor_x) list->AddLine(at(*plot.cursor_x, y_lo), at(*plot.cursor_x, y_hi), IM_COL32(30, 30, 30, 255), scale);
  const ImU32 number = IM_COL32(90, 90, 90, 255);
  const float inset = 2 * scale, line = ImGui::GetTextLineHeight();
  const std::string x_range = format_value(x_lo) + " to " + format_value(x_hi);
  boxed_text(list, ImVec2(p.x + inset, p.y + scale), number, format_value(y_hi));
  boxed_text(list, ImVec2(p.x + inset, p.y + size.y - line - scale), number, format_value(y_lo));
  boxed_text(list, ImVec2(p.x + size.x - inset - ImGui::CalcTextSize(x_range.c_str()).x, p.y + size.y - line - scale),
             number, x_range);
  float right = p.x + size.x - inset;
  for (auto s = plot.series.rbegin(); s != plot.series.rend(); ++s) {
    right -= ImGui::CalcTextSize(s->name.c_str()).x;
    boxed_text(list, ImVec2(right, p.y + scale), to_imgui(s->colour), s->name);
    right -= ImGui::CalcTextSize(" ").x;
  }
  list->PopClipRect();
  list->AddRect(p, ImVec2(p.x + size.x, p.y + size.y), IM_COL32(60, 60, 60, 255), 0, 0, scale);
  ImGui::Dummy(size);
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
void Overlay::panel_window(const scene::Panel& panel, const scene::ColourBar* bar, bool plot_elsewhere,
                           const PixelRect& viewport) {
  const float scale = static_cast<float>(ui_scale_);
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
  if (bar) {
    section_break();
    panel_colour_bar(*bar, scale);
  }
  if (panel.plot && !plot_elsewhere) {
    section_break();
    plot_box(*panel.plot, 90.0f * scale, scale);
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

namespace {

// The plot in its own window filling `area` (fractions of the image) inside a margin, the box taking the
// height the title leaves.
void plot_window(const scene::Plot& plot, const scene::Viewport& area, float scale) {
  const ImGuiIO& io = ImGui::GetIO();
  const float margin = 8.0f * scale;
  const ImVec2 lo(static_cast<float>(area.left) * io.DisplaySize.x + margin, static_cast<float>(area.top) * io.DisplaySize.y + margin);
  const ImVec2 hi(static_cast<float>(area.right) * io.DisplaySize.x - margin, static_cast<float>(area.bottom) * io.DisplaySize.y - margin);
  ImGui::SetNextWindowPos(lo, ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(hi.x - lo.x, hi.y - lo.y), ImGuiCond_Always);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(4.0f * scale, 4.0f * scale));
  ImGui::Begin("##plot", nullptr, kFixedWindow & ~ImGuiWindowFlags_AlwaysAutoResize);
  plot_box(plot, std::nullopt, scale);
  ImGui::End();
  ImGui::PopStyleVar();
}

void colour_bar_window(const scene::ColourBar& bar, float scale) {
  const ImGuiIO& io = ImGui::GetIO();
  const float margin = 8.0f * scale;
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - margin, io.DisplaySize.y - margin), ImGuiCond_Always,
                          ImVec2(1, 1));
  ImGui::Begin("##colour_bar", nullptr, kFixedWindow);
  ImGui::TextUnformatted(bar.title.c_str());
  colour_ramp(bar, ImVec2(160.0f * scale, 12.0f * scale), scale);
  const std::string lo = format_value(bar.min), hi = format_value(bar.max);
  ImGui::TextUnformatted(lo.c_str());
  ImGui::SameLine(ImGui::GetStyle().WindowPadding.x + 160.0f * scale - ImGui::CalcTextSize(hi.c_str()).x);
  ImGui::TextUnformatted(hi.c_str());
  ImGui::End();
}

}  // namespace

Overlay::Overlay(int ui_scale) : ui_scale_(ui_scale) {
  IMGUI_CHECKVERSION();
  context_ = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  ImFontConfig font;
  font.SizePixels = 13.0f * ui_scale;
  io.Fonts->AddFontDefault(&font);
  ImGui::StyleColorsLight();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0;
  style.WindowBorderSize = 1;
  style.Colors[ImGuiCol_WindowBg].w = 0.92f;
  style.ScaleAllSizes(static_cast<float>(ui_scale));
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
  // panel leaves out in the second what did not fit in the first.
  fit_ = {};
  for (int frame = 0; frame < 2; ++frame) {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    build_frame(scene, view);
    ImGui::Render();
    if (frame == 0) fit_.shrink_to_fit();
  }
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void Overlay::build_frame(const scene::Scene& scene, const ViewTransform& view) {
  const float scale = static_cast<float>(ui_scale_);
  ImDrawList* background = ImGui::GetBackgroundDrawList();
  for (const scene::Label& label : scene.labels) {
    const Vec2 at = view.to_image(label.anchor);
    const ImVec2 size = ImGui::CalcTextSize(label.text.c_str());
    background->AddText(snapped(static_cast<float>(at.x() + scale * label.offset_px.x()) - 0.5f * size.x,
                                static_cast<float>(at.y() + scale * label.offset_px.y()) - size.y),
                        to_imgui(label.colour), label.text.c_str());
  }
  if (scene.time) {
    char text[48];
    std::snprintf(text, sizeof text, "t = %.4f s", *scene.time);
    background->AddText(snapped(view.viewport.x + 8.0f * scale, view.viewport.y + 8.0f * scale),
                        IM_COL32(30, 30, 30, 255), text);
  }
  const scene::ColourBar* bar = scene.colour_bar && scene.colour_bar->stops.size() >= 2 ? &*scene.colour_bar : nullptr;
  if (scene.panel) {
    panel_window(*scene.panel, bar, scene.plot_area.has_value(), view.viewport);
    if (scene.panel->plot && scene.plot_area) plot_window(*scene.panel->plot, *scene.plot_area, scale);
  } else if (bar) {
    colour_bar_window(*bar, scale);
  }
}

}  // namespace flapsim::render
