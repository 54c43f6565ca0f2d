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

namespace {

void check_spec(const LatticeSpec& spec) {
  for (const auto& [key, n] : {std::pair{"chordwise", spec.n_chord}, std::pair{"spanwise", spec.n_span}})
    if (n < 1 || n > kMaxPanelsPerSide)
      throw InputError(std::string("[lattice] ") + key, 0,
                       "expected 1 to " + std::to_string(kMaxPanelsPerSide) + " panels, got " + std::to_string(n));
}

// The lattice with node (i, j) at point(y[j], f_i), f the chordwise fractions; InputError if a panel has no
// area (below 1e-14 of `area`).
template <class Point>
Lattice lattice_at(const std::vector<double>& y, const LatticeSpec& spec, double area, Point point) {
  Lattice lat;
  lat.n_chord = spec.n_chord;
  lat.n_span = spec.n_span;
  const auto fc = spacing_fractions(spec.n_chord, spec.chordwise, false);
  lat.corners.resize(static_cast<std::size_t>(spec.n_chord + 1) * (spec.n_span + 1));
  for (int j = 0; j <= spec.n_span; ++j)
    for (int i = 0; i <= spec.n_chord; ++i) lat.corners[lat.node(i, j)] = point(y[j], fc[i]);
  update_lattice_geometry(lat);
  const double min_area = 1e-14 * area;
  for (int i = 0; i < lat.n_chord; ++i)
    for (int j = 0; j < lat.n_span; ++j)
      if (!(lat.areas[lat.panel(i, j)] > min_area))
        throw InputError("[lattice]", 0, panel_label(lat, lat.panel(i, j)) + " has zero area: the planform has no chord there");
  return lat;
}

// Stations at the spanwise spacing over [0, span].
std::vector<double> stations(double span, const LatticeSpec& spec) {
  std::vector<double> y = spacing_fractions(spec.n_span, spec.spanwise, true);
  for (double& v : y) v *= span;
  return y;
}

}  // namespace

Lattice make_lattice(const Planform& planform, const LatticeSpec& spec, const CamberLine& camber) {
  check_spec(spec);
  return lattice_at(stations(planform.span(), spec), spec, planform.area(), [&](double y, double f) {
    const double xle = planform.leading_edge_x(y);
    return section_point(Vec3(xle, y, 0.0), planform.trailing_edge_x(y) - xle, 0.0, camber, f);
  });
}

Lattice make_lattice(const SectionedWing& wing, const LatticeSpec& spec) {
  check_spec(spec);
  std::vector<double> y = stations(wing.span(), spec);
  std::vector<bool> moved(y.size(), false);
  const auto& sections = wing.sections();
  for (std::size_t k = 1; k + 1 < sections.size(); ++k) {
    const double ys = sections[k].y;
    std::size_t nearest = 1;
    for (std::size_t j = 1; j + 1 < y.size(); ++j)
      if (std::abs(y[j] - ys) < std::abs(y[nearest] - ys)) nearest = j;
    if (y.size() < 3 || moved[nearest])
      throw InputError("[lattice] spanwise", 0,
                       std::to_string(spec.n_span) + " panels cannot put a panel edge on each of the " +
                           std::to_string(sections.size()) + " sections; use more spanwise panels");
    y[nearest] = ys;
    moved[nearest] = true;
  }
  return lattice_at(y, spec, wing.planform().area(), [&](double yj, double f) { return wing.point(yj, f); });
}

std::string panel_label(const Lattice& l, int q) {
  return "panel (chordwise " + std::to_string(q / l.n_span + 1) + ", spanwise " + std::to_string(q % l.n_span + 1) + ")";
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
