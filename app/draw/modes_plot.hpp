// DIR/modes.png for `flapsim modes`: the first four modes of the model it was given, after the paper's
// Fig. 3 (core/scene/modes_figure.hpp's modes_figure_scene, as `flapsim figure modes` draws the moth's).
#pragma once

#include <filesystem>
#include <string>

#include "core/case/modes_job.hpp"

namespace flapsim::app {

struct ModesPlotOptions {
  int width = 1280, height = 720;  // pixels
  std::string gl = "auto";         // osmesa, egl or auto
};

// Draws the result's first four modes (fewer if fewer were found) into `png`. Throws Unavailable
// (app/commands.hpp) when this build has no renderer or no GL context can be made.
void write_modes_plot(const std::filesystem::path& png, const ModesResult& result, const ModesPlotOptions& options = {});

}  // namespace flapsim::app
