// The figure registry and drawing figures into DIR/NAME.png: shared by `flapsim figure`, `flapsim figures`
// and the main job. Each figure is a builder (app/figure_scenes.hpp) registered by one line in
// app/figure.cpp: of a 3-D scene, drawn by the OpenGL renderer, or of a 2-D plot, drawn by Cairo
// (render/plot/) into PNG, SVG or PDF. The drawing is app/draw/figure_images.cpp. A figure is drawn of
// the paper's moth, of a case (--case) or of a finished run (--run, without running anything:
// app/figure_source.cpp).
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/case/case_spec.hpp"
#include "core/scene/plot_figure.hpp"
#include "core/scene/scene.hpp"

namespace flapsim::app {

// What a figure is drawn of. Neither: the paper's shipped Manduca sexta model, kinematics and cases.
struct FigureSource {
  std::optional<CaseSpec> spec;   // --case, or the case a --run was made from
  std::filesystem::path run_dir;  // --run: the run's files (wing_beat.csv, snapshots.bin); empty if none
};

// What the scene builders read from the command line, validated.
struct FigureOptions {
  FigureSource source;
  LatticeSpec lattice{8, 16};                        // the mesh figure's aerodynamic lattice
  int width_px = 1280, height_px = 720;              // the image (figures that lay out by pixels)
  bool quiet = false;                                // no progress of the runs a figure makes
};

struct FigureEntry {
  std::string name;  // as typed: `flapsim figure NAME`
  std::string what;  // one line: what it shows and the paper's figure number
  // Exactly one of the two.
  std::function<scene::Scene(const FigureOptions&)> scene = {};
  std::function<scene::PlotFigure(const FigureOptions&)> plot = {};
  // Why the figure cannot be drawn of `source` ("the case's motion is heave, not root angles"); "" if
  // it can. Asked before any work.
  std::function<std::string(const FigureSource&)> unavailable = {};
};

// Every figure, in the order `flapsim figures` draws them.
const std::vector<FigureEntry>& figure_registry();
const std::vector<std::string>& figure_names();
// Throws InputError listing the valid names unless `name` is one.
const FigureEntry& find_figure(const std::string& name);

// The options `flapsim figures` takes; `flapsim figure` adds the figure's name and file format.
struct FiguresRequest {
  std::filesystem::path output_dir;      // default: out/figures, or out/<case name> of --case or --run
  std::string size = "1280x720";         // WIDTHxHEIGHT, pixels
  std::string gl = "auto";               // osmesa, egl or auto
  std::optional<std::string> lattice;    // NCxNS, the mesh figure's; default: the case's, else 8x16
  std::string case_file;                 // --case
  std::filesystem::path run_dir;         // --run
  bool quiet = false;
};
struct FigureRequest : FiguresRequest {
  std::string name = "mesh";
  std::string format = "png";  // png; svg or pdf for a plot (then --size is in points)
};

// The case and run a request names (app/figure_source.cpp). Throws InputError for a bad case, a
// directory that holds no flapsim run, or a run whose case file cannot be read (give --case as well).
FigureSource figure_source(const FiguresRequest& request);
// Where the figures go: -o, else out/figures for the paper's, out/<case name> for a case's or a run's.
std::filesystem::path figures_output_dir(const FiguresRequest& request, const FigureSource& source);

// "<a>x<b>": an image's width and height or a lattice's chordwise and spanwise panels.
struct Dimensions {
  int first, second;
};
// Throws InputError "<option>: expected <form> ..." unless `text` is "<a>x<b>" with a, b positive integers.
Dimensions parse_dimensions(const std::string& text, const std::string& option, const std::string& form);
// --size: WIDTHxHEIGHT, each 1 to 8192 (InputError naming --size otherwise).
Dimensions parse_image_size(const std::string& text);
// The request's --lattice (else the source case's lattice) and quiet, the image size as parsed by
// parse_image_size.
FigureOptions parse_figure_options(const FiguresRequest& request, FigureSource source, Dimensions size);

// Checks every option first (InputError naming it; a figure that cannot be drawn of the source is one),
// then draws the figure into DIR/NAME.FORMAT through a StagedOutput (so a failure leaves nothing
// half-written) and prints its path. Throws Unavailable (app/commands.hpp) when this build has no
// renderer, no GL context can be made for a scene or a plot finds no font.
int draw_figure(const FigureRequest& request);

// `flapsim figures`: every registered figure that can be drawn of the source into DIR/NAME.png with a
// progress line each (a line saying why for each one skipped), then DIR/contact_sheet.png, all through
// one StagedOutput. Throws InputError for a bad option before any work and Unavailable when there is no
// renderer or GL context.
int draw_figures(const FiguresRequest& request);

}  // namespace flapsim::app
