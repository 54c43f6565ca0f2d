#include "render/ui_fonts.hpp"

#include <imgui.h>

#include <filesystem>

namespace flapsim::render {
namespace {

// Pairs of first and last code points, ending with 0 (ImGui's glyph-range format); kept for the atlas's life.
constexpr ImWchar kGlyphRanges[] = {
    0x0020, 0x00FF,  // Basic Latin and Latin-1: ° ² ³ ± × µ ·
    0x0391, 0x03C9,  // Greek capitals and small letters
    0x2010, 0x2027,  // dashes, quotes, bullet, ellipsis
    0x2070, 0x209F,  // superscript and subscript digits and signs
    0x2190, 0x2193,  // arrows ← ↑ → ↓
    0x2212, 0x2212,  // minus sign
    0x2248, 0x2248,  // ≈
    0x2264, 0x2265,  // ≤ ≥
    0,
};

ImFont* add_font(ImFontAtlas& atlas, const char* path, float size_px) {
  if (!std::filesystem::is_regular_file(path))
    throw FontUnavailable(std::string("the overlay's font ") + path +
                          " is missing; it comes with Debian's fonts-dejavu-core");
  ImFontConfig config;
  // Horizontal oversampling sharpens small text; at large sizes it only costs atlas memory.
  config.OversampleH = size_px < 20 ? 2 : 1;
  config.OversampleV = 1;
  ImFont* font = atlas.AddFontFromFileTTF(path, size_px, &config, kGlyphRanges);
  if (!font) throw FontUnavailable(std::string("the overlay's font ") + path + " cannot be read as TrueType");
  return font;
}

}  // namespace

const char* sans_font_path() { return FLAPSIM_FONT_SANS; }
const char* mono_font_path() { return FLAPSIM_FONT_MONO; }

UiFonts add_ui_fonts(ImFontAtlas& atlas, float size_px) {
  UiFonts fonts;
  fonts.text = add_font(atlas, sans_font_path(), size_px);
  fonts.mono = add_font(atlas, mono_font_path(), size_px);
  return fonts;
}

}  // namespace flapsim::render
