// `flapsim modes --animate K`: mode K oscillating, drawn into DIR/mode_K/ as PNG frames and DIR/mode_K.mp4
// (DIR/modes.png, the figure of the modes found, is app/draw/modes_plot.hpp's). The oscillation is shown
// slowed down: one period of the mode lasts `frames_per_period` frames, whatever its frequency (the panel
// names it).
#pragma once

#include <filesystem>
#include <string>

#include "core/case/modes_job.hpp"

namespace flapsim::app {

struct ModeAnimation {
  int mode = 1;                    // 1-based, as in modes.csv
  int periods = 2;                 // of the mode's oscillation
  int frames_per_period = 30;
  int fps = 30;
  std::string size = "1280x720";  // WIDTHxHEIGHT, even for the video
  std::string gl = "auto";
  bool quiet = false;             // no progress
};

// Throws InputError for a bad option (checked before any drawing: the mode number against the modes
// found, an odd size) and Unavailable when there is no renderer, GL context or H.264 encoder. Writes
// through `dir`'s StagedOutput, so an interrupted animation leaves nothing. Returns the frames drawn.
int animate_mode(const ModesResult& result, const ModeAnimation& animation, const std::filesystem::path& dir);

// Checks the options against the number of modes that will be found (before the modal analysis runs).
void check_mode_animation(const ModeAnimation& animation, int modes);

}  // namespace flapsim::app
