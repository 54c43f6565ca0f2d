#include "render/overlay.hpp"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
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

// The plot's title, a framed box with the series as polylines over the data's range (y including 0, a
// light zero line), the cursor as a vertical line, the ranges' ends as numbers and a legend of the series.
void plot_box(const scene::Plot& plot, float scale) {
  ImGui::Spacing();
  ImGui::Separator();
  ImGui::TextWrapped("%s", plot.title.c_str());
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = 0, y_hi = 0;
  for (const scene::PlotSeries& s : plot.series) {
    for (double x : s.x) x_lo = std::min(x_lo, x), x_hi = std::max(x_hi, x);
    for (double y : s.y) y_lo = std::min(y_lo, y), y_hi = std::max(y_hi, y);
  }
  if (!(x_lo < x_hi)) x_lo = 0, x_hi = 1;
  if (!(y_lo < y_hi)) y_hi = y_lo + 1;
  const ImVec2 size(std::max(ImGui::GetContentRegionAvail().x, 200.0f * scale), 90.0f * scale);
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
  list->PopClipRect();
  list->AddRect(p, ImVec2(p.x + size.x, p.y + size.y), IM_COL32(60, 60, 60, 255), 0, 0, scale);
  const std::string top = format_value(y_hi), bottom = format_value(y_lo);
  list->AddText(ImVec2(p.x + 2 * scale, p.y + scale), IM_COL32(90, 90, 90, 255), top.c_str());
  list->AddText(ImVec2(p.x + 2 * scale, p.y + size.y - ImGui::GetTextLineHeight() - scale), IM_COL32(90, 90, 90, 255),
                bottom.c_str());
  ImGui::Dummy(size);
  const std::string left = format_value(x_lo), right = format_value(x_hi);
  const float x0 = ImGui::GetCursorPosX();
  ImGui::TextUnformatted(left.c_str());
  ImGui::SameLine(x0 + size.x - ImGui::CalcTextSize(right.c_str()).x);
  ImGui::TextUnformatted(right.c_str());
  for (const scene::PlotSeries& s : plot.series) {
    legend_sample({scene::LegendEntry::Kind::Line, s.name, s.colour, 1.5f, scene::Marker::Disc}, scale);
    ImGui::SameLine();
    ImGui::TextUnformatted(s.name.c_str());
  }
}

// In the top-right corner; as wide as the part of the image right of the viewport when that is at least
// 100 px (at UI scale 1) wide, with the title wrapped to it, else as wide as its contents.
void panel_window(const scene::Panel& panel, const PixelRect& viewport, float scale) {
  const ImGuiIO& io = ImGui::GetIO();
  const ImGuiStyle& style = ImGui::GetStyle();
  const float margin = 8.0f * scale;
  const float beside_viewport = io.DisplaySize.x - static_cast<float>(viewport.x + viewport.width);
  ImGuiWindowFlags flags = kFixedWindow;
  if (beside_viewport >= 100.0f * scale) {
    flags &= ~ImGuiWindowFlags_AlwaysAutoResize;
    ImGui::SetNextWindowSize(ImVec2(beside_viewport - 2.0f * margin, 0.0f));  // height 0: fitted to the contents
  }
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - margin, margin), ImGuiCond_Always, ImVec2(1, 0));
  ImGui::Begin("##panel", nullptr, flags);
  ImGui::TextWrapped("%s", panel.title.c_str());
  ImGui::Separator();
  float name_width = 0;
  for (const auto& row : panel.rows) name_width = std::max(name_width, ImGui::CalcTextSize(row.first.c_str()).x);
  for (const auto& [name, value] : panel.rows) {
    ImGui::TextUnformatted(name.c_str());
    ImGui::SameLine(style.WindowPadding.x + name_width + 2.0f * style.ItemSpacing.x);
    ImGui::TextUnformatted(value.c_str());
  }
  if (!panel.legend.empty()) {
    ImGui::Spacing();
    ImGui::Separator();
    for (const scene::LegendEntry& e : panel.legend) {
      legend_sample(e, scale);
      ImGui::SameLine();
      ImGui::TextUnformatted(e.text.c_str());
    }
  }
  if (panel.plot) plot_box(*panel.plot, scale);
  ImGui::End();
}

void colour_bar_window(const scene::ColourBar& bar, float scale) {
  const ImGuiIO& io = ImGui::GetIO();
  const float margin = 8.0f * scale;
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - margin, io.DisplaySize.y - margin), ImGuiCond_Always,
                          ImVec2(1, 1));
  ImGui::Begin("##colour_bar", nullptr, kFixedWindow);
  ImGui::TextUnformatted(bar.title.c_str());
  const ImVec2 size(160.0f * scale, 12.0f * scale);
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
  const std::string lo = format_value(bar.min), hi = format_value(bar.max);
  ImGui::TextUnformatted(lo.c_str());
  ImGui::SameLine(ImGui::GetStyle().WindowPadding.x + size.x - ImGui::CalcTextSize(hi.c_str()).x);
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
  // An auto-sized window measures its contents in one frame and is drawn at that size in the next.
  for (int frame = 0; frame < 2; ++frame) {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    build_frame(scene, view);
    ImGui::Render();
  }
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void Overlay::build_frame(const scene::Scene& scene, const ViewTransform& view) {
  const float scale = static_cast<float>(ui_scale_);
  ImDrawList* background = ImGui::GetBackgroundDrawList();
  for (const scene::Label& label : scene.labels) {
    const Vec2 at = view.to_image(label.anchor);
    const ImVec2 size = ImGui::CalcTextSize(label.text.c_str());
    const float shift = label.align == scene::TextAlign::Centre  ? 0.5f
                        : label.align == scene::TextAlign::Right ? 1.0f
                                                                 : 0.0f;
    background->AddText(snapped(static_cast<float>(at.x() + scale * label.offset_px.x()) - shift * size.x,
                                static_cast<float>(at.y() + scale * label.offset_px.y()) - size.y),
                        to_imgui(label.colour), label.text.c_str());
  }
  if (scene.time) {
    char text[48];
    std::snprintf(text, sizeof text, "t = %.4f s", *scene.time);
    background->AddText(snapped(view.viewport.x + 8.0f * scale, view.viewport.y + 8.0f * scale),
                        IM_COL32(30, 30, 30, 255), text);
  }
  if (scene.panel) panel_window(*scene.panel, view.viewport, scale);
  if (scene.colour_bar && scene.colour_bar->stops.size() >= 2) colour_bar_window(*scene.colour_bar, scale);
}

}  // namespace flapsim::render
