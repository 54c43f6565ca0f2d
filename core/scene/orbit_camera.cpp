#include "core/scene/orbit_camera.hpp"

#include <algorithm>
#include <cmath>

namespace flapsim::scene {
namespace {

constexpr double kFovY = 0.6;     // rad
constexpr double kMargin = 1.04;  // the distance beyond the tightest fit

// The points relative to the framing's centre in the camera's axes: along the view towards the eye (e),
// right (r) and up (u).
struct ViewCoordinates {
  std::vector<double> e, r, u;
};

// The offset s of the target along one image axis (the points' coordinates `w` on it) for an eye at
// `distance`: where the farthest point either side is equally far out of the centre,
// max (w - s) / (distance - e) = max (s - w) / (distance - e), found by bisection (the left side falls as s
// grows, the right rises).
double centred_offset(const std::vector<double>& w, const std::vector<double>& e, double distance) {
  double lo = *std::min_element(w.begin(), w.end()), hi = *std::max_element(w.begin(), w.end());
  for (int k = 0; k < 50 && hi - lo > 1e-12 * (1 + std::abs(hi)); ++k) {
    const double s = 0.5 * (lo + hi);
    double right = -INFINITY, left = -INFINITY;
    for (std::size_t i = 0; i < w.size(); ++i) {
      const double depth = distance - e[i];
      right = std::max(right, (w[i] - s) / depth);
      left = std::max(left, (s - w[i]) / depth);
    }
    (right > left ? lo : hi) = s;
  }
  return 0.5 * (lo + hi);
}

// The smallest eye distance keeping every point within the half angle atan(t) of one image axis, the target
// offset at its best along it: a point needs distance >= e + |w - s| / t, and the best offset s balances
// the largest e + w / t against the largest e - w / t.
double tightest_fit(const std::vector<double>& w, const std::vector<double>& e, double t) {
  double plus = -INFINITY, minus = -INFINITY;
  for (std::size_t i = 0; i < w.size(); ++i)
    plus = std::max(plus, e[i] + w[i] / t), minus = std::max(minus, e[i] - w[i] / t);
  return 0.5 * (plus + minus);
}

}  // namespace

Framing::Framing(const Bounds& box) {
  if (box.empty()) return;
  for (int k = 0; k < 8; ++k) {
    const Vec3 p(k & 1 ? box.hi.x() : box.lo.x(), k & 2 ? box.hi.y() : box.lo.y(), k & 4 ? box.hi.z() : box.lo.z());
    if (std::find(points.begin(), points.end(), p) == points.end()) points.push_back(p);
  }
}

Bounds Framing::bounds() const {
  Bounds b;
  for (const Vec3& p : points) b.add(p);
  return b;
}

Camera orbit_camera(const CameraOrbit& orbit, const Framing& framing, double aspect, const Viewport& viewport) {
  Camera c;
  c.projection = Projection::Perspective;
  c.fov_y = kFovY;
  c.viewport = viewport;
  const double ce = std::cos(orbit.elevation), se = std::sin(orbit.elevation);
  const double ca = std::cos(orbit.azimuth), sa = std::sin(orbit.azimuth);
  const Vec3 to_eye(-ce * ca, ce * sa, se);
  // Looking straight down (or up) the up vector is the moth's forward direction (-x at azimuth 0).
  c.up = std::abs(ce) < 1e-6 ? Vec3(-ca, sa, 0) : Vec3::UnitZ();
  const Vec3 right = (-to_eye).cross(c.up).normalized(), up = right.cross(-to_eye);
  const double tan_y = std::tan(0.5 * c.fov_y);
  const double tan_x = tan_y * aspect * (viewport.right - viewport.left) / (viewport.bottom - viewport.top);
  if (framing.empty()) {
    c.target = Vec3::Zero();
    c.eye = orbit.distance * to_eye;
    return c;
  }
  const Vec3 centre = framing.bounds().centre();
  ViewCoordinates v;
  for (const Vec3& p : framing.points) {
    const Vec3 d = p - centre;
    v.e.push_back(d.dot(to_eye)), v.r.push_back(d.dot(right)), v.u.push_back(d.dot(up));
  }
  const double nearest = *std::max_element(v.e.begin(), v.e.end());  // towards the eye
  const double fit = std::max({tightest_fit(v.r, v.e, tan_x), tightest_fit(v.u, v.e, tan_y), nearest + 1e-9});
  const double distance = kMargin * orbit.distance * fit;
  // Centred at the distance drawn from, unless the orbit has moved the eye in among the points.
  const double centring = distance > nearest ? distance : fit;
  c.target = centre + centred_offset(v.r, v.e, centring) * right + centred_offset(v.u, v.e, centring) * up;
  c.eye = c.target + distance * to_eye;
  return c;
}

}  // namespace flapsim::scene
