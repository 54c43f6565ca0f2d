// The interactive session's panels, Dear ImGui widgets that edit a UiState: case parameters (sliders, the
// wake model combo, forced/free wing), the run's progress and a re-run button, play/pause and a time slider,
// what is drawn, the camera, and the save buttons. Input events from the browser feed ImGui's IO; a drag
// or wheel outside the panels orbits or zooms the camera. Deterministic like the overlay: a fixed time
// step, DejaVu Sans at panel_font_px(height), no imgui.ini. UiPanels needs no GL (tests drive it without
// pixels); render::ImGuiPainter draws its frame into the bound framebuffer. The panel is the left
// kPanelWidthFraction of the frame; at 16:9 every widget and label fits inside it (tests/view).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "app/view/input_event.hpp"
#include "app/view/run_controller.hpp"
#include "app/view/ui_state.hpp"

struct ImGuiContext;

namespace flapsim::view {

// What the panels show but do not change.
struct SessionStatus {
  std::string case_name;
  CaseParameters base;  // the case file's own parameters: the sliders' ranges are around them
  ParameterAvailability available;
  RunProgress run;
  double end_time = 0;  // s, the last simulated time so far
  std::vector<std::string> modes;  // "1st bending, 19.3 Hz", ... (empty: no [structure])
  bool video = false;   // whether an MP4 can be written
  std::string message;  // the outcome of the last save, or an error to show
  std::string readout;  // a line about the current snapshot (forces)
};

// Button presses the session acts on.
struct UiRequests {
  bool rerun = false, save_frame = false, save_sequence = false, save_video = false;
};

// Where a widget was drawn in the last frame, image pixels: for tests and scripted pointer input.
struct WidgetRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float centre_x() const { return 0.5f * (x0 + x1); }
  float centre_y() const { return 0.5f * (y0 + y1); }
};
using Layout = std::map<std::string, WidgetRect>;  // by the widget's label

// Where the last frame put things: each widget (a slider's frame, without its label: where to aim), and
// everything drawn (widgets with their labels, the texts: "case name", "readout", "message", ...).
struct Placement {
  Layout widgets;
  Layout extents;
  WidgetRect content;  // where the panel shows things: inside its padding
};

// The panel's text size: 1/40 of the frame's height (13.5 px at 960x540, 18 px at 1280x720), at least
// 10 px; the widths of the widgets follow from the widest label in it.
inline constexpr float kPanelFontPerHeight = 1.0f / 40, kMinPanelFontPx = 10;
float panel_font_px(int height);

struct PanelResult {
  UiState state;
  UiRequests requests;
};

class UiPanels {
 public:
  // Throws render::FontUnavailable when a font file is missing (render/ui_fonts.hpp).
  UiPanels(int width, int height, int ui_scale);
  ~UiPanels();
  UiPanels(const UiPanels&) = delete;
  UiPanels& operator=(const UiPanels&) = delete;

  // Feeds `events` to ImGui in order, building as many frames as it takes for each press and release to be
  // seen (ImGui 1.86 reads the button state once a frame), then one more: the frame to draw. A left-button
  // drag that starts outside the panels orbits the camera; the wheel there zooms.
  PanelResult update(const UiState& state, const SessionStatus& status, const std::vector<InputEvent>& events);

  ImGuiContext* context() const { return context_; }
  int frames_built() const { return frames_; }
  const Layout& layout() const { return layout_.widgets; }
  const Layout& extents() const { return layout_.extents; }
  const WidgetRect& content() const { return layout_.content; }

 private:
  void frame(UiState& state, const SessionStatus& status, UiRequests& requests);
  void pointer(const InputEvent& e, UiState& state, const SessionStatus& status, UiRequests& requests);

  ImGuiContext* context_ = nullptr;
  int width_, height_, ui_scale_;
  int frames_ = 0;
  Placement layout_;
  bool orbiting_ = false;       // a camera drag is in progress
  bool position_seen_ = false;  // a frame was built since the pointer last moved
  double last_x_ = 0, last_y_ = 0;
};

}  // namespace flapsim::view
