// The overlay's type: DejaVu Sans for text and DejaVu Sans Mono for numbers that change from frame to
// frame (the time), both read from fixed files of Debian's fonts-dejavu-core (FLAPSIM_FONT_SANS,
// FLAPSIM_FONT_MONO; never looked up by name, so the same text gives the same pixels on every machine with
// that package) and rasterised anti-aliased by Dear ImGui's stb_truetype at the size asked, with the glyphs
// the figures use: Latin-1 (°, ², ³, ±, ×, µ), Greek, super- and subscript digits, dashes, arrows, the
// minus sign, ≈, ≤ and ≥.
#pragma once

#include <string>

#include "render/gl_context.hpp"

struct ImFont;
struct ImFontAtlas;

namespace flapsim::render {

// A font file is missing or unreadable. A GlUnavailable, so that it is reported where a missing GL is
// (exit status 4): the renderer cannot draw its text without it.
class FontUnavailable : public GlUnavailable {
 public:
  explicit FontUnavailable(const std::string& message) : GlUnavailable(message) {}
};

struct UiFonts {
  ImFont* text = nullptr;  // DejaVu Sans, the atlas's default
  ImFont* mono = nullptr;  // DejaVu Sans Mono
};

const char* sans_font_path();
const char* mono_font_path();

// Adds both fonts at `size_px` to `atlas` (which owns them); throws FontUnavailable naming a missing file
// and the package it comes with.
UiFonts add_ui_fonts(ImFontAtlas& atlas, float size_px);

}  // namespace flapsim::render
