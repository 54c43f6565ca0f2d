#include "core/geometry/lattice.hpp"

#include <cmath>

#include "core/common/errors.hpp"

namespace flapsim {

std::vector<double> spacing_fractions(int n, Spacing spacing, bool cluster_at_end_only) {
  std::vector<double> f(n + 1);
  for (int i = 0; i <= n; ++i) {
    const double u = static_cast<double>(i) / n;
    if (spacing == Spacing::Uniform)
      f[i] = u;
    else if (cluster_at_end_only)
      f[i] = std::sin(0.5 * M_PI * u);
    else
      f[i] = 0.5 * (1.0 - std::cos(M_PI * u));
  }
  f.front() = 0.0;
  f.back() = 1.0;
  return f;
}

Lattice make_lattice(const Planform& planform, const LatticeSpec& spec) {
  for (const auto& [key, n] : {std::pair{"chordwise", spec.n_chord}, std::pair{"spanwise", spec.n_span}})
    if (n < 1 || n > kMaxPanelsPerSide)
      throw InputError(std::string("[lattice] ") + key, 0,
                       "expected 1 to " + std::to_string(kMaxPanelsPerSide) + " panels, got " + std::to_string(n));
  Lattice lat;
  lat.n_chord = spec.n_chord;
  lat.n_span = spec.n_span;
  const auto fc = spacing_fractions(spec.n_chord, spec.chordwise, false);
  const auto fs = spacing_fractions(spec.n_span, spec.spanwise, true);
  lat.corners.resize(static_cast<std::size_t>(spec.n_chord + 1) * (spec.n_span + 1));
  for (int j = 0; j <= spec.n_span; ++j) {
    const double y = planform.span() * fs[j];
    const double xle = planform.leading_edge_x(y), xte = planform.trailing_edge_x(y);
    for (int i = 0; i <= spec.n_chord; ++i) lat.corners[lat.node(i, j)] = Vec3(xle + fc[i] * (xte - xle), y, 0.0);
  }
  update_lattice_geometry(lat);
  const double min_area = 1e-14 * planform.area();
  for (int i = 0; i < lat.n_chord; ++i)
    for (int j = 0; j < lat.n_span; ++j)
      if (!(lat.areas[lat.panel(i, j)] > min_area))
        throw InputError("[lattice]", 0,
                         "panel (chordwise " + std::to_string(i + 1) + ", spanwise " + std::to_string(j + 1) +
                             ") has zero area: the planform has no chord there");
  return lat;
}

void update_lattice_geometry(Lattice& lat) {
  const int nc = lat.n_chord, ns = lat.n_span;
  const auto& c = lat.corners;
  lat.ring_corners.resize(c.size());
  for (int j = 0; j <= ns; ++j) {
    for (int i = 0; i < nc; ++i) lat.ring_corners[lat.node(i, j)] = c[lat.node(i, j)] + 0.25 * (c[lat.node(i + 1, j)] - c[lat.node(i, j)]);
    lat.ring_corners[lat.node(nc, j)] = c[lat.node(nc, j)] + 0.25 * (c[lat.node(nc, j)] - c[lat.node(nc - 1, j)]);
  }
  lat.control_points.resize(nc * ns);
  lat.normals.resize(nc * ns);
  lat.areas.resize(nc * ns);
  for (int i = 0; i < nc; ++i) {
    for (int j = 0; j < ns; ++j) {
      const Vec3& a = c[lat.node(i, j)];
      const Vec3& b = c[lat.node(i + 1, j)];
      const Vec3& d = c[lat.node(i, j + 1)];
      const Vec3& e = c[lat.node(i + 1, j + 1)];
      const int p = lat.panel(i, j);
      lat.control_points[p] = 0.5 * ((a + 0.75 * (b - a)) + (d + 0.75 * (e - d)));
      const Vec3 n = (e - a).cross(d - b);  // diagonals' cross product: +z for a flat wing in {a}
      const double norm = n.norm();
      lat.areas[p] = 0.5 * norm;
      lat.normals[p] = norm > 0 ? Vec3(n / norm) : Vec3(0, 0, 1);
    }
  }
}

}  // namespace flapsim
