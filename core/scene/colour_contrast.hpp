// How well a text reads on its background, by WCAG 2.1's measure (success criterion 1.4.3, "Contrast
// (Minimum)", and its definitions of relative luminance and contrast ratio): the ratio (L1 + 0.05) /
// (L2 + 0.05) of the lighter colour's relative luminance to the darker's, 1 for equal colours, 21 for
// black on white; normal text needs at least 4.5 (7 for the enhanced level).
#pragma once

#include "core/scene/scene.hpp"

namespace flapsim::scene {

inline constexpr double kMinTextContrast = 4.5;       // WCAG 2.1, 1.4.3 (level AA, normal text)
inline constexpr double kEnhancedTextContrast = 7.0;  // WCAG 2.1, 1.4.6 (level AAA, normal text)

// 0.2126 R + 0.7152 G + 0.0722 B of the linearised sRGB components; alpha is ignored.
double relative_luminance(const Colour& c);
double contrast_ratio(const Colour& a, const Colour& b);

// `text` itself when it reads on `background` (contrast at least `min_ratio`); else `text` mixed towards
// black or white, whichever the background contrasts with more, by the least fraction (to 1/256) that
// reaches `min_ratio` (or all the way, when even black or white does not). Keeps the hue and the alpha.
Colour readable_on(const Colour& text, const Colour& background, double min_ratio = kMinTextContrast);

}  // namespace flapsim::scene
