// Colour maps for fields drawn on a scene: value -> Colour, clamped to the map's range, and the colour
// bar that explains it. Stops are evenly spaced over [lo, hi] and interpolated linearly in sRGB.
//   diverging:  ColorBrewer RdBu (5 classes, reversed: blue for negative), white at 0, symmetric about 0,
//               for signed fields (circulation, Delta Cp, deflection).
//   sequential: viridis (5 samples of matplotlib's map), for one-signed fields.
//   bright:     viridis without its darkest quarter (4 samples), for items seen against a dark or a light
//               background alike (the particles of the wake).
#pragma once

#include <string>
#include <vector>

#include "core/scene/scene.hpp"

namespace flapsim::scene {

// A value range [lo, hi], lo < hi.
struct ColourRange {
  double lo = -1, hi = 1;
};

class ColourMap {
 public:
  // Blue-white-red over [-limit, limit]; a limit that is not positive becomes 1 (an all-zero field).
  static ColourMap diverging(double limit);
  // Viridis over [lo, hi]; throws std::invalid_argument unless lo < hi.
  static ColourMap sequential(double lo, double hi);
  static ColourMap bright(double lo, double hi);  // likewise
  // Diverging (symmetric, limit max(|lo|, |hi|)) if the range has values of both signs, else sequential.
  static ColourMap for_range(const ColourRange& range);

  Colour operator()(double value) const;  // clamped to [lo, hi]; NaN gives the colour at lo
  ColourBar bar(const std::string& title) const;
  const ColourRange& range() const { return range_; }

 private:
  ColourMap(ColourRange range, std::vector<Colour> stops);

  ColourRange range_;
  std::vector<Colour> stops_;  // at least 2, evenly spaced from lo to hi
};

}  // namespace flapsim::scene
