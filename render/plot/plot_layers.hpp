// The layers of a drawn plot, as bits of a mask: a test draws the text alone and the rest alone and sees
// that they never meet.
#pragma once

namespace flapsim::plot {

// Axes: the boxes' frames and ticks; Grid: the grid and zero lines;
// Legend: its frame and samples (its texts are Text).
enum Layer : unsigned {
  kBackground = 1u << 0,
  kBands = 1u << 1,
  kGrid = 1u << 2,
  kCurves = 1u << 3,
  kAxes = 1u << 4,
  kLegend = 1u << 5,
  kText = 1u << 6,
  kAllLayers = (1u << 7) - 1,
};

}  // namespace flapsim::plot
