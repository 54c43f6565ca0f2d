#include "render/plot/plot_font.hpp"

#include <cairo-ft.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <filesystem>

namespace flapsim::plot {
namespace {

std::string freetype_error(FT_Error error) {
  const char* text = FT_Error_String(error);
  return text ? text : "FreeType error " + std::to_string(error);
}

cairo_font_face_t* load_face() {
  if (!std::filesystem::exists(font_path()))
    throw FontUnavailable(std::string("the plots' font ") + font_path() +
                          " is missing; it comes with Debian's fonts-dejavu-core");
  FT_Library library = nullptr;
  if (const FT_Error e = FT_Init_FreeType(&library))
    throw FontUnavailable("FreeType cannot start: " + freetype_error(e));
  FT_Face face = nullptr;
  if (const FT_Error e = FT_New_Face(library, font_path(), 0, &face)) {
    FT_Done_FreeType(library);
    throw FontUnavailable(std::string("the plots' font ") + font_path() + " cannot be read (" + freetype_error(e) +
                          "); it comes with Debian's fonts-dejavu-core");
  }
  cairo_font_face_t* cairo_face = cairo_ft_font_face_create_for_ft_face(face, 0);
  if (cairo_font_face_status(cairo_face) != CAIRO_STATUS_SUCCESS)
    throw FontUnavailable(std::string("Cairo cannot use the font ") + font_path());
  return cairo_face;
}

}  // namespace

const char* font_path() { return FLAPSIM_PLOT_FONT; }

cairo_font_face_t* font_face() {
  // Kept for the process, with its FreeType face and library: Cairo's font caches refer to them.
  static cairo_font_face_t* const face = load_face();
  return face;
}

void set_font(cairo_t* cr, double size) {
  cairo_set_font_face(cr, font_face());
  cairo_set_font_size(cr, size);
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_antialias(options, CAIRO_ANTIALIAS_GRAY);
  cairo_set_font_options(cr, options);
  cairo_font_options_destroy(options);
}

}  // namespace flapsim::plot
