// `flapsim figures -o DIR`: every registered figure into DIR/NAME.png, a progress line each, then
// DIR/contact_sheet.png (app/draw/figure_images.cpp).
#include "app/commands.hpp"
#include "app/figure.hpp"

namespace flapsim::app {

void register_figures_command(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("figures", "Draw every figure (the paper's set) and a contact sheet into DIR");
  static FiguresRequest request;
  cmd->add_option("-o,--output", request.output_dir, "Output directory")->capture_default_str();
  cmd->add_option("--size", request.size, "Image size WIDTHxHEIGHT in pixels")->capture_default_str();
  cmd->add_option("--gl", request.gl, "OpenGL backend: osmesa, egl or auto (OSMesa, then EGL)")->capture_default_str();
  cmd->add_option("--lattice", request.lattice, "Aerodynamic lattice of the mesh figure, NCxNS")->capture_default_str();
  cmd->callback([&action] { action = [] { return draw_figures(request); }; });
}

}  // namespace flapsim::app
