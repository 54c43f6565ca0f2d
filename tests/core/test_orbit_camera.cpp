// The orbit camera's framing, checked by projecting the framed points by hand (gluLookAt and gluPerspective
// conventions): every point in view, the binding axis filled but for the 4 % margin of the distance, equal
// margins either side on both axes, and a box framed by its corners.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/scene/orbit_camera.hpp"

using namespace flapsim;
using namespace flapsim::scene;

namespace {

// The points' normalised image coordinates (-1 .. 1 across the viewport) seen by `c` with `aspect`.
struct Extents {
  double left = INFINITY, right = -INFINITY, bottom = INFINITY, top = -INFINITY;
};
Extents project(const Camera& c, const std::vector<Vec3>& points, double aspect) {
  const Vec3 f = (c.target - c.eye).normalized(), s = f.cross(c.up).normalized(), u = s.cross(f);
  const double tan_y = std::tan(0.5 * c.fov_y);
  const double tan_x = tan_y * aspect * (c.viewport.right - c.viewport.left) / (c.viewport.bottom - c.viewport.top);
  Extents e;
  for (const Vec3& p : points) {
    const Vec3 d = p - c.eye;
    const double depth = d.dot(f);
    EXPECT_GT(depth, 0.0);
    const double x = d.dot(s) / (depth * tan_x), y = d.dot(u) / (depth * tan_y);
    e.left = std::min(e.left, x), e.right = std::max(e.right, x), e.bottom = std::min(e.bottom, y),
    e.top = std::max(e.top, y);
  }
  return e;
}

// A wing-like cloud: a long thin plate swept through an arc, off the origin and lopsided.
std::vector<Vec3> swept_plate() {
  std::vector<Vec3> points;
  for (int k = 0; k <= 8; ++k) {
    const double a = -1.0 + 0.25 * k;  // rad about x
    for (double r : {0.0, 0.05})
      for (double x : {0.0, 0.02}) points.emplace_back(0.3 + x, r * std::cos(a), 0.1 + r * std::sin(a));
  }
  points.emplace_back(0.4, 0.01, 0.1);  // one point far aft
  return points;
}

}  // namespace

TEST(OrbitCamera, FillsTheViewportWithEqualMarginsEitherSide) {
  const std::vector<Vec3> points = swept_plate();
  Framing framing;
  for (const Vec3& p : points) framing.add(p);
  for (const auto& [azimuth, elevation] :
       std::vector<std::pair<double, double>>{{0.7, 0.44}, {0.44, -0.52}, {2.0, 0.1}}) {
    const double aspect = 16.0 / 9.0;
    const Viewport viewport{0.0, 0.0, 0.56, 0.75};
    const Camera c = orbit_camera(CameraOrbit{azimuth, elevation, 1.0}, framing, aspect, viewport);
    const Extents e = project(c, points, aspect);
    EXPECT_NEAR(e.left, -e.right, 1e-9) << azimuth;
    EXPECT_NEAR(e.bottom, -e.top, 1e-9) << azimuth;
    const double filled = std::max(e.right, e.top);
    EXPECT_LT(filled, 1.0) << azimuth;
    EXPECT_GT(filled, 0.9) << azimuth;  // the binding axis filled but for the 4 % margin
  }
}

TEST(OrbitCamera, ZoomScalesTheDistanceAndStaysCentred) {
  const std::vector<Vec3> points = swept_plate();
  Framing framing;
  for (const Vec3& p : points) framing.add(p);
  const Camera near = orbit_camera(CameraOrbit{0.7, 0.44, 1.0}, framing, 1.5, {});
  const Camera far = orbit_camera(CameraOrbit{0.7, 0.44, 3.0}, framing, 1.5, {});
  EXPECT_NEAR((far.eye - far.target).norm(), 3.0 * (near.eye - near.target).norm(), 1e-12);
  const Extents e = project(far, points, 1.5);
  EXPECT_NEAR(e.left, -e.right, 1e-9);
  EXPECT_NEAR(e.bottom, -e.top, 1e-9);
}

TEST(OrbitCamera, ABoxIsFramedByItsCorners) {
  Bounds box;
  box.add(Vec3(0, 0, 0));
  box.add(Vec3(1, 2, 3));
  EXPECT_EQ(Framing(box).points.size(), 8u);
  Bounds flat;
  flat.add(Vec3(0, 0, 0));
  flat.add(Vec3(1, 2, 0));
  EXPECT_EQ(Framing(flat).points.size(), 4u);
  EXPECT_TRUE(Framing(Bounds{}).empty());
  const Bounds back = Framing(box).bounds();
  EXPECT_EQ(back.lo, box.lo);
  EXPECT_EQ(back.hi, box.hi);
}
