// The builders of the registered figures, each in its own app/figure_<name>.cpp with the check of what
// it needs of a source: they load the shipped model, kinematics or cases, or take the source's case or
// run (app/figure.hpp), run what needs running (through the run loop, core/case/case_run.hpp) and hand
// the data to the figure's builder in core/scene/ (a 3-D scene, or a 2-D plot).
#pragma once

#include <filesystem>
#include <string>

#include "app/figure.hpp"
#include "core/case/case_spec.hpp"
#include "core/scene/plot_figure.hpp"
#include "core/scene/scene.hpp"

namespace flapsim::app {

scene::Scene mesh_figure(const FigureOptions& options);          // app/figure_mesh.cpp
scene::Scene modes_figure(const FigureOptions& options);         // app/figure_modes.cpp
scene::PlotFigure roots_figure(const FigureOptions& options);    // app/figure_roots.cpp
scene::Scene wake_figure(const FigureOptions& options);          // app/figure_wake.cpp
scene::PlotFigure forces_figure(const FigureOptions& options);   // app/figure_forces.cpp

// Why each cannot be drawn of `source`; "" if it can (FigureEntry::unavailable).
std::string mesh_unavailable(const FigureSource& source);
std::string modes_unavailable(const FigureSource& source);
std::string roots_unavailable(const FigureSource& source);
std::string wake_unavailable(const FigureSource& source);
std::string forces_unavailable(const FigureSource& source);

// The wing model a case names: its [structure] model (the moth's when it names none), else the [wing]
// model of a moth planform; empty if neither (app/figure_mesh.cpp).
std::filesystem::path case_wing_model(const CaseSpec& spec);

// The wake figure of a periodic case, run for one beat (steps round(T / dt) + 1, the last at t = T), for an
// image of width_px x height_px; a progress bar unless `quiet`. Throws InputError naming the case file if
// its motion is not periodic, NumericalError from the run.
scene::Scene wake_figure_scene(const CaseSpec& spec, int width_px, int height_px, bool quiet = true);

}  // namespace flapsim::app
