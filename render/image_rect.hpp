// A rectangle in image pixels (or a plot canvas's device units), x right and y down from the top-left
// corner: [left, right] x [top, bottom]. What the overlay's label placer and the plot layout measure.
#pragma once

namespace flapsim::render {

struct ImageRect {
  double left = 0, top = 0, right = 0, bottom = 0;

  double width() const { return right - left; }
  double height() const { return bottom - top; }
  // Whether the two share more than an edge.
  bool overlaps(const ImageRect& o) const {
    return left < o.right && o.left < right && top < o.bottom && o.top < bottom;
  }
  bool contains(const ImageRect& o) const {
    return o.left >= left && o.right <= right && o.top >= top && o.bottom <= bottom;
  }
  ImageRect grown(double by) const { return {left - by, top - by, right + by, bottom + by}; }
};

}  // namespace flapsim::render
