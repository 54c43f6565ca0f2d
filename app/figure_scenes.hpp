// The scene builders of the registered figures, each in its own app/figure_<name>.cpp: they load the
// shipped model, kinematics or cases and hand the data to the figure's builder in core/scene/.
#pragma once

#include "app/figure.hpp"
#include "core/scene/scene.hpp"

namespace flapsim::app {

scene::Scene mesh_figure(const FigureOptions& options);    // app/figure_mesh.cpp
scene::Scene modes_figure(const FigureOptions& options);   // app/figure_modes.cpp
scene::Scene roots_figure(const FigureOptions& options);   // app/figure_roots.cpp
scene::Scene wake_figure(const FigureOptions& options);    // app/figure_wake.cpp
scene::Scene forces_figure(const FigureOptions& options);  // app/figure_forces.cpp

}  // namespace flapsim::app
