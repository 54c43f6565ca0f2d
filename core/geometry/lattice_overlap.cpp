#include "core/geometry/lattice_overlap.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Geometry>

namespace flapsim {
namespace {

// A triangle of a panel and which of its sides lie on the lattice's outline (leading or trailing edge,
// root or tip): a point there is on the surface's boundary, where touching is allowed.
struct Triangle {
  std::array<Vec3, 3> v;
  std::array<bool, 3> outline;  // side v0-v1, v1-v2, v2-v0
};

// The two triangles of panel q, split along its (i, j) - (i+1, j+1) diagonal.
std::array<Triangle, 2> panel_triangles(const Lattice& l, int q) {
  const int i = q / l.n_span, j = q % l.n_span;
  const Vec3 &a = l.corners[l.node(i, j)], &b = l.corners[l.node(i + 1, j)], &c = l.corners[l.node(i + 1, j + 1)],
             &d = l.corners[l.node(i, j + 1)];
  return {Triangle{{a, b, c}, {j == 0, i + 1 == l.n_chord, false}},
          Triangle{{a, c, d}, {false, j + 1 == l.n_span, i == 0}}};
}

// The point of triangle t closest to p (Ericson, Real-Time Collision Detection, 2005, sec. 5.1.5).
Vec3 closest_point(const Triangle& t, const Vec3& p) {
  const Vec3 &a = t.v[0], &b = t.v[1], &c = t.v[2];
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// Where segment p -> q meets triangle t (Moller & Trumbore 1997), ends included, unless the point lies on
// the lattice's outline or the segment lies in the triangle's plane.
std::optional<Vec3> crossing(const Vec3& p, const Vec3& q, const Triangle& t) {
  constexpr double eps = 1e-9;
  const Vec3 d = q - p, e1 = t.v[1] - t.v[0], e2 = t.v[2] - t.v[0];
  const Vec3 h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) <= eps * d.norm() * e1.norm() * e2.norm()) return std::nullopt;
  const Vec3 s = p - t.v[0];
  const double u = s.dot(h) / det;
  const Vec3 r = s.cross(e1);
  const double v = d.dot(r) / det, w = e2.dot(r) / det;
  const bool inside = u >= -eps && v >= -eps && u + v <= 1 + eps && w >= -eps && w <= 1 + eps;
  const bool on_outline = (t.outline[0] && v < eps) || (t.outline[1] && u + v > 1 - eps) || (t.outline[2] && u < eps);
  if (inside && !on_outline) return p + w * d;
  return std::nullopt;
}

// Panel q's edges that the lattice owns: its leading edge and its inboard edge, plus the trailing and
// outboard ones on the lattice's boundary, so that every edge is tested once.
template <class F>
void for_each_edge(const Lattice& l, int q, F f) {
  const int i = q / l.n_span, j = q % l.n_span;
  const int a = l.node(i, j), b = l.node(i + 1, j), c = l.node(i + 1, j + 1), d = l.node(i, j + 1);
  f(l.corners[a], l.corners[d]);
  f(l.corners[a], l.corners[b]);
  if (i + 1 == l.n_chord) f(l.corners[b], l.corners[c]);
  if (j + 1 == l.n_span) f(l.corners[d], l.corners[c]);
}

// An overlap with a's panels tested against b's surface (one direction).
std::optional<LatticeOverlap> overlap_of(const Lattice& a, const Lattice& b, double tolerance) {
  for (int qa = 0; qa < a.panels(); ++qa)
    for (int qb = 0; qb < b.panels(); ++qb)
      for (const Triangle& t : panel_triangles(b, qb)) {
        const Vec3 near = closest_point(t, a.control_points[qa]);
        if ((near - a.control_points[qa]).norm() < tolerance) return LatticeOverlap{qa, qb, near};
        std::optional<Vec3> hit;
        for_each_edge(a, qa, [&](const Vec3& p, const Vec3& q) {
          if (!hit) hit = crossing(p, q, t);
        });
        if (hit) return LatticeOverlap{qa, qb, *hit};
      }
  return std::nullopt;
}

}  // namespace

std::optional<LatticeOverlap> find_overlap(const Lattice& a, const Lattice& b, double tolerance) {
  Eigen::AlignedBox3d box_a, box_b;
  for (const Vec3& c : a.corners) box_a.extend(c);
  for (const Vec3& c : b.corners) box_b.extend(c);
  box_a.min().array() -= tolerance;
  box_a.max().array() += tolerance;
  if (!box_a.intersects(box_b)) return std::nullopt;
  if (auto o = overlap_of(a, b, tolerance)) return o;
  if (auto o = overlap_of(b, a, tolerance)) return LatticeOverlap{o->panel_b, o->panel_a, o->point};
  return std::nullopt;
}

}  // namespace flapsim
