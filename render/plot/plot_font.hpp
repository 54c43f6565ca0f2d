// The plots' one font: DejaVu Sans from a fixed file (FLAPSIM_PLOT_FONT, Debian's fonts-dejavu-core),
// loaded with FreeType, never looked up by name, so the same text gives the same pixels on every machine
// with that package. Text is laid out unhinted (outlines and advances scale exactly with the size), so a
// layout measured once holds for PNG, SVG and PDF alike.
#pragma once

#include <cairo.h>

#include <stdexcept>
#include <string>

namespace flapsim::plot {

// The font file is missing or unreadable: a capability missing from this machine, not bad input.
struct FontUnavailable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The font file's path.
const char* font_path();

// The font face, loaded on first use and kept for the process; throws FontUnavailable naming the file
// and the Debian package. The face belongs to this module (do not destroy it).
cairo_font_face_t* font_face();

// Selects the face at `size` (device units) on `cr` with unhinted metrics and greyscale anti-aliasing.
void set_font(cairo_t* cr, double size);

}  // namespace flapsim::plot
