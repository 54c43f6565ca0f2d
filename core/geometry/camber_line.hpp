// A wing section's mean (camber) line: z/c as a function of x/c on [0, 1], on the chord at both ends
// (z/c = 0 at x/c = 0 and 1), positive toward the wing's upper (+z_a) side.
#pragma once

#include <string>
#include <vector>

#include "core/common/types.hpp"

namespace flapsim {

class CamberLine {
 public:
  CamberLine() = default;  // flat: z/c = 0

  // A NACA 4-digit mean line by name, "naca2412" (any case): maximum camber m = 2 %, at p = 40 % of the
  // chord; the thickness digits are not used. z/c = m/p^2 (2 p x - x^2) ahead of p, m/(1-p)^2 ((1 - 2p) +
  // 2 p x - x^2) behind it (Jacobs, Ward & Pinkerton 1933, NACA Report 460). InputError naming `source` for any
  // other name, or a cambered one (m > 0) with p = 0.
  static CamberLine naca(const std::string& name, const std::string& source);

  // A table of (x/c, z/c), linear between points: x/c strictly increasing from 0 to 1, z/c = 0 at both
  // ends, every value finite. InputError naming `source` and the offending point otherwise.
  static CamberLine table(std::vector<Vec2> points, const std::string& source);

  bool flat() const { return m_ == 0 && points_.empty(); }
  double z(double x) const;      // z/c at x/c in [0, 1]
  double slope(double x) const;  // d(z/c)/d(x/c); at a table point or at p, the slope behind it

 private:
  double m_ = 0, p_ = 0;       // NACA maximum camber and its position (both as fractions of the chord)
  std::vector<Vec2> points_;   // table, (x/c, z/c)
};

}  // namespace flapsim
