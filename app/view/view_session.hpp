// An interactive session of a case (`flapsim view`): the UiState, the panels fed by input events, the run
// controller re-running the case when a parameter changes, the mode-shape view, and the offscreen frame
// with the panels drawn in. The HTTP server and the demo scripts (app/view/view_command.cpp) call frame()
// in a loop; the same UiState changes come from the panels, from a script's settings, or from the pointer
// on the 3-D view.
#pragma once

#include <filesystem>
#include <future>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "app/view/mode_view.hpp"
#include "app/view/run_controller.hpp"
#include "app/view/session_scene.hpp"
#include "app/view/ui_panels.hpp"
#include "core/case/case_spec.hpp"
#include "core/io/staged_output.hpp"
#include "render/frame_sink.hpp"
#include "render/imgui_painter.hpp"
#include "render/offscreen_renderer.hpp"

namespace flapsim::view {

struct ViewOptions {
  int width = 1280, height = 720;
  render::GlBackend backend = render::GlBackend::Auto;
  std::filesystem::path output_dir = "out/session";  // saved frames and sequences
  double recording_fps = 25;                         // frames per wall-clock second of a saved sequence
  bool play_when_run_finishes = false;               // start playing once the first run has finished
};

class ViewSession {
 public:
  // Starts the case's first run. Throws InputError for a bad size, render::GlUnavailable without GL.
  ViewSession(CaseSpec base, const ViewOptions& options);
  ~ViewSession();

  // Feeds `events` to the panels and acts on what they change (a changed case parameter re-runs the case;
  // a save button saves), moves the time cursor on by `wall_seconds` when playing, records the frame when a
  // sequence is being saved, and draws.
  render::Image frame(const std::vector<InputEvent>& events, double wall_seconds);
  // A script's settings (apply_settings keys), acted on the same way. Throws InputError naming `where`.
  void apply(const nlohmann::json& settings, const std::string& where);
  // Starts saving a PNG sequence, or an MP4 (H.264), from t = 0 to the end of the run at the playback rate.
  void save_sequence();
  void save_video();
  // Writes the last frame drawn as <output_dir>/frame-<k>.png; returns its path.
  std::filesystem::path save_frame();
  // Ends a sequence being saved: kept (finish) or removed.
  void end_recording(bool keep);

  // Shown in the top-right panel (a demo's narration); empty: none.
  void set_caption(std::string caption) { caption_ = std::move(caption); }
  // Blocks until the run and the mode search are done (a demo script's frames are of finished runs).
  void settle();

  // Whether frames change without input: playing, a run or the mode search computing, a recording, the
  // mode view's oscillation.
  bool animating() const;
  bool recording() const { return recording_ != nullptr; }
  const UiState& state() const { return state_; }
  const RunController& runs() const { return runs_; }
  SessionStatus status() const;
  const Layout& layout() const { return panels_.layout(); }  // the panels' widgets in the last frame
  std::string gl_description() const { return renderer_.context().description(); }
  const std::string& message() const { return message_; }
  // The texts of the labels in the last frame's 3-D scene ("U = 3.36 m/s", the axes' names, ...).
  const std::vector<std::string>& scene_labels() const { return scene_labels_; }

 private:
  // Both false (and message_ says why) when the case refuses the parameters; they stay as they were.
  bool change(const UiState& next, const UiRequests& requests);
  bool restart(const CaseParameters& parameters);
  void start_mode_search();
  scene::Scene current_scene();  // drawn_scene() with the caption
  scene::Scene drawn_scene(double right);
  scene::WingSceneScales run_scales(const AeroSnapshot& shown);
  double period() const;
  double aspect() const;  // of the image
  void start_recording(std::unique_ptr<render::FrameSink> sink, std::filesystem::path path);

  CaseSpec base_;
  CaseSpec spec_;  // base_ with the current parameters
  ViewOptions options_;
  UiState state_;
  CaseParameters base_parameters_;
  ParameterAvailability available_;
  RunController runs_;
  scene::Bounds reach_;  // the wings' reach over a beat of spec_: the camera's framing
  std::unique_ptr<scene::WingSceneScaler> scaler_;  // colour ranges of the current run so far
  int scaler_generation_ = 0;
  std::size_t scaled_snapshots_ = 0;
  WingField scaled_field_ = WingField::DeltaCp;
  std::shared_future<std::shared_ptr<const ModeSet>> modes_;
  double mode_phase_ = 0;  // cycles of the shown oscillation
  render::OffscreenRenderer renderer_;
  UiPanels panels_;
  render::ImGuiPainter painter_;
  render::Image last_;
  // A sequence or video being saved: a PNG sequence goes into a staging directory moved into place when
  // it is done; an MP4 is a partial file until finished (render/video_encoder.hpp).
  std::unique_ptr<StagedOutput> recording_out_;
  std::unique_ptr<render::FrameSink> recording_;
  std::filesystem::path recording_path_;
  int recorded_ = 0;
  int saved_videos_ = 0;
  int saved_frames_ = 0, saved_sequences_ = 0;
  std::string message_;
  std::string caption_;
  std::vector<std::string> scene_labels_;
  bool played_ = false;  // play_when_run_finishes has been acted on
};

}  // namespace flapsim::view
