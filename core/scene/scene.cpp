#include "core/scene/scene.hpp"

#include <algorithm>

namespace flapsim::scene {

double ui_scale(int width, int height) { return std::max(1.0, std::min(width / 640.0, height / 360.0)); }

void Bounds::add(const Vec3& p) {
  if (empty()) {
    lo = hi = p;
    return;
  }
  lo = lo.cwiseMin(p);
  hi = hi.cwiseMax(p);
}

void Bounds::add(const Bounds& b) {
  if (b.empty()) return;
  add(b.lo);
  add(b.hi);
}

Bounds triangle_bounds(const Scene& scene) {
  Bounds b;
  for (const Vertex& v : scene.triangles) b.add(v.position);
  return b;
}

Bounds segment_bounds(const Scene& scene) {
  Bounds b;
  for (const Segment& s : scene.segments) {
    b.add(s.from);
    b.add(s.to);
  }
  return b;
}

Bounds point_bounds(const Scene& scene) {
  Bounds b;
  for (const Point& p : scene.points) b.add(p.position);
  return b;
}

Bounds sphere_bounds(const Scene& scene) {
  Bounds b;
  for (const Sphere& s : scene.spheres) {
    const Vec3 r = Vec3::Constant(s.radius);
    b.add(s.centre - r);
    b.add(s.centre + r);
  }
  return b;
}

Bounds scene_bounds(const Scene& scene) {
  Bounds b = triangle_bounds(scene);
  b.add(segment_bounds(scene));
  b.add(point_bounds(scene));
  b.add(sphere_bounds(scene));
  for (const Label& l : scene.labels) b.add(l.anchor);
  return b;
}

void add_triangle(Scene& scene, const Vec3& a, const Vec3& b, const Vec3& c, const Colour& colour) {
  const Vec3 n = (b - a).cross(c - a);
  const double norm = n.norm();
  const Vec3 normal = norm > 0 ? Vec3(n / norm) : Vec3(0, 0, 1);
  for (const Vec3* p : {&a, &b, &c}) scene.triangles.push_back({*p, normal, colour});
}

void add_quad(Scene& scene, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Colour& colour) {
  add_triangle(scene, a, b, c, colour);
  add_triangle(scene, a, c, d, colour);
}

void add_arrow(Scene& scene, const Vec3& from, const Vec3& to, const Colour& colour, float width_px,
               const Vec3& head_normal) {
  const Vec3 along = to - from;
  Vec3 side = head_normal.cross(along);
  if (side.norm() < 1e-9 * along.norm()) side = Vec3(head_normal.y(), head_normal.z(), head_normal.x()).cross(along);
  if (side.norm() > 0) side *= along.norm() / side.norm();
  scene.segments.push_back({from, to, colour, width_px});
  for (double s : {-1.0, 1.0}) scene.segments.push_back({to, to - 0.25 * along + 0.15 * s * side, colour, width_px});
}

}  // namespace flapsim::scene
