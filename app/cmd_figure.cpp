// `flapsim figure NAME -o DIR`: one figure, DIR/NAME.png (or .svg, .pdf for a plot with --format).
#include "app/commands.hpp"
#include "app/figure.hpp"
#include "core/common/format.hpp"

namespace flapsim::app {

void register_figure_command(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("figure", "Draw one figure into DIR/NAME.png (a plot also as .svg or .pdf)");
  static FigureRequest request;
  cmd->add_option("name", request.name, "Figure name: " + name_list(figure_names()))->required();
  cmd->add_option("-o,--output", request.output_dir, "Output directory")->capture_default_str();
  cmd->add_option("--size", request.size, "Image size WIDTHxHEIGHT in pixels (points for svg and pdf)")
      ->capture_default_str();
  cmd->add_option("--format", request.format, "png, or svg or pdf for a plot (roots, forces)")->capture_default_str();
  cmd->add_option("--gl", request.gl, "OpenGL backend: osmesa, egl or auto (OSMesa, then EGL)")->capture_default_str();
  cmd->add_option("--lattice", request.lattice, "Aerodynamic lattice NCxNS (chordwise x spanwise panels)")
      ->capture_default_str();
  cmd->callback([&action] { action = [] { return draw_figure(request); }; });
}

}  // namespace flapsim::app
