// Which freedoms of which nodes the finite-element model solves for. Every node has six freedoms in wing
// axes {a}: translations u, v, w along x, y, z and rotations theta_x, theta_y, theta_z about them (right-handed,
// so theta_x = dw/dy and theta_y = -dw/dx on the flat wing). The dof set picks the active ones; clamped
// nodes have none, except theta_x and theta_y of a clamped node on a root spring (on either dof set).
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/model/wing_model.hpp"

namespace flapsim {

enum class Dof { U = 0, V, W, ThetaX, ThetaY, ThetaZ };
inline constexpr int kNodeDofs = 6;
const char* dof_name(Dof dof);  // "u", "v", "w", "theta_x", ...

enum class DofSet {
  Paper,  // Smith (1996) Table 1: w, theta_x, theta_y per free node; u, v, theta_z fixed
  Full,   // all six per free node, except theta_z at nodes on no beam (a flat skin has no drilling stiffness)
};

enum class Support {
  Clamped,  // nodes flagged `clamped` (the root chord) have no freedoms but the rotations of a root spring
  Free,     // every node free: rigid-body motions are possible (mass properties, free-free modes)
};

// Per-node values of the six freedoms (forces and moments, or displacements and rotations), (6 x n_nodes).
using NodalField = Eigen::Matrix<double, kNodeDofs, Eigen::Dynamic>;

class DofMap {
 public:
  // `extra_fixed` lists (node index, freedom) pairs fixed on top of the support, e.g. w on a simply
  // supported edge.
  DofMap(const WingModel& wing, DofSet set, Support support = Support::Clamped,
         const std::vector<std::pair<int, Dof>>& extra_fixed = {});

  DofSet set() const { return set_; }
  int size() const { return static_cast<int>(active_.size()); }
  int node_count() const { return static_cast<int>(index_.size()); }
  int index(int node, Dof dof) const { return index_[node][static_cast<int>(dof)]; }  // -1 if not active
  // Clamped under Support::Clamped, or holding one of `extra_fixed`: the node is a support.
  bool supported(int node) const { return supported_[node]; }
  int node_of(int k) const { return active_[k].first; }
  Dof dof_of(int k) const { return active_[k].second; }

  // Active-dof vector from a nodal field (entries at inactive freedoms are dropped), (n_dof).
  Eigen::VectorXd gather(const NodalField& nodal) const;
  // Nodal field from an active-dof vector, zeros at inactive freedoms, (6 x n_nodes).
  NodalField scatter(const Eigen::VectorXd& q) const;

 private:
  DofSet set_;
  std::vector<std::array<int, kNodeDofs>> index_;  // (n_nodes x 6), active index or -1
  std::vector<bool> supported_;                    // (n_nodes)
  std::vector<std::pair<int, Dof>> active_;         // (n_dof): node index and freedom
};

// The six rigid-body motions of the wing, unit amplitude, rotations about the axes through the root origin.
enum class RigidMotion { TranslateX, TranslateY, TranslateZ, RotateX, RotateY, RotateZ };
inline constexpr std::array<RigidMotion, 6> kRigidMotions{RigidMotion::TranslateX, RigidMotion::TranslateY,
                                                          RigidMotion::TranslateZ, RigidMotion::RotateX,
                                                          RigidMotion::RotateY,    RigidMotion::RotateZ};
std::string rigid_motion_name(RigidMotion motion);  // "translate in z", "rotate about x", ...
NodalField rigid_motion_field(const WingModel& wing, RigidMotion motion);

}  // namespace flapsim
