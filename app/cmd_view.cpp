// `flapsim view [CASE.toml]`: the interactive session in a browser, or with --script a demo replayed
// headless into a PNG sequence, or with --bench-latency the time from an input event to the updated frame
// (app/view/view_command.hpp).
#include "app/commands.hpp"
#include "app/view/view_command.hpp"

namespace flapsim::app {

void register_view_command(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("view", "Interactive session in a browser (prints the URL), or a demo script replayed into frames");
  static view::ViewRequest request;
  cmd->add_option("case", request.case_file, "Case file (default: the shipped manduca_forced.toml)");
  cmd->add_option("--port", request.port, "Port on 127.0.0.1 (0: any free one)")->capture_default_str();
  cmd->add_option("--size", request.size, "Frame size WIDTHxHEIGHT in pixels")->capture_default_str();
  cmd->add_option("--gl", request.gl, "OpenGL backend: osmesa, egl or auto (OSMesa, then EGL)")->capture_default_str();
  cmd->add_option("-o,--output", request.output_dir, "Where saved frames, sequences and a script's frames go")
      ->capture_default_str();
  cmd->add_option("--script", request.script, "Replay this demo script (JSON, or TOML if named *.toml) headless into OUTPUT/frames/");
  cmd->add_flag("--video", request.video, "With --script: also OUTPUT/<script name>.mp4 (H.264 at the script's fps)");
  cmd->add_option("--bench-latency", request.bench_latency, "Time N input events to their updated frames, print medians");
  cmd->callback([&action] { action = [] { return view::run_view(request); }; });
}

}  // namespace flapsim::app
