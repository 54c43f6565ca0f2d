#include "core/geometry/wing_sections.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/errors.hpp"
#include "core/common/format.hpp"

namespace flapsim {

SectionedWing::SectionedWing(std::vector<WingSection> sections, CamberLine camber, const std::string& source)
    : sections_(std::move(sections)), camber_(std::move(camber)) {
  if (sections_.size() < 2)
    throw InputError(source, 0, "a wing needs at least 2 sections (root and tip), got " + std::to_string(sections_.size()));
  for (std::size_t k = 0; k < sections_.size(); ++k) {
    const WingSection& s = sections_[k];
    const std::string where = "section " + std::to_string(k + 1) + ": ";
    if (!std::isfinite(s.y) || !std::isfinite(s.x_le) || !std::isfinite(s.z_le) || !std::isfinite(s.chord) ||
        !std::isfinite(s.twist))
      throw InputError(source, 0, where + "every value must be finite");
    if (k == 0 && s.y != 0)
      throw InputError(source, 0, where + "the first section is the root, expected y = 0, got y = " + format_number(s.y));
    if (k > 0 && !(s.y > sections_[k - 1].y))
      throw InputError(source, 0, where + "y = " + format_number(s.y) + " is not above the previous section's y = " +
                                      format_number(sections_[k - 1].y) + ": y increases strictly from the root");
    if (!(s.chord > 0))
      throw InputError(source, 0, where + "chord " + format_number(s.chord) + ", expected a positive chord (m)");
  }
}

WingSection SectionedWing::at(double y) const {
  y = std::clamp(y, 0.0, span());
  const auto it = std::upper_bound(sections_.begin(), sections_.end(), y,
                                   [](double v, const WingSection& s) { return v < s.y; });
  const std::size_t k = std::clamp<std::size_t>(static_cast<std::size_t>(it - sections_.begin()), 1, sections_.size() - 1);
  const WingSection &a = sections_[k - 1], &b = sections_[k];
  const double u = (y - a.y) / (b.y - a.y);
  auto lerp = [u](double p, double q) { return p + u * (q - p); };
  return {y, lerp(a.x_le, b.x_le), lerp(a.z_le, b.z_le), lerp(a.chord, b.chord), lerp(a.twist, b.twist)};
}

Vec3 SectionedWing::point(double y, double f) const {
  const WingSection s = at(y);
  return section_point(Vec3(s.x_le, s.y, s.z_le), s.chord, s.twist, camber_, f);
}

Planform SectionedWing::planform() const {
  std::vector<Vec2> outline;
  for (const WingSection& s : sections_) outline.push_back({s.x_le, s.y});
  for (auto s = sections_.rbegin(); s != sections_.rend(); ++s) outline.push_back({s->x_le + s->chord, s->y});
  return Planform(std::move(outline), "sectioned wing planform");
}

Vec3 section_point(const Vec3& leading_edge, double chord, double twist, const CamberLine& camber, double f) {
  const double c = std::cos(twist), s = std::sin(twist);
  return leading_edge + chord * (f * Vec3(c, 0, -s) + camber.z(f) * Vec3(s, 0, c));
}

}  // namespace flapsim
