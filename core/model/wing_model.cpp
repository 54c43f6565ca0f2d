#include "core/model/wing_model.hpp"

#include <algorithm>

namespace flapsim {

double SkinSection::thickness(double y, double span) const {
  const double f = span > 0 ? y / span : 0.0;
  if (profile_fraction.empty()) return thickness_root + (thickness_tip - thickness_root) * f;
  if (f <= profile_fraction.front()) return profile_thickness.front();
  if (f >= profile_fraction.back()) return profile_thickness.back();
  const auto upper = std::upper_bound(profile_fraction.begin(), profile_fraction.end(), f);
  const std::size_t k = static_cast<std::size_t>(upper - profile_fraction.begin());
  const double s = (f - profile_fraction[k - 1]) / (profile_fraction[k] - profile_fraction[k - 1]);
  return profile_thickness[k - 1] + s * (profile_thickness[k] - profile_thickness[k - 1]);
}

int WingModel::node_index(int id) const {
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].id == id) return static_cast<int>(i);
  return -1;
}

double WingModel::span() const {
  if (planform) return planform->span();
  double largest = 0.0;
  for (const auto& n : nodes) largest = std::max(largest, n.xy.y());
  return largest;
}

std::string model_label(const WingModel& wing) {
  if (!wing.source.empty()) return wing.source.string();
  return wing.name.empty() ? "wing model" : wing.name;
}

}  // namespace flapsim
