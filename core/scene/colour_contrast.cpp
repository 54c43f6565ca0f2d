#include "core/scene/colour_contrast.hpp"

#include <algorithm>
#include <cmath>

namespace flapsim::scene {
namespace {

// The sRGB transfer function undone (IEC 61966-2-1, as WCAG 2.1 writes it).
double linear(float c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

Colour mixed(const Colour& c, float towards, float t) {
  auto mix = [&](float v) { return v + t * (towards - v); };
  return {mix(c.r), mix(c.g), mix(c.b), c.a};
}

}  // namespace

double relative_luminance(const Colour& c) { return 0.2126 * linear(c.r) + 0.7152 * linear(c.g) + 0.0722 * linear(c.b); }

double contrast_ratio(const Colour& a, const Colour& b) {
  const double la = relative_luminance(a), lb = relative_luminance(b);
  return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

Colour readable_on(const Colour& text, const Colour& background, double min_ratio) {
  if (contrast_ratio(text, background) >= min_ratio) return text;
  const float towards = contrast_ratio({1, 1, 1, 1}, background) >= contrast_ratio({0, 0, 0, 1}, background) ? 1.0f : 0.0f;
  // The contrast grows with t as the text moves away from the background's luminance: bisect on t.
  int lo = 0, hi = 256;
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    (contrast_ratio(mixed(text, towards, mid / 256.0f), background) >= min_ratio ? hi : lo) = mid;
  }
  return mixed(text, towards, hi / 256.0f);
}

}  // namespace flapsim::scene
