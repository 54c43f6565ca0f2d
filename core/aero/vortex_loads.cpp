#include "core/aero/vortex_loads.hpp"

#include <cmath>

namespace flapsim {
namespace {

// Ring strength, zero outside the lattice (ahead of the leading edge, beyond the root and tip edges).
double ring(const Lattice& l, std::span<const double> g, int i, int j) {
  return (i < 0 || j < 0 || j >= l.n_span) ? 0.0 : g[l.panel(i, j)];
}

// rho G (V x l) on the segment between ring corners a and b, V the air's velocity relative to its midpoint.
Vec3 segment_force(const BoundFlow& f, int a, int b, double strength, const Vec3& induced) {
  const Lattice& l = f.lattice;
  const Vec3 v = f.freestream - 0.5 * (f.ring_corner_velocity[a] + f.ring_corner_velocity[b]) + induced;
  return (f.density * strength) * v.cross(l.ring_corners[b] - l.ring_corners[a]);
}

}  // namespace

void append_bound_segment_midpoints(const Lattice& l, bool chordwise, std::vector<Vec3>& out) {
  for (int i = 0; i < l.n_chord; ++i)
    for (int j = 0; j < l.n_span; ++j)
      out.push_back(0.5 * (l.ring_corners[l.node(i, j)] + l.ring_corners[l.node(i, j + 1)]));
  if (!chordwise) return;
  for (int i = 0; i < l.n_chord; ++i)
    for (int j = 0; j <= l.n_span; ++j)
      out.push_back(0.5 * (l.ring_corners[l.node(i, j)] + l.ring_corners[l.node(i + 1, j)]));
}

void spanwise_segment_forces(const BoundFlow& f, std::span<const Vec3> induced, std::span<Vec3> out) {
  const Lattice& l = f.lattice;
  for (int i = 0; i < l.n_chord; ++i)
    for (int j = 0; j < l.n_span; ++j) {
      const int q = l.panel(i, j);
      const double strength = ring(l, f.circulation, i, j) - ring(l, f.circulation, i - 1, j);
      out[q] = segment_force(f, l.node(i, j), l.node(i, j + 1), strength, induced[q]);
    }
}

void add_chordwise_segment_forces(const BoundFlow& f, std::span<const Vec3> induced, bool shared_root,
                                  std::span<Vec3> panel_force) {
  const Lattice& l = f.lattice;
  const int ns = l.n_span;
  for (int i = 0; i < l.n_chord; ++i)
    for (int j = 0; j <= ns; ++j) {
      if (j == 0 && shared_root) continue;
      const double strength = ring(l, f.circulation, i, j - 1) - ring(l, f.circulation, i, j);
      const Vec3 force = segment_force(f, l.node(i, j), l.node(i + 1, j), strength, induced[i * (ns + 1) + j]);
      if (j == 0) {
        panel_force[l.panel(i, 0)] += force;
      } else if (j == ns) {
        panel_force[l.panel(i, ns - 1)] += force;
      } else {
        panel_force[l.panel(i, j - 1)] += 0.5 * force;
        panel_force[l.panel(i, j)] += 0.5 * force;
      }
    }
}

void split_suction(const Lattice& l, std::span<Vec3> force, std::span<Vec3> normal) {
  for (int q = 0; q < l.panels(); ++q) {
    const Vec3 normal_part = force[q].dot(l.normals[q]) * l.normals[q];
    force[q] -= normal_part;
    if (!normal.empty()) normal[q] += normal_part;
  }
}

void strip_suction(const Lattice& l, std::span<const Vec3> panel_suction, std::span<Vec3> out) {
  for (int j = 0; j < l.n_span; ++j) {
    out[j] = Vec3::Zero();
    for (int i = 0; i < l.n_chord; ++i) out[j] += panel_suction[l.panel(i, j)];
  }
}

void apply_leading_edge(LeadingEdge edge, const Lattice& l, std::span<const double> circulation,
                        std::span<const Vec3> panel_suction, std::span<const Vec3> strips,
                        std::span<Vec3> panel_force) {
  switch (edge) {
    case LeadingEdge::none: return;
    case LeadingEdge::attached:
      for (int q = 0; q < l.panels(); ++q) panel_force[q] += panel_suction[q];
      return;
    case LeadingEdge::polhamus:
      for (int j = 0; j < l.n_span; ++j) {
        const int q = l.panel(0, j);
        const double side = circulation[q] < 0 ? -1.0 : 1.0;
        panel_force[q] += (side * strips[j].norm()) * l.normals[q];
      }
      return;
  }
}

}  // namespace flapsim
