#include "core/coupling/flexible_wing.hpp"

#include <stdexcept>

#include "core/coupling/inertial_loads.hpp"

namespace flapsim {
namespace {

std::vector<Vec2> plan_positions(const std::vector<Vec3>& points) {
  std::vector<Vec2> out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back(p.head<2>());
  return out;
}

// Where the vortex-lattice pressure force of each panel acts: the midpoint of its ring's bound segment.
std::vector<Vec3> load_points(const Lattice& lattice) {
  std::vector<Vec3> out(lattice.panels());
  for (int i = 0; i < lattice.n_chord; ++i)
    for (int j = 0; j < lattice.n_span; ++j)
      out[lattice.panel(i, j)] = 0.5 * (lattice.ring_corners[lattice.node(i, j)] + lattice.ring_corners[lattice.node(i, j + 1)]);
  return out;
}

}  // namespace

FlexibleWing::FlexibleWing(FeModel model, const std::vector<Lattice>& surfaces, const SplineOptions& spline)
    : fe_(std::move(model)),
      solver_(fe_),
      unconstrained_(assemble_fe_model(fe_.wing, fe_.options, Support::Free)),
      mass_(fe_mass_properties(fe_.wing)) {
  if (surfaces.empty()) throw std::invalid_argument("FlexibleWing: no aerodynamic surface");
  for (int k = 0; k < fe_.dofs.size(); ++k)
    active_rows_.push_back(unconstrained_.dofs.index(fe_.dofs.node_of(k), fe_.dofs.dof_of(k)));
  std::vector<Vec2> nodes;
  for (const auto& n : fe_.wing.nodes) nodes.push_back(n.xy);
  for (const Lattice& lattice : surfaces)
    surfaces_.push_back(Surface{lattice.corners, spline_matrix(nodes, plan_positions(lattice.corners), spline),
                                spline_matrix(nodes, plan_positions(load_points(lattice)), spline)});
}

Eigen::VectorXd FlexibleWing::node_deflection(const Eigen::VectorXd& q) const {
  return fe_.dofs.scatter(q).row(static_cast<int>(Dof::W)).transpose();
}

std::vector<Vec3> FlexibleWing::node_translation(const Eigen::VectorXd& q) const {
  const NodalField d = fe_.dofs.scatter(q);
  std::vector<Vec3> out(d.cols());
  for (int n = 0; n < d.cols(); ++n) out[n] = d.col(n).head<3>();
  return out;
}

std::vector<double> FlexibleWing::corner_deflection(const Eigen::VectorXd& q, int surface) const {
  const Eigen::VectorXd w = surfaces_.at(surface).to_corners * node_deflection(q);
  return {w.data(), w.data() + w.size()};
}

void FlexibleWing::shape(const Eigen::VectorXd& q, const Eigen::VectorXd& q_rate, WingShape& out, int surface) const {
  const Surface& s = surfaces_.at(surface);
  const Eigen::VectorXd w = s.to_corners * node_deflection(q);
  const Eigen::VectorXd w_rate = s.to_corners * node_deflection(q_rate);
  out.corners.resize(s.corners.size());
  out.corner_velocity.resize(s.corners.size());
  for (std::size_t k = 0; k < s.corners.size(); ++k) {
    out.corners[k] = s.corners[k] + Vec3(0, 0, w[k]);
    out.corner_velocity[k] = Vec3(0, 0, w_rate[k]);
  }
}

Eigen::VectorXd FlexibleWing::aerodynamic_load(const WingSolution& s, int surface) const {
  // Panel forces in {a}; each component goes to the nodes through the same spline (virtual work).
  const Eigen::MatrixXd& to_load_points = surfaces_.at(surface).to_load_points;
  if (static_cast<Eigen::Index>(s.panel_force.size()) != to_load_points.rows())
    throw std::invalid_argument("FlexibleWing::aerodynamic_load: " + std::to_string(s.panel_force.size()) +
                                " panel forces for a surface of " + std::to_string(to_load_points.rows()) + " panels");
  const Mat3 T_ai = s.pose.T_ia.transpose();
  Eigen::MatrixXd panel(3, s.panel_force.size());
  for (std::size_t p = 0; p < s.panel_force.size(); ++p) panel.col(p) = T_ai * s.panel_force[p];
  const Eigen::MatrixXd node = panel * to_load_points;  // (3 x n_nodes): A_s = T_c^T A_a per component
  NodalField nodal = NodalField::Zero(kNodeDofs, node.cols());
  nodal.topRows<3>() = node;
  return fe_.dofs.gather(nodal);
}

Eigen::VectorXd FlexibleWing::inertial_load(const WingPose& pose, const Eigen::VectorXd& q) const {
  // a(r) = a_O + A r over the deflected wing, r = (x, y, w). The slope freedoms take the field's slopes:
  // theta_x = d a_z / dy, theta_y = -d a_z / dx (dof_map.hpp), theta_z the in-plane rotation rate of a.
  const AffineAcceleration f = rigid_acceleration_field(pose);
  const Mat3& A = f.A;
  const NodalField d = fe_.dofs.scatter(q);  // clamped nodes: zero
  NodalField a(kNodeDofs, d.cols());
  for (int n = 0; n < d.cols(); ++n) {
    const Vec3 r(fe_.wing.nodes[n].xy.x() + d(0, n), fe_.wing.nodes[n].xy.y() + d(1, n), d(2, n));
    a.col(n).head<3>() = f.a_origin + A * r;
    a(3, n) = A(2, 1) + A(2, 2) * d(3, n);
    a(4, n) = -A(2, 0) + A(2, 2) * d(4, n);
    a(5, n) = 0.5 * (A(1, 0) - A(0, 1));
  }
  const Eigen::VectorXd all = -(unconstrained_.M * unconstrained_.dofs.gather(a));
  Eigen::VectorXd load(fe_.dofs.size());
  for (int k = 0; k < load.size(); ++k) load[k] = all[active_rows_[k]];
  return load;
}

}  // namespace flapsim
