// Drawing one figure into DIR/NAME.png: shared by `flapsim figure` and the main job.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace flapsim::app {

struct FigureRequest {
  std::string name = "mesh";
  std::filesystem::path output_dir = "flapsim-out";
  std::string size = "1280x720";  // WIDTHxHEIGHT, pixels
  std::string gl = "auto";        // osmesa, egl or auto
  std::string lattice = "8x16";   // NCxNS: chordwise x spanwise panels
};

const std::vector<std::string>& figure_names();

// "<a>x<b>": an image's width and height or a lattice's chordwise and spanwise panels.
struct Dimensions {
  int first, second;
};
// Throws InputError "<option>: expected <form> ..." unless `text` is "<a>x<b>" with a, b positive integers.
Dimensions parse_dimensions(const std::string& text, const std::string& option, const std::string& form);

// Checks every option first (InputError naming it), then draws the figure through a StagedOutput (so a
// failure leaves nothing half-written) and prints the image's path. Returns the exit status:
// kExitUnavailable, with one line saying why, when this build has no renderer or no GL context can be made.
int draw_figure(const FigureRequest& request);

}  // namespace flapsim::app
