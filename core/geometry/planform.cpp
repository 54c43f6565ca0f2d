#include "core/geometry/planform.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "core/common/errors.hpp"
#include "core/common/format.hpp"

namespace flapsim {
namespace {

double signed_area(const std::vector<Vec2>& p) {
  double a = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec2& u = p[k];
    const Vec2& v = p[(k + 1) % p.size()];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return 0.5 * a;
}

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Proper or touching intersection of segments ab and cd.
bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  auto on_segment = [](const Vec2& p, const Vec2& q, const Vec2& r) {
    return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) && std::min(p.y(), q.y()) <= r.y() &&
           r.y() <= std::max(p.y(), q.y());
  };
  return (d1 == 0 && on_segment(a, b, c)) || (d2 == 0 && on_segment(a, b, d)) ||
         (d3 == 0 && on_segment(c, d, a)) || (d4 == 0 && on_segment(c, d, b));
}

// The first point where the outline, walked in order, turns back along the span anywhere but at the root
// (y = 0) or the tip (y = span): a station there is crossed more than twice.
std::optional<std::size_t> first_spanwise_turn(const std::vector<Vec2>& p, double span) {
  const std::size_t n = p.size();
  const double tol = 1e-9 * span;
  auto sign = [&](std::size_t k) {  // of the edge from point k to point k + 1
    const double dy = p[(k + 1) % n].y() - p[k].y();
    return dy > 0 ? 1 : dy < 0 ? -1 : 0;
  };
  std::size_t last = n;  // the last edge with a spanwise direction
  for (std::size_t k = n; k-- > 0;)
    if (sign(k) != 0) {
      last = k;
      break;
    }
  if (last == n) return std::nullopt;
  int previous = sign(last);
  for (std::size_t k = 0; k < n; ++k) {
    const int s = sign(k);
    if (s == 0 || s == previous) continue;
    // The edges turn at point k (after any edges along the chord): a maximum must be the tip, a minimum the root.
    const bool wrong = previous > 0 ? p[k].y() < span - tol : p[k].y() > tol;
    if (wrong) return k;
    previous = s;
  }
  return std::nullopt;
}

}  // namespace

Planform::Planform(std::vector<Vec2> outline, const std::string& source, const std::vector<int>& source_lines)
    : outline_(std::move(outline)) {
  const std::size_t n = outline_.size();
  const auto line = [&](std::size_t k) { return k < source_lines.size() ? source_lines[k] : 0; };
  if (n < 3 || n > kMaxOutlinePoints)
    throw InputError(source, 0, "planform outline needs 3 to " + std::to_string(kMaxOutlinePoints) + " points, got " +
                                    std::to_string(n));
  double min_y = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& p = outline_[k];
    if (!p.allFinite()) throw InputError(source, line(k), "planform outline has a non-finite point");
    min_y = std::min(min_y, p.y());
    span_ = std::max(span_, p.y());
  }
  if (span_ <= 0.0) throw InputError(source, 0, "planform outline has no spanwise extent (all y <= 0)");
  if (std::abs(min_y) > 1e-9 * span_)
    throw InputError(source, 0, "planform outline must start at the root, y = 0 (smallest y is " +
                                    format_number(min_y) + ")");
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      const bool adjacent = (b == a + 1) || (a == 0 && b == n - 1);
      if (adjacent) continue;
      if (segments_intersect(outline_[a], outline_[(a + 1) % n], outline_[b], outline_[(b + 1) % n]))
        throw InputError(source, line(b),
                         "planform outline intersects itself (edge " + std::to_string(a + 1) + " crosses edge " +
                             std::to_string(b + 1) + ")");
    }
  }
  if (const auto k = first_spanwise_turn(outline_, span_))
    throw InputError(source, line(*k),
                     "planform outline turns back along the span at point " + std::to_string(*k + 1) + " (" +
                         format_number(outline_[*k].x()) + ", " + format_number(outline_[*k].y()) +
                         ") m: every station between root and tip must cross it exactly twice");
  const double area = signed_area(outline_);
  if (std::abs(area) <= 1e-12 * span_ * span_) throw InputError(source, 0, "planform outline has zero area");
  if (area < 0) std::reverse(outline_.begin(), outline_.end());
}

Planform Planform::rectangle(double span, double chord) {
  if (!(span > 0) || !(chord > 0)) throw InputError("[wing]", 0, "span and chord must be positive");
  return Planform({{0, 0}, {chord, 0}, {chord, span}, {0, span}}, "rectangle planform");
}

Planform Planform::ellipse(double span, double root_chord, int points_per_side) {
  if (!(span > 0) || !(root_chord > 0)) throw InputError("[wing]", 0, "span and chord must be positive");
  std::vector<Vec2> pts;
  const double quarter = 0.25 * root_chord;
  for (int k = 0; k < points_per_side; ++k) {  // leading edge, root to just before the tip
    const double y = span * std::sin(0.5 * M_PI * k / points_per_side);
    const double c = root_chord * std::sqrt(std::max(0.0, 1.0 - (y / span) * (y / span)));
    pts.push_back({quarter - 0.25 * c, y});
  }
  pts.push_back({quarter, span});  // the tip
  for (int k = points_per_side - 1; k >= 0; --k) {  // trailing edge, back to the root
    const double y = span * std::sin(0.5 * M_PI * k / points_per_side);
    const double c = root_chord * std::sqrt(std::max(0.0, 1.0 - (y / span) * (y / span)));
    pts.push_back({quarter + 0.75 * c, y});
  }
  return Planform(std::move(pts), "ellipse planform");
}

double Planform::area() const { return std::abs(signed_area(outline_)); }

namespace {
// Range of x where the outline meets the station y (empty range: min > max).
std::pair<double, double> station_x_range(const std::vector<Vec2>& outline, double y) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t k = 0; k < outline.size(); ++k) {
    const Vec2& a = outline[k];
    const Vec2& b = outline[(k + 1) % outline.size()];
    if (y < std::min(a.y(), b.y()) || y > std::max(a.y(), b.y())) continue;
    if (a.y() == b.y()) {
      lo = std::min({lo, a.x(), b.x()});
      hi = std::max({hi, a.x(), b.x()});
    } else {
      const double x = a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  }
  return {lo, hi};
}
}  // namespace

double Planform::leading_edge_x(double y) const {
  return station_x_range(outline_, std::clamp(y, 0.0, span_)).first;
}

double Planform::trailing_edge_x(double y) const {
  return station_x_range(outline_, std::clamp(y, 0.0, span_)).second;
}

bool Planform::contains(const Vec2& p) const {
  if (p.y() < 0 || p.y() > span_) return false;
  const auto [lo, hi] = station_x_range(outline_, p.y());
  return lo <= p.x() && p.x() <= hi;
}

}  // namespace flapsim
