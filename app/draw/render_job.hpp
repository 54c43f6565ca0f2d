// `flapsim render`: runs a case into DIR as `flapsim run` does (forces.csv, snapshots.bin, summary.json)
// and draws its frames, sampled by simulation time (core/scene/frame_schedule.hpp), into DIR/frames/.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace flapsim::app {

struct RenderRequest {
  std::string case_file;
  std::filesystem::path output_dir;  // default: out/<case name> (app/output_dir.hpp)
  double fps = 30;
  std::optional<double> slowdown;    // default: one period lasts 1.5 s of video (scene::default_slowdown)
  std::string size = "1280x720";     // WIDTHxHEIGHT, pixels
  // Unset: the case's [render] section, else delta_cp and the "iso" preset at distance 1.
  std::optional<std::string> field;   // kWingFieldNames (core/output/view_spec.hpp)
  std::optional<std::string> wake_style;  // kWakeStyleNames: the lattice wake as lines or surfaces
  std::optional<std::string> camera;  // camera_preset_names()
  std::optional<double> azimuth_deg, elevation_deg;  // over the preset's
  std::optional<double> distance;     // times the distance that frames the wings and the wake's bulk
  bool panels = true;                // the ImGui panel (case, time, step, force history)
  bool wake = true;                  // the wake lattice and particles
  bool veins = true, nodes = true;   // the structure's veins and nodes (a case with [structure])
  std::string gl = "auto";           // osmesa, egl or auto
  std::optional<double> cycles, duration_s;  // run length instead of the case's; at most one
  int threads = 0;                   // OpenMP threads; 0: every core
  bool video = false;                // also DIR/<case name>.mp4, H.264 at fps (an integer, even sizes)
  bool quiet = false;
};

// Checks the case, every option and DIR before any work (InputError naming the option), then runs and
// draws. Returns the exit status: kExitNumericalError when the run stops early (the steps before it are
// kept and drawn). Throws Unavailable (app/commands.hpp) when no GL context or H.264 encoder can be made
// (nothing written). Ctrl-C (SIGINT, SIGTERM, SIGHUP) during the run keeps the steps so far, as `flapsim
// run` does, and draws nothing; during the drawing it keeps the whole run and the frames drawn so far
// (the video, too, ends there); either way the exit status is 128 + the signal.
int render_case(const RenderRequest& request);

}  // namespace flapsim::app
