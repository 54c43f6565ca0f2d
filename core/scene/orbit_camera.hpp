// A perspective camera on an orbit (azimuth, elevation, distance) about what it frames, pulled in until
// the framed points just fill its viewport: the points, not their bounding box, so a wing swept through
// a beat fills the view instead of the box's far corners.
#pragma once

#include <vector>

#include "core/output/view_spec.hpp"
#include "core/scene/scene.hpp"

namespace flapsim::scene {

// The points a camera must keep in view.
struct Framing {
  std::vector<Vec3> points;

  Framing() = default;
  Framing(const Bounds& box);  // its eight corners (fewer when it is flat or a point)
  void add(const Vec3& p) { points.push_back(p); }
  void add(const Framing& other) { points.insert(points.end(), other.points.begin(), other.points.end()); }
  bool empty() const { return points.empty(); }
  Bounds bounds() const;
};

// Looks from the orbit's direction (azimuth 0 from ahead, -x; elevation positive from above) with a
// vertical field of view of 0.6 rad and the horizontal one from `aspect` (the image's) and the viewport.
// The target is set so that the framed points' widest extents leave equal margins left and right, top and
// bottom, and the distance is the smallest that keeps every point in view, times 1.04 and the orbit's
// distance. Empty framing: looks at the origin from 1 m.
Camera orbit_camera(const CameraOrbit& orbit, const Framing& framing, double aspect, const Viewport& viewport);

}  // namespace flapsim::scene
