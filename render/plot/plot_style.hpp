// The look of every plot: sizes at the 640 x 360 reference canvas (multiplied by the layout's scale) and
// colours. Shared by the layout, which leaves room for them, and the painter, which draws them.
#pragma once

#include "core/scene/scene.hpp"

namespace flapsim::plot::style {

// Font sizes.
constexpr double title_size = 12.5, label_size = 10.5, tick_size = 9.5, legend_size = 10.0;
// Space: around the canvas, under the title, between a plot's label and its box, between stacked plots
// (below the upper one's ticks), above the x label.
constexpr double pad = 10, title_gap = 8, header_gap = 4, plot_gap = 7, label_gap = 5;
// Ticks, outwards from the box: majors, minors, and the gap to their labels; y labels at least this far
// apart (times the tick font size), x labels at least this far apart (reference units).
constexpr double major_tick = 4, minor_tick = 2.2, tick_gap = 3, y_tick_pitch = 1.6, x_label_spacing = 14;
// The legend: the sample line, the gap to its text, the frame's inner margin, the row height, the gap to
// the plots, the gap between entries in a row above the plots, and how much of the width it may take
// on their right.
constexpr double legend_sample = 26, legend_text_gap = 6, legend_inner = 6, legend_row = 15, legend_gap = 14,
                 legend_entry_gap = 16, legend_max_width_fraction = 0.3;
// Line widths.
constexpr double frame_width = 0.8, tick_width = 0.8, grid_width = 0.6, zero_width = 0.8, legend_frame_width = 0.6;
// Dashes of a series, multiplied by the scale: on, off. A dotted line is round dots (length 0) this far apart.
constexpr double dash_on = 6, dash_off = 3.5, dot_pitch = 3;

constexpr scene::Colour background{1, 1, 1, 1};
constexpr scene::Colour text{0.1f, 0.1f, 0.1f, 1};
constexpr scene::Colour frame{0.2f, 0.2f, 0.2f, 1};
constexpr scene::Colour grid{0.87f, 0.87f, 0.87f, 1};
constexpr scene::Colour zero_line{0.55f, 0.55f, 0.55f, 1};
constexpr scene::Colour band{0.91f, 0.92f, 0.95f, 1};
constexpr scene::Colour legend_frame{0.7f, 0.7f, 0.7f, 1};

}  // namespace flapsim::plot::style
