// A wing planform in wing axes {a}: x chordwise (aft positive), y spanwise from the root (y = 0).
// The outline is a closed polygon; at every span station between root and tip it must cross the station
// exactly twice (a leading and a trailing edge), which holds for every insect and engineering planform
// the tool targets.
#pragma once

#include <string>
#include <vector>

#include "core/common/types.hpp"

namespace flapsim {

inline constexpr std::size_t kMaxOutlinePoints = 10'000;  // the self-intersection check is quadratic

class Planform {
 public:
  // Checks the outline: 3 to kMaxOutlinePoints finite points, no self-intersection, root edge on y = 0, all
  // y >= 0, and every station 0 < y < span crossed exactly twice (no edge doubles back along the span).
  // Throws InputError naming `source` (the file the outline came from, or a description) and, when
  // `source_lines` gives each point's line in that file, the line of the point at fault.
  Planform(std::vector<Vec2> outline, const std::string& source, const std::vector<int>& source_lines = {});

  static Planform rectangle(double span, double chord);  // leading edge on x = 0
  // Half ellipse: chord c(y) = root_chord sqrt(1 - (y/span)^2), quarter-chord line straight on x = c0/4.
  static Planform ellipse(double span, double root_chord, int points_per_side = 64);

  const std::vector<Vec2>& outline() const { return outline_; }  // counter-clockwise, closed implicitly
  double span() const { return span_; }                          // tip y: the wing radius of Table 2
  double area() const;                                           // polygon area, m^2
  double leading_edge_x(double y) const;                         // smallest x on the outline at station y
  double trailing_edge_x(double y) const;                        // largest x on the outline at station y
  double chord(double y) const { return trailing_edge_x(y) - leading_edge_x(y); }
  bool contains(const Vec2& p) const;                            // point in polygon (boundary counts)

 private:
  std::vector<Vec2> outline_;
  double span_ = 0.0;
};

}  // namespace flapsim
