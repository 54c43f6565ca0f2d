#include "core/structure/dof_map.hpp"

namespace flapsim {

const char* dof_name(Dof dof) {
  static constexpr std::array<const char*, kNodeDofs> names{"u", "v", "w", "theta_x", "theta_y", "theta_z"};
  return names[static_cast<int>(dof)];
}

DofMap::DofMap(const WingModel& wing, DofSet set, Support support,
               const std::vector<std::pair<int, Dof>>& extra_fixed)
    : set_(set), index_(wing.nodes.size()), supported_(wing.nodes.size(), false) {
  std::vector<std::array<bool, kNodeDofs>> active(wing.nodes.size());
  std::vector<bool> on_beam(wing.nodes.size(), false);
  for (const auto& e : wing.elements)
    if (e.is_beam()) on_beam[e.nodes[0]] = on_beam[e.nodes[1]] = true;
  for (std::size_t n = 0; n < wing.nodes.size(); ++n) {
    const bool free = support == Support::Free || !wing.nodes[n].clamped;
    const bool full = set == DofSet::Full;
    const bool sprung = !free && wing.nodes[n].root_spring.has_value();  // turns in theta_x, theta_y only
    supported_[n] = !free;
    active[n] = {free && full, free && full, free, free || sprung, free || sprung, free && full && on_beam[n]};
  }
  for (const auto& [node, dof] : extra_fixed) {
    active[node][static_cast<int>(dof)] = false;
    supported_[node] = true;
  }
  for (std::size_t n = 0; n < wing.nodes.size(); ++n) {
    for (int d = 0; d < kNodeDofs; ++d) {
      index_[n][d] = active[n][d] ? static_cast<int>(active_.size()) : -1;
      if (active[n][d]) active_.emplace_back(static_cast<int>(n), static_cast<Dof>(d));
    }
  }
}

Eigen::VectorXd DofMap::gather(const NodalField& nodal) const {
  Eigen::VectorXd q(size());
  for (int k = 0; k < size(); ++k) q[k] = nodal(static_cast<int>(active_[k].second), active_[k].first);
  return q;
}

NodalField DofMap::scatter(const Eigen::VectorXd& q) const {
  NodalField nodal = NodalField::Zero(kNodeDofs, node_count());
  for (int k = 0; k < size(); ++k) nodal(static_cast<int>(active_[k].second), active_[k].first) = q[k];
  return nodal;
}

std::string rigid_motion_name(RigidMotion motion) {
  static constexpr std::array<const char*, 6> names{"translate in x", "translate in y", "translate in z",
                                                    "rotate about x", "rotate about y", "rotate about z"};
  return names[static_cast<int>(motion)];
}

NodalField rigid_motion_field(const WingModel& wing, RigidMotion motion) {
  NodalField field = NodalField::Zero(kNodeDofs, static_cast<int>(wing.nodes.size()));
  const int m = static_cast<int>(motion);
  for (std::size_t n = 0; n < wing.nodes.size(); ++n) {
    const double x = wing.nodes[n].xy.x(), y = wing.nodes[n].xy.y();
    auto col = field.col(static_cast<int>(n));
    col[m] = 1.0;  // unit translation or rotation; a rotation moves r = (x, y, 0) by e_axis x r
    if (motion == RigidMotion::RotateX) col[2] = y;
    if (motion == RigidMotion::RotateY) col[2] = -x;
    if (motion == RigidMotion::RotateZ) col.head<2>() = Vec2(-y, x);
  }
  return field;
}

}  // namespace flapsim
