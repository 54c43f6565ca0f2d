// A contact sheet: every figure of a set as a thumbnail in a grid, each named underneath. The grid's
// frames and names are a scene (so the overlay's font draws the text); the thumbnails, box-filtered down
// from the full images on the CPU, are pasted into the rendered sheet. Deterministic: integer factors,
// integer averages.
#pragma once

#include <string>
#include <vector>

#include "core/scene/scene.hpp"
#include "render/image.hpp"

namespace flapsim::render {

// Where each thumbnail goes on a sheet of the figures' size: columns = ceil(sqrt(n)), rows to fit; each
// thumbnail is its image shrunk by `factor`, the smallest integer that fits it over a name line
// (`name_height` pixels) in its cell, centred horizontally.
struct ContactSheetLayout {
  int width = 0, height = 0;  // of the sheet, pixels
  int columns = 0, rows = 0;
  int factor = 1;
  int thumb_width = 0, thumb_height = 0;
  std::vector<int> x, y;  // top-left corner of thumbnail k, (n)
};

// Throws std::invalid_argument for no images or sizes < 1.
ContactSheetLayout contact_sheet_layout(int count, int width, int height, int name_height);

// Each output pixel the rounded mean of a factor x factor block (a partial block at the right or bottom
// edge is dropped: the result is floor(width / factor) x floor(height / factor)).
Image box_downscale(const Image& image, int factor);

// Copies `source` into `target` with its top-left corner at (x, y), clipped to the target.
void paste(Image& target, const Image& source, int x, int y);

// The sheet's frames (a 1 px grey line around each thumbnail) and names, in pixel coordinates.
scene::Scene contact_sheet_scene(const ContactSheetLayout& layout, const std::vector<std::string>& names);

}  // namespace flapsim::render
