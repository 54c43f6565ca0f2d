// Draws a laid-out plot figure on a Cairo context, the layers of plot_layers.hpp asked for.
#pragma once

#include <cairo.h>

#include "render/plot/plot_layers.hpp"
#include "render/plot/plot_layout.hpp"

namespace flapsim::plot {

// `pixel_grid`: a raster surface in pixels, whose axis-parallel lines are snapped to whole pixels so
// they are crisp; vector surfaces draw them where they are.
void paint_figure(cairo_t* cr, const FigureLayout& layout, unsigned layers, bool pixel_grid);

}  // namespace flapsim::plot
