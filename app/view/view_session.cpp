#include "app/view/view_session.hpp"

#include <cmath>
#include <cstdio>

#include "core/case/input/wing_model_file.hpp"
#include "core/common/errors.hpp"
#include "render/video_sink.hpp"

namespace flapsim::view {
namespace {

constexpr double kCaptionedViewRight = 0.74;

std::string force_readout(const AeroSnapshot& s) {
  char text[96];
  // Vertical force = +z_i, horizontal = x_i (thrust is -x_i), docs/conventions.md.
  std::snprintf(text, sizeof text, "step %d  F_vert %.2f mN  F_horiz %.2f mN", s.step, 1e3 * s.totals.force_i.z(),
                1e3 * s.totals.force_i.x());
  return text;
}

bool ready(const std::shared_future<std::shared_ptr<const ModeSet>>& f) {
  return f.valid() && f.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

}  // namespace

ViewSession::ViewSession(CaseSpec base, const ViewOptions& options)
    : base_(std::move(base)), spec_(base_), options_(options), renderer_(options.backend, options.width, options.height, render::kAnimationSamples),
      panels_(options.width, options.height, static_cast<int>(renderer_.ui_scale())),  // whole steps: a bitmap font
      painter_(panels_.context()) {
  base_parameters_ = parameters_of(base_);
  available_ = availability_of(base_);
  state_.parameters = base_parameters_;
  if (base_.render.field) state_.draw.field = *base_.render.field;
  if (base_.render.wake_style) state_.draw.wake_style = *base_.render.wake_style;
  if (base_.render.camera) state_.orbit = clamped(*base_.render.camera);
  reach_ = wing_reach(spec_);
  runs_.start(spec_);
  start_mode_search();
}

ViewSession::~ViewSession() { end_recording(false); }

void ViewSession::start_mode_search() {
  if (!spec_.structure) return;
  const StructureOptions structure = *spec_.structure;
  modes_ = std::async(std::launch::async, [structure] {
             return std::shared_ptr<const ModeSet>(
                 std::make_shared<ModeSet>(find_modes(load_wing_model(structure.model_or_moth()), structure)));
           }).share();
}

double ViewSession::aspect() const { return static_cast<double>(options_.width) / options_.height; }

double ViewSession::period() const {
  return spec_.motion.periodic() ? spec_.motion.period() : std::numeric_limits<double>::infinity();
}

bool ViewSession::restart(const CaseParameters& parameters) {
  try {
    CaseSpec next = with_parameters(base_, parameters);
    const bool stiffness_changed = parameters.stiffness_factor != state_.parameters.stiffness_factor;
    reach_ = wing_reach(next);
    spec_ = std::move(next);
    state_.parameters = parameters;
    runs_.start(spec_);
    if (stiffness_changed) start_mode_search();
    message_.clear();
    return true;
  } catch (const InputError& e) {
    message_ = e.what();  // the parameters stay as they were
    return false;
  }
}

bool ViewSession::change(const UiState& next, const UiRequests& requests) {
  const CaseParameters parameters = next.parameters;
  UiState kept = next;
  kept.parameters = state_.parameters;
  state_ = kept;
  bool accepted = true;
  if (parameters != state_.parameters) accepted = restart(parameters);
  else if (requests.rerun) runs_.start(spec_);
  if (requests.save_frame) save_frame();
  if (requests.save_sequence) save_sequence();
  if (requests.save_video) save_video();
  return accepted;
}

void ViewSession::apply(const nlohmann::json& settings, const std::string& where) {
  UiState next = state_;
  apply_settings(next, settings, where);
  if (!change(next, {})) throw InputError(where, 0, message_);
}

std::filesystem::path ViewSession::save_frame() {
  std::filesystem::create_directories(options_.output_dir);
  char name[32];
  std::snprintf(name, sizeof name, "frame-%04d.png", saved_frames_++);
  const std::filesystem::path path = options_.output_dir / name, partial = path.string() + ".partial";
  render::write_png(last_, partial);
  std::filesystem::rename(partial, path);
  message_ = "saved " + path.string();
  return path;
}

void ViewSession::start_recording(std::unique_ptr<render::FrameSink> sink, std::filesystem::path path) {
  recording_ = std::move(sink);
  recording_path_ = std::move(path);
  recorded_ = 0;
  state_.playback.time = 0;
  message_ = "saving " + recording_path_.string();
}

void ViewSession::save_sequence() {
  end_recording(false);
  char name[32];
  std::snprintf(name, sizeof name, "sequence-%04d", saved_sequences_++);
  recording_out_ = std::make_unique<StagedOutput>(options_.output_dir / name);
  start_recording(std::make_unique<render::PngSequenceSink>(recording_out_->file("frames")),
                  recording_out_->target() / "frames");
}

void ViewSession::save_video() {
  end_recording(false);
  std::filesystem::create_directories(options_.output_dir);
  char name[32];
  std::snprintf(name, sizeof name, "video-%04d.mp4", saved_videos_++);
  const std::filesystem::path path = options_.output_dir / name;
  start_recording(std::make_unique<render::VideoSink>(path, options_.width, options_.height,
                                              static_cast<int>(std::lround(options_.recording_fps))),
                  path);
}

void ViewSession::end_recording(bool keep) {
  if (!recording_) return;
  if (keep) {
    recording_->finish();
    if (recording_out_) recording_out_->commit();
    message_ = "saved " + std::to_string(recorded_) + " frames in " + recording_path_.string();
  }
  recording_.reset();      // an unfinished video removes its partial file
  recording_out_.reset();  // not committed: removed
}

void ViewSession::settle() {
  while (!runs_.wait(std::chrono::seconds(1))) {
  }
  if (modes_.valid()) modes_.wait();
}

bool ViewSession::animating() const {
  return state_.playback.playing || runs_.progress().busy() || recording_ || state_.draw.modes ||
         (modes_.valid() && !ready(modes_));
}

SessionStatus ViewSession::status() const {
  SessionStatus s;
  s.case_name = base_.name;
  s.base = base_parameters_;
  s.available = available_;
  s.run = runs_.progress();
  s.end_time = runs_.end_time();
  if (ready(modes_)) {
    try {
      for (const Mode& m : modes_.get()->modes) s.modes.push_back(mode_title(m));
    } catch (const std::exception&) {  // the message is shown once current_scene() finds it
    }
  }
  s.video = true;
  s.message = message_;
  if (const auto snap = runs_.snapshot_at(state_.playback.time)) s.readout = force_readout(*snap);
  return s;
}

scene::Scene ViewSession::current_scene() {
  // With a caption, room on the right for its panel.
  scene::Scene s = drawn_scene(caption_.empty() ? 1.0 : kCaptionedViewRight);
  if (!caption_.empty()) {
    if (!s.panel) s.panel.emplace();
    s.panel->title = s.panel->title.empty() ? caption_ : caption_ + "\n" + s.panel->title;
  }
  return s;
}

scene::WingSceneScales ViewSession::run_scales(const AeroSnapshot& shown) {
  const int generation = runs_.progress().generation;
  if (!scaler_ || scaler_generation_ != generation || scaled_field_ != state_.draw.field) {
    scaler_ = std::make_unique<scene::WingSceneScaler>(state_.draw.field);
    scaler_generation_ = generation;
    scaled_field_ = state_.draw.field;
    scaled_snapshots_ = 0;
  }
  const auto snapshots = runs_.snapshots();
  for (; scaled_snapshots_ < snapshots.size(); ++scaled_snapshots_) scaler_->add(*snapshots[scaled_snapshots_]);
  if (scaled_snapshots_ == 0) scaler_->add(shown);  // a newer run began since `shown` was taken
  scene::WingSceneScales scales = scaler_->scales();
  scales.framing = reach_;
  return scales;
}

scene::Scene ViewSession::drawn_scene(double right) {
  if (state_.draw.modes && ready(modes_)) {
    try {
      const auto set = modes_.get();
      UiState shown = state_;
      shown.draw.mode = std::clamp(shown.draw.mode, 0, static_cast<int>(set->modes.size()) - 1);
      return mode_view_scene(*set, shown, mode_phase_, aspect());
    } catch (const std::exception& e) {
      message_ = std::string("modes: ") + e.what();
    }
  }
  const auto snap = runs_.snapshot_at(state_.playback.time);
  if (!snap) {
    scene::Scene empty;
    empty.background = {0.97f, 0.97f, 0.98f, 1};
    return empty;
  }
  const Vec3 freestream = Freestream{spec_.flow.speed, spec_.flow.alpha, spec_.flow.beta}.velocity();
  return session_scene(*snap, state_, run_scales(*snap), freestream, aspect(), right);
}

render::Image ViewSession::frame(const std::vector<InputEvent>& events, double wall_seconds) {
  const PanelResult edited = panels_.update(state_, status(), events);
  change(edited.state, edited.requests);
  mode_phase_ = std::fmod(mode_phase_ + wall_seconds, 1.0);
  const double end = runs_.end_time();
  const bool run_done = !runs_.progress().busy();
  if (options_.play_when_run_finishes && !played_ && runs_.progress().state == RunProgress::State::Finished) {
    played_ = true;
    state_.playback.playing = true;
  }
  bool record = false;  // this frame is the sequence's next
  if (recording_) {
    // Frame k of the sequence at t = k / fps of playback.
    const double beat = std::isfinite(period()) ? period() : std::max(end, 1e-9);
    const double t = recorded_ / options_.recording_fps * state_.playback.beats_per_second * beat;
    const bool reached = t <= end + 1e-9 * beat;  // the run has got there (rounding aside)
    if (run_done && !reached) {
      end_recording(true);
    } else if (reached && runs_.snapshot_count() > 0) {  // else wait for the run to get there
      state_.playback.time = t;
      record = true;
    }
  } else {
    advance(state_.playback, wall_seconds, period(), end);
  }
  // The panels of this frame show the state after the edits.
  panels_.update(state_, status(), {});
  const scene::Scene scene = current_scene();
  scene_labels_.clear();
  for (const scene::Label& label : scene.labels) scene_labels_.push_back(label.text);
  last_ = renderer_.render(scene, [this] { painter_.draw(); });
  if (record) {
    recording_->add(last_, state_.playback.time);
    ++recorded_;
  }
  return last_;
}

}  // namespace flapsim::view
