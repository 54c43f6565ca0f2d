// The builders of the registered figures, each in its own app/figure_<name>.cpp: they load the shipped
// model, kinematics or cases, run what needs running (through the run loop, core/case/case_run.hpp) and
// hand the data to the figure's builder in core/scene/ (a 3-D scene, or a 2-D plot).
#pragma once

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

// The wake figure of a periodic case, run for one beat (steps round(T / dt) + 1, the last at t = T), for an
// image of width_px x height_px. Throws InputError naming the case file if its motion is not periodic,
// NumericalError from the run.
scene::Scene wake_figure_scene(const CaseSpec& spec, int width_px, int height_px);

}  // namespace flapsim::app
