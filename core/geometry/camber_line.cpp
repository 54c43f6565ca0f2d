#include "core/geometry/camber_line.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/common/errors.hpp"
#include "core/common/format.hpp"

namespace flapsim {

CamberLine CamberLine::naca(const std::string& name, const std::string& source) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char ch) { return std::tolower(ch); });
  const bool four_digits = lower.size() == 8 && lower.rfind("naca", 0) == 0 &&
                           std::all_of(lower.begin() + 4, lower.end(), [](unsigned char ch) { return std::isdigit(ch); });
  if (!four_digits)
    throw InputError(source, 0,
                     "unknown camber '" + name +
                         "': expected a NACA 4-digit name such as \"naca2412\" or a table of (x/c, z/c)");
  CamberLine c;
  c.m_ = (lower[4] - '0') / 100.0;
  c.p_ = (lower[5] - '0') / 10.0;
  if (c.m_ > 0 && c.p_ == 0)
    throw InputError(source, 0, "camber '" + name + "' has a maximum camber but no position of it (second digit 0)");
  if (c.m_ == 0) c.p_ = 0;
  return c;
}

CamberLine CamberLine::table(std::vector<Vec2> points, const std::string& source) {
  if (points.size() < 2) throw InputError(source, 0, "a camber table needs at least 2 points (x/c, z/c)");
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Vec2& p = points[k];
    const std::string where = "camber point " + std::to_string(k + 1) + " (" + format_number(p.x()) + ", " +
                              format_number(p.y()) + ")";
    if (!p.allFinite()) throw InputError(source, 0, where + " is not finite");
    if (k > 0 && !(p.x() > points[k - 1].x()))
      throw InputError(source, 0, where + ": x/c must increase strictly along the table (previous x/c " +
                                      format_number(points[k - 1].x()) + ")");
  }
  if (points.front().x() != 0 || points.back().x() != 1)
    throw InputError(source, 0, "a camber table runs from x/c = 0 to x/c = 1 (got " + format_number(points.front().x()) +
                                    " to " + format_number(points.back().x()) + ")");
  if (points.front().y() != 0 || points.back().y() != 0)
    throw InputError(source, 0, "a camber line starts and ends on the chord: z/c = 0 at x/c = 0 and 1");
  CamberLine c;
  c.points_ = std::move(points);
  return c;
}

namespace {
// Index of the table segment holding x: points[k].x <= x < points[k+1].x (the last segment for x = 1).
std::size_t segment(const std::vector<Vec2>& p, double x) {
  const auto it = std::upper_bound(p.begin(), p.end(), x, [](double v, const Vec2& q) { return v < q.x(); });
  const std::size_t k = static_cast<std::size_t>(it - p.begin());
  return std::clamp<std::size_t>(k, 1, p.size() - 1) - 1;
}
}  // namespace

double CamberLine::z(double x) const {
  x = std::clamp(x, 0.0, 1.0);
  if (!points_.empty()) {
    const std::size_t k = segment(points_, x);
    const Vec2 &a = points_[k], &b = points_[k + 1];
    return a.y() + (x - a.x()) / (b.x() - a.x()) * (b.y() - a.y());
  }
  if (m_ == 0) return 0;
  return x < p_ ? m_ / (p_ * p_) * (2 * p_ * x - x * x)
                : m_ / ((1 - p_) * (1 - p_)) * ((1 - 2 * p_) + 2 * p_ * x - x * x);
}

double CamberLine::slope(double x) const {
  x = std::clamp(x, 0.0, 1.0);
  if (!points_.empty()) {
    const std::size_t k = segment(points_, x);
    const Vec2 &a = points_[k], &b = points_[k + 1];
    return (b.y() - a.y()) / (b.x() - a.x());
  }
  if (m_ == 0) return 0;
  return x < p_ ? 2 * m_ / (p_ * p_) * (p_ - x) : 2 * m_ / ((1 - p_) * (1 - p_)) * (p_ - x);
}

}  // namespace flapsim
