#include "core/model/mass_properties.hpp"

#include <cmath>
#include <vector>

namespace flapsim {
namespace {

// Dunavant (1985) symmetric 6-point rule on a triangle, exact for polynomials of degree 4: the integrands
// here are thickness (linear in y) times 1, x, y or y^2, of degree 3 at most. Barycentric (a, b, b) and
// its permutations; the weights sum to 1.
constexpr double kA1 = 0.108103018168070, kB1 = 0.445948490915965, kW1 = 0.223381589678011;
constexpr double kA2 = 0.816847572980459, kB2 = 0.091576213509771, kW2 = 0.109951743655322;

struct Polygon {
  std::vector<Vec2> points;  // convex, counter-clockwise
};

// The part of a convex polygon with y on the `keep_above` side of the line y = level (Sutherland-Hodgman).
Polygon clip(const Polygon& poly, double level, bool keep_above) {
  Polygon out;
  const std::size_t n = poly.points.size();
  auto inside = [&](const Vec2& p) { return keep_above ? p.y() >= level : p.y() <= level; };
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& a = poly.points[k];
    const Vec2& b = poly.points[(k + 1) % n];
    if (inside(a)) out.points.push_back(a);
    if (inside(a) != inside(b)) {
      const double s = (level - a.y()) / (b.y() - a.y());
      out.points.push_back(a + s * (b - a));
    }
  }
  return out;
}

// Moments of density x thickness(y) over a convex polygon on which the thickness is linear in y.
MassMoments piece_moments(const Polygon& piece, const SkinSection& section, double span, double density) {
  MassMoments m;
  const auto& p = piece.points;
  for (std::size_t k = 1; k + 1 < p.size(); ++k) {  // fan from the first point
    const Vec2 &a = p[0], &b = p[k], &c = p[k + 1];
    const double area = 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    auto add = [&](double la, double lb, double lc, double w) {
      const Vec2 q = la * a + lb * b + lc * c;
      const double dm = w * area * density * section.thickness(q.y(), span);
      m.mass += dm;
      m.first_x += dm * q.x();
      m.first_y += dm * q.y();
      m.second_y += dm * q.y() * q.y();
    };
    add(kA1, kB1, kB1, kW1), add(kB1, kA1, kB1, kW1), add(kB1, kB1, kA1, kW1);
    add(kA2, kB2, kB2, kW2), add(kB2, kA2, kB2, kW2), add(kB2, kB2, kA2, kW2);
  }
  return m;
}

MassMoments skin_moments(const WingModel& model, const StructElement& e) {
  const SkinSection& section = model.skin_sections[e.section];
  const double span = model.span();
  const double density = model.materials[section.material].density;
  Polygon poly;
  for (int k = 0; k < e.node_count(); ++k) poly.points.push_back(model.nodes[e.nodes[k]].xy);
  // The thickness is linear between profile knots: integrate each strip between knot stations apart
  // (below the first and above the last knot it is constant).
  MassMoments total;
  Polygon rest = poly;
  for (double f : section.profile_fraction) {
    const double level = f * span;
    const Polygon below = clip(rest, level, false);
    if (below.points.size() >= 3) total += piece_moments(below, section, span, density);
    rest = clip(rest, level, true);
  }
  if (rest.points.size() >= 3) total += piece_moments(rest, section, span, density);
  return total;
}

MassMoments beam_moments(const WingModel& model, const StructElement& e) {
  const BeamSection& section = model.beam_sections[e.section];
  const Vec2& a = model.nodes[e.nodes[0]].xy;
  const Vec2& b = model.nodes[e.nodes[1]].xy;
  MassMoments m;
  m.mass = model.materials[section.material].density * section.area * (b - a).norm();
  // Mean values of x, y and y^2 along a straight segment.
  m.first_x = m.mass * 0.5 * (a.x() + b.x());
  m.first_y = m.mass * 0.5 * (a.y() + b.y());
  m.second_y = m.mass * (a.y() * a.y() + a.y() * b.y() + b.y() * b.y()) / 3.0;
  return m;
}

}  // namespace

MassMoments& MassMoments::operator+=(const MassMoments& o) {
  mass += o.mass;
  first_x += o.first_x;
  first_y += o.first_y;
  second_y += o.second_y;
  return *this;
}

MassMoments element_mass_moments(const WingModel& model, const StructElement& element) {
  return element.is_beam() ? beam_moments(model, element) : skin_moments(model, element);
}

MassProperties mass_properties(const WingModel& model) {
  MassMoments total;
  MassProperties p;
  for (const auto& e : model.elements) {
    const MassMoments m = element_mass_moments(model, e);
    (e.is_beam() ? p.vein_mass : p.skin_mass) += m.mass;
    total += m;
  }
  p.mass = total.mass;
  p.I_root = total.second_y;
  if (total.mass > 0) {
    p.centre_of_mass_x = total.first_x / total.mass;
    p.centre_of_mass_y = total.first_y / total.mass;
    p.radius_of_gyration = std::sqrt(total.second_y / total.mass);
  }
  return p;
}

}  // namespace flapsim
