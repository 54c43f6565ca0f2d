#include "core/scene/colour_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace flapsim::scene {
namespace {

constexpr Colour rgb(int r, int g, int b) { return {r / 255.0f, g / 255.0f, b / 255.0f, 1.0f}; }

// ColorBrewer RdBu, 5 classes (Brewer, colorbrewer2.org), from blue (negative) to red (positive).
const std::vector<Colour>& blue_white_red() {
  static const std::vector<Colour> stops = {rgb(33, 102, 172), rgb(103, 169, 207), rgb(247, 247, 247),
                                            rgb(239, 138, 98), rgb(178, 24, 43)};
  return stops;
}

// Viridis (van der Walt & Smith, matplotlib) sampled at 0, 1/4, 1/2, 3/4, 1.
const std::vector<Colour>& viridis() {
  static const std::vector<Colour> stops = {rgb(68, 1, 84), rgb(59, 82, 139), rgb(33, 145, 140), rgb(94, 201, 98),
                                            rgb(253, 231, 37)};
  return stops;
}

float mix(float a, float b, double s) { return static_cast<float>(a + (b - a) * s); }

}  // namespace

ColourMap::ColourMap(ColourRange range, std::vector<Colour> stops) : range_(range), stops_(std::move(stops)) {}

ColourMap ColourMap::diverging(double limit) {
  const double l = limit > 0 ? limit : 1.0;
  return ColourMap({-l, l}, blue_white_red());
}

ColourMap ColourMap::sequential(double lo, double hi) {
  if (!(lo < hi)) throw std::invalid_argument("ColourMap::sequential: lo must be below hi");
  return ColourMap({lo, hi}, viridis());
}

ColourMap ColourMap::bright(double lo, double hi) {
  if (!(lo < hi)) throw std::invalid_argument("ColourMap::bright: lo must be below hi");
  return ColourMap({lo, hi}, {viridis().begin() + 1, viridis().end()});
}

ColourMap ColourMap::for_range(const ColourRange& range) {
  if (range.lo < 0 && range.hi > 0) return diverging(std::max(-range.lo, range.hi));
  if (range.lo < range.hi) return sequential(range.lo, range.hi);
  return diverging(std::abs(range.lo));
}

Colour ColourMap::operator()(double value) const {
  const double s = std::isnan(value) ? 0.0 : std::clamp((value - range_.lo) / (range_.hi - range_.lo), 0.0, 1.0);
  const double at = s * static_cast<double>(stops_.size() - 1);
  const std::size_t k = std::min(static_cast<std::size_t>(at), stops_.size() - 2);
  const double f = at - static_cast<double>(k);
  const Colour& a = stops_[k];
  const Colour& b = stops_[k + 1];
  return {mix(a.r, b.r, f), mix(a.g, b.g, f), mix(a.b, b.b, f), 1.0f};
}

ColourBar ColourMap::bar(const std::string& title) const { return {title, range_.lo, range_.hi, stops_}; }

}  // namespace flapsim::scene
