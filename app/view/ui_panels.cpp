#include "app/view/ui_panels.hpp"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <utility>

#include "app/view/session_scene.hpp"
#include "render/ui_fonts.hpp"

namespace flapsim::view {
namespace {

constexpr float kDeltaTime = 1.0f / 60.0f;
constexpr double kOrbitDegPerPixel = 0.4;  // at UI scale 1
constexpr double kZoomPerWheelStep = 1.1;
constexpr float kDefaultFontPx = 13;  // ImGui's default style is sized for it

// Every label a widget shows to its right: the widest sets the width of the widgets (panel_item_width).
constexpr const char* kSideLabels[] = {"frequency (Hz)", "flap amp. (deg)", "pitch amp. (deg)", "twist amp. (deg)",
                                       "speed (m/s)", "stiffness factor", "wake model", "time (s)", "beats / s",
                                       "field", "mode", "mode scale", "azimuth (deg)", "elevation (deg)", "zoom"};

// DOM KeyboardEvent.key names of the keys ImGui's widgets use; io.KeysDown is indexed by ImGuiKey.
int imgui_key(const std::string& name) {
  static const std::pair<const char*, ImGuiKey> keys[] = {
      {"Tab", ImGuiKey_Tab},           {"ArrowLeft", ImGuiKey_LeftArrow}, {"ArrowRight", ImGuiKey_RightArrow},
      {"ArrowUp", ImGuiKey_UpArrow},   {"ArrowDown", ImGuiKey_DownArrow}, {"PageUp", ImGuiKey_PageUp},
      {"PageDown", ImGuiKey_PageDown}, {"Home", ImGuiKey_Home},           {"End", ImGuiKey_End},
      {"Insert", ImGuiKey_Insert},     {"Delete", ImGuiKey_Delete},       {"Backspace", ImGuiKey_Backspace},
      {" ", ImGuiKey_Space},           {"Enter", ImGuiKey_Enter},         {"Escape", ImGuiKey_Escape},
      {"a", ImGuiKey_A},               {"c", ImGuiKey_C},                 {"v", ImGuiKey_V},
      {"x", ImGuiKey_X},               {"y", ImGuiKey_Y},                 {"z", ImGuiKey_Z}};
  for (const auto& [dom, key] : keys)
    if (name == dom) return key;
  return -1;
}

WidgetRect item_rect() {
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  return {lo.x, lo.y, hi.x, hi.y};
}

// Records the last item's rectangle under its label.
void note(Placement& placed, const char* label) {
  placed.widgets[label] = placed.extents[label] = item_rect();
}

bool slider(Placement& placed, const char* label, double* value, double lo, double hi, const char* format,
            bool enabled = true, ImGuiSliderFlags flags = ImGuiSliderFlags_AlwaysClamp) {
  if (!enabled) ImGui::BeginDisabled();
  const float frame_width = ImGui::CalcItemWidth();
  const bool changed = ImGui::SliderScalar(label, ImGuiDataType_Double, value, &lo, &hi, format, flags);
  const WidgetRect r = item_rect();
  placed.widgets[label] = {r.x0, r.y0, r.x0 + frame_width, r.y1};  // the slider's frame, not its label
  placed.extents[label] = r;
  if (!enabled) ImGui::EndDisabled();
  return changed;
}

bool button(Placement& placed, const char* label) {
  const bool pressed = ImGui::Button(label);
  note(placed, label);
  return pressed;
}

bool checkbox(Placement& placed, const char* label, bool* value) {
  const bool changed = ImGui::Checkbox(label, value);
  note(placed, label);
  return changed;
}

// Text wrapped at the panel's edge, its extent recorded under `name`.
void wrapped_text(Placement& placed, const char* name, const std::string& text) {
  ImGui::TextWrapped("%s", text.c_str());
  placed.extents[name] = item_rect();
}

// Slider range around the case's own value: [lo_factor, hi_factor] times it (at least [0, 1] when 0).
std::pair<double, double> around(double base, double lo_factor, double hi_factor) {
  return base > 0 ? std::pair{lo_factor * base, hi_factor * base} : std::pair{0.0, 1.0};
}

void case_section(Placement& layout, CaseParameters& p, const SessionStatus& s) {
  const CaseParameters& b = s.base;
  const ParameterAvailability& a = s.available;
  auto [f_lo, f_hi] = around(b.frequency_hz, 0.25, 2.0);
  slider(layout, "frequency (Hz)", &p.frequency_hz, f_lo, f_hi, "%.2f", a.frequency);
  slider(layout, "flap amp. (deg)", &p.flap_amplitude_deg, 0.0, std::min(2.0 * b.flap_amplitude_deg, 89.0), "%.1f", a.flap);
  slider(layout, "pitch amp. (deg)", &p.pitch_amplitude_deg, 0.0, std::min(2.0 * b.pitch_amplitude_deg, 89.0), "%.1f", a.pitch);
  slider(layout, "twist amp. (deg)", &p.twist_amplitude_deg, 0.0, std::min(2.0 * b.twist_amplitude_deg, 89.0), "%.1f", a.twist);
  auto [u_lo, u_hi] = around(b.speed, 0.25, 3.0);
  slider(layout, "speed (m/s)", &p.speed, u_lo, u_hi, "%.2f");
  auto [k_lo, k_hi] = around(b.stiffness_factor, 0.01, 10.0);
  slider(layout, "stiffness factor", &p.stiffness_factor, k_lo, k_hi, "%.3g", a.structure,
         ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_Logarithmic);

  static const auto wake_names = [] {
    std::array<const char*, kWakeModelNames.size()> names{};
    for (std::size_t k = 0; k < names.size(); ++k) names[k] = kWakeModelNames[k].name;
    return names;
  }();
  int wake = 0;
  while (kWakeModelNames[wake].value != p.wake) ++wake;
  if (ImGui::Combo("wake model", &wake, wake_names.data(), static_cast<int>(wake_names.size())))
    p.wake = kWakeModelNames[wake].value;
  note(layout, "wake model");

  if (!a.structure) ImGui::BeginDisabled();
  int wing = p.wing == WingCondition::Free ? 1 : 0;
  ImGui::RadioButton("forced wing", &wing, 0);
  note(layout, "forced wing");
  ImGui::SameLine();
  ImGui::RadioButton("free wing", &wing, 1);
  note(layout, "free wing");
  p.wing = wing == 1 ? WingCondition::Free : WingCondition::Forced;
  if (!a.structure) ImGui::EndDisabled();
}

// The run's progress bar, the re-run button right of it.
void run_section(Placement& layout, const SessionStatus& s, UiRequests& requests) {
  const RunProgress& r = s.run;
  char text[96];
  std::snprintf(text, sizeof text, "run %d: %s %d/%d", r.generation, state_name(r.state), r.steps_done, r.steps);
  const float fraction = r.steps > 0 ? static_cast<float>(r.steps_done) / r.steps : 0.0f;
  const ImGuiStyle& style = ImGui::GetStyle();
  const float rerun_width = ImGui::CalcTextSize("re-run").x + 2 * style.FramePadding.x;
  ImGui::ProgressBar(fraction, ImVec2(-(rerun_width + style.ItemSpacing.x), 0), text);
  layout.extents["run progress"] = item_rect();
  ImGui::SameLine();
  if (button(layout, "re-run")) requests.rerun = true;
  if (r.state == RunProgress::State::Failed) wrapped_text(layout, "run message", r.message);
}

// Play or pause and back to 0 on the time slider's row.
void time_section(Placement& layout, Playback& p, const SessionStatus& s) {
  const ImGuiStyle& style = ImGui::GetStyle();
  const float buttons = ImGui::CalcTextSize("pause").x + ImGui::CalcTextSize("|<").x + 4 * style.FramePadding.x +
                        2 * style.ItemSpacing.x;
  if (button(layout, p.playing ? "pause" : "play")) p.playing = !p.playing;
  ImGui::SameLine();
  if (button(layout, "|<")) p.time = 0;
  ImGui::SameLine();
  ImGui::PushItemWidth(ImGui::CalcItemWidth() - buttons);
  slider(layout, "time (s)", &p.time, 0.0, std::max(s.end_time, 1e-9), "%.4f");
  ImGui::PopItemWidth();
  slider(layout, "beats / s", &p.beats_per_second, 0.05, 4.0, "%.2f", true,
         ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_Logarithmic);
  if (!s.readout.empty()) wrapped_text(layout, "readout", s.readout);
}

void draw_section(Placement& layout, DrawOptions& d, const SessionStatus& s) {
  // Labels for the eye, in the order of WingField; the settings use kWingFieldNames.
  static const char* field_labels[] = {"delta Cp", "circulation", "deflection", "none"};
  static_assert(std::size(field_labels) == kWingFieldNames.size());
  int field = static_cast<int>(d.field);
  if (ImGui::Combo("field", &field, field_labels, static_cast<int>(std::size(field_labels))))
    d.field = static_cast<WingField>(field);
  note(layout, "field");
  checkbox(layout, "show wake", &d.wake);
  ImGui::SameLine();
  checkbox(layout, "panel edges", &d.panel_edges);
  ImGui::SameLine();
  checkbox(layout, "veins", &d.veins);
  if (s.modes.empty()) ImGui::BeginDisabled();
  checkbox(layout, "mode shapes", &d.modes);
  if (!s.modes.empty()) {
    d.mode = std::clamp(d.mode, 0, static_cast<int>(s.modes.size()) - 1);
    if (ImGui::BeginCombo("mode", s.modes[d.mode].c_str())) {
      for (int k = 0; k < static_cast<int>(s.modes.size()); ++k)
        if (ImGui::Selectable(s.modes[k].c_str(), k == d.mode)) d.mode = k;
      ImGui::EndCombo();
    }
    note(layout, "mode");
    slider(layout, "mode scale", &d.mode_scale, 0.01, 0.5, "%.2f");
  }
  if (s.modes.empty()) ImGui::EndDisabled();
}

// The orbit in degrees and as zoom = 1 / distance, as the panel shows it; written back only when moved.
void camera_section(Placement& layout, CameraOrbit& o) {
  double azimuth_deg = o.azimuth * kDegPerRad, elevation_deg = o.elevation * kDegPerRad, zoom = 1 / o.distance;
  if (slider(layout, "azimuth (deg)", &azimuth_deg, 0.0, 360.0, "%.0f")) o.azimuth = azimuth_deg * kRadPerDeg;
  if (slider(layout, "elevation (deg)", &elevation_deg, kMinElevationDeg, kMaxElevationDeg, "%.0f"))
    o.elevation = elevation_deg * kRadPerDeg;
  if (slider(layout, "zoom", &zoom, kMinZoom, kMaxZoom, "%.2f", true, ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_Logarithmic))
    o.distance = 1 / zoom;
}

void save_section(Placement& layout, const SessionStatus& s, UiRequests& requests) {
  if (button(layout, "frame")) requests.save_frame = true;
  ImGui::SameLine();
  if (button(layout, "PNG sequence")) requests.save_sequence = true;
  ImGui::SameLine();
  if (!s.video) ImGui::BeginDisabled();
  if (button(layout, "MP4")) requests.save_video = true;
  if (!s.video) ImGui::EndDisabled();
  if (!s.message.empty()) wrapped_text(layout, "message", s.message);
}

// The widgets' width: what the panel leaves beside the widest label.
float item_width(float panel_width) {
  const ImGuiStyle& style = ImGui::GetStyle();
  float label = 0;
  for (const char* text : kSideLabels) label = std::max(label, ImGui::CalcTextSize(text).x);
  return panel_width - 2 * style.WindowPadding.x - style.ItemInnerSpacing.x - label - 1;
}

}  // namespace

UiPanels::UiPanels(int width, int height, int ui_scale) : width_(width), height_(height), ui_scale_(ui_scale) {
  ImGuiContext* previous = ImGui::GetCurrentContext();
  context_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(context_);  // CreateContext makes it current only when there is none
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DeltaTime = kDeltaTime;
  for (int k = 0; k < ImGuiKey_COUNT; ++k) io.KeyMap[k] = k;
  const float font_px = panel_font_px(height);
  try {
    render::add_ui_fonts(*io.Fonts, font_px);  // the overlay's DejaVu Sans, its default font
  } catch (const render::FontUnavailable&) {
    ImGui::DestroyContext(context_);
    ImGui::SetCurrentContext(previous);
    throw;
  }
  unsigned char* pixels = nullptr;
  int w = 0, h = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);  // builds the atlas; the painter uploads it
  ImGui::StyleColorsLight();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0;
  style.FrameRounding = 2;
  style.FramePadding.y = 2;  // rows a little tighter than ImGui's default, so every widget fits the height
  style.ItemSpacing.y = 3;
  style.Colors[ImGuiCol_WindowBg].w = 0.94f;
  style.ScaleAllSizes(font_px / kDefaultFontPx);
  ImGui::SetCurrentContext(previous);
}

float panel_font_px(int height) { return std::max(kMinPanelFontPx, static_cast<float>(height) * kPanelFontPerHeight); }

UiPanels::~UiPanels() { ImGui::DestroyContext(context_); }

void UiPanels::frame(UiState& state, const SessionStatus& status, UiRequests& requests) {
  ImGui::NewFrame();
  layout_ = {};
  const float panel_width = static_cast<float>(kPanelWidthFraction * width_);
  ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(panel_width, static_cast<float>(height_)), ImGuiCond_Always);
  ImGui::Begin("##session", nullptr,
               ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings);
  const ImVec2 content_min = ImGui::GetWindowContentRegionMin(), content_max = ImGui::GetWindowContentRegionMax();
  layout_.content = {content_min.x, content_min.y, content_max.x, content_max.y};  // the window is at (0, 0)
  ImGui::PushItemWidth(item_width(panel_width));
  wrapped_text(layout_, "case name", status.case_name);
  ImGui::Separator();
  case_section(layout_, state.parameters, status);
  run_section(layout_, status, requests);
  ImGui::Separator();
  time_section(layout_, state.playback, status);
  ImGui::Separator();
  draw_section(layout_, state.draw, status);
  ImGui::Separator();
  camera_section(layout_, state.orbit);
  ImGui::Separator();
  save_section(layout_, status, requests);
  ImGui::PopItemWidth();
  ImGui::End();
  ImGui::Render();
  ++frames_;
  position_seen_ = true;
}

void UiPanels::pointer(const InputEvent& e, UiState& state, const SessionStatus& status, UiRequests& requests) {
  ImGuiIO& io = ImGui::GetIO();
  using Type = InputEvent::Type;
  if (orbiting_ && e.type != Type::Wheel) {
    const double step = kOrbitDegPerPixel * kRadPerDeg / ui_scale_;
    state.orbit.azimuth -= step * (e.x - last_x_);
    state.orbit.elevation += step * (e.y - last_y_);
    state.orbit = clamped(state.orbit);
    last_x_ = e.x;
    last_y_ = e.y;
    if (e.type == Type::PointerUp && e.button == 0) orbiting_ = false;
    return;
  }
  const ImVec2 at(static_cast<float>(e.x), static_cast<float>(e.y));
  if (at.x != io.MousePos.x || at.y != io.MousePos.y) {
    io.MousePos = at;
    position_seen_ = false;
  }
  if (e.type == Type::PointerMove) return;
  // ImGui finds what is under the pointer in a frame: a press, release or wheel needs the position seen.
  if (!position_seen_) frame(state, status, requests);
  const int button = e.button == 2 ? 1 : e.button == 1 ? 2 : 0;  // DOM order to ImGui's
  switch (e.type) {
    case Type::PointerDown:
      if (e.button == 0 && !io.WantCaptureMouse) {
        orbiting_ = true;
        last_x_ = e.x;
        last_y_ = e.y;
        return;
      }
      io.MouseDown[button] = true;
      frame(state, status, requests);
      break;
    case Type::PointerUp:
      io.MouseDown[button] = false;
      frame(state, status, requests);
      break;
    case Type::Wheel:
      if (io.WantCaptureMouse) {
        io.MouseWheel = static_cast<float>(e.wheel_y);
        io.MouseWheelH = static_cast<float>(e.wheel_x);
        frame(state, status, requests);
      } else {
        state.orbit.distance /= std::pow(kZoomPerWheelStep, e.wheel_y);
        state.orbit = clamped(state.orbit);
      }
      break;
    default: break;
  }
}

PanelResult UiPanels::update(const UiState& state, const SessionStatus& status,
                             const std::vector<InputEvent>& events) {
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  PanelResult result{state, {}};
  using Type = InputEvent::Type;
  for (const InputEvent& e : events) {
    switch (e.type) {
      case Type::Key: {
        io.KeyCtrl = e.ctrl;
        io.KeyShift = e.shift;
        io.KeyAlt = e.alt;
        const int key = imgui_key(e.key);
        if (key < 0) break;
        io.KeysDown[key] = e.down;
        frame(result.state, status, result.requests);
        break;
      }
      case Type::Text:
        io.AddInputCharactersUTF8(e.text.c_str());
        frame(result.state, status, result.requests);
        break;
      default: pointer(e, result.state, status, result.requests); break;
    }
  }
  frame(result.state, status, result.requests);
  return result;
}

}  // namespace flapsim::view
