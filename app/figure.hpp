// The figure registry and drawing figures into DIR/NAME.png: shared by `flapsim figure`, `flapsim figures`
// and the main job. Each figure is a builder (app/figure_scenes.hpp) registered by one line in
// app/figure.cpp: of a 3-D scene, drawn by the OpenGL renderer, or of a 2-D plot, drawn by Cairo
// (render/plot/) into PNG, SVG or PDF. The drawing is app/draw/figure_images.cpp.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/scene/plot_figure.hpp"
#include "core/scene/scene.hpp"

namespace flapsim::app {

// What the scene builders read from the command line, validated.
struct FigureOptions {
  int lattice_chordwise = 8, lattice_spanwise = 16;  // the mesh figure's aerodynamic lattice
  int width_px = 1280, height_px = 720;              // the image (figures that lay out by pixels)
};

struct FigureEntry {
  std::string name;  // as typed: `flapsim figure NAME`
  std::string what;  // one line: what it shows and the paper's figure number
  // Exactly one of the two.
  std::function<scene::Scene(const FigureOptions&)> scene = {};
  std::function<scene::PlotFigure(const FigureOptions&)> plot = {};
};

// Every figure, in the order `flapsim figures` draws them.
const std::vector<FigureEntry>& figure_registry();
const std::vector<std::string>& figure_names();
// Throws InputError listing the valid names unless `name` is one.
const FigureEntry& find_figure(const std::string& name);

struct FigureRequest {
  std::string name = "mesh";
  std::filesystem::path output_dir = "flapsim-out";
  std::string size = "1280x720";  // WIDTHxHEIGHT, pixels
  std::string gl = "auto";        // osmesa, egl or auto
  std::string lattice = "8x16";   // NCxNS: chordwise x spanwise panels
  std::string format = "png";     // png; svg or pdf for a plot (then --size is in points)
};

// "<a>x<b>": an image's width and height or a lattice's chordwise and spanwise panels.
struct Dimensions {
  int first, second;
};
// Throws InputError "<option>: expected <form> ..." unless `text` is "<a>x<b>" with a, b positive integers.
Dimensions parse_dimensions(const std::string& text, const std::string& option, const std::string& form);
// --size: WIDTHxHEIGHT, each 1 to 8192 (InputError naming --size otherwise).
Dimensions parse_image_size(const std::string& text);
// --lattice: NCxNS; the image size as parsed by parse_image_size.
FigureOptions parse_figure_options(const std::string& lattice, Dimensions size);

// Checks every option first (InputError naming it), then draws the figure into DIR/NAME.FORMAT through a
// StagedOutput (so a failure leaves nothing half-written) and prints its path. Throws Unavailable
// (app/commands.hpp) when this build has no renderer, no GL context can be made for a scene or a plot
// finds no font.
int draw_figure(const FigureRequest& request);

struct FiguresRequest {
  std::filesystem::path output_dir = "flapsim-out";
  std::string size = "1280x720";  // WIDTHxHEIGHT, pixels
  std::string gl = "auto";        // osmesa, egl or auto
  std::string lattice = "8x16";   // the mesh figure's lattice
};

// `flapsim figures`: every registered figure into DIR/NAME.png with a progress line each, then
// DIR/contact_sheet.png, all through one StagedOutput. Throws InputError for a bad option before any work
// and Unavailable when there is no renderer or GL context.
int draw_figures(const FiguresRequest& request);

}  // namespace flapsim::app
