// Writing a plot figure (core/scene/plot_figure.hpp) as PNG, SVG or PDF with Cairo, and drawing it into
// an RGBA image. PNG sizes are in pixels, SVG and PDF sizes in points (1/72 in); the text and lines
// follow the size (render/plot/plot_layout.hpp), so a figure looks the same at every size of one aspect.
// The same figure and size give the same bytes: a fixed font file, no dates, ids numbered per file.
#pragma once

#include <filesystem>
#include <string>

#include "core/scene/plot_figure.hpp"
#include "render/image.hpp"
#include "render/plot/plot_layers.hpp"

namespace flapsim::plot {

enum class PlotFormat { Png, Svg, Pdf };

// "png", "svg" or "pdf"; anything else is an InputError naming `option`.
PlotFormat parse_plot_format(const std::string& text, const std::string& option);
// The file name extension, without the dot.
const char* extension(PlotFormat format);

// Writes `figure` into `path` (InputError naming it when it cannot be written; FontUnavailable without
// the font). PNG: width x height pixels, rounded; SVG and PDF: width x height points, the figure's title
// as the document's title and every text of it in the SVG's <desc> (Cairo draws text as outlines there).
void write_plot(const scene::PlotFigure& figure, const std::filesystem::path& path, PlotFormat format, double width,
                double height);

// The pixels write_plot writes as PNG, the `layers` of plot_layers.hpp only (on transparent black when
// the background is left out). Image is the plain RGBA struct of render/image.hpp (no GL).
render::Image plot_image(const scene::PlotFigure& figure, int width, int height, unsigned layers = kAllLayers);

}  // namespace flapsim::plot
