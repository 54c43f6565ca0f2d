// `flapsim view`'s work (app/cmd_view.cpp registers the command): the interactive session served to a
// browser (app/view/view_server.hpp), a demo script replayed headless into frames
// (app/view/view_script.hpp), or the time from an input event to its frame measured (docs/performance.md).
#pragma once

#include <filesystem>
#include <string>

namespace flapsim::view {

struct ViewRequest {
  std::filesystem::path case_file;  // empty: the script's case, else the shipped manduca_forced.toml
  int port = 8765;
  std::string host = "127.0.0.1";
  std::string size = "1280x720";
  std::string gl = "auto";
  std::filesystem::path output_dir;  // default: out/<case name>; with a script out/<script name>
  std::filesystem::path script;
  bool video = false;     // with --script: also OUTPUT/<script name>.mp4
  int bench_latency = 0;  // events to time; 0: serve
  bool quiet = false;     // with --script: no progress
};

// Serves until SIGINT or SIGTERM (exit 0), or replays the script (Interrupted by Ctrl-C: nothing written),
// or times the events. Throws InputError for a bad option or case, Unavailable (app/commands.hpp) without
// a GL context or H.264 encoder.
int run_view(const ViewRequest& request);

}  // namespace flapsim::view
