#include "core/structure/mode_tracking.hpp"

namespace flapsim {
namespace {

// Nodal translations (u, v, w per node) of each mode, one column per mode, (3 n_nodes x n_modes).
Eigen::MatrixXd translations(const FeModel& model, const std::vector<Mode>& modes) {
  Eigen::MatrixXd t(3 * model.dofs.node_count(), static_cast<Eigen::Index>(modes.size()));
  for (std::size_t k = 0; k < modes.size(); ++k) {
    const NodalField field = model.dofs.scatter(modes[k].shape);
    t.col(static_cast<Eigen::Index>(k)) = field.topRows<3>().reshaped();
  }
  return t;
}

}  // namespace

Eigen::MatrixXd mac_matrix(const FeModel& a, const std::vector<Mode>& a_modes, const FeModel& b,
                           const std::vector<Mode>& b_modes) {
  const Eigen::MatrixXd ta = translations(a, a_modes), tb = translations(b, b_modes);
  const Eigen::MatrixXd cross = ta.transpose() * tb;
  const Eigen::VectorXd na = ta.colwise().squaredNorm(), nb = tb.colwise().squaredNorm();
  return cross.cwiseAbs2().array() / (na * nb.transpose()).array();
}

std::vector<int> pair_modes(const Eigen::MatrixXd& mac, double min_mac) {
  std::vector<int> pairing(static_cast<std::size_t>(mac.rows()), -1);
  Eigen::MatrixXd open = mac;
  for (Eigen::Index k = 0; k < std::min(mac.rows(), mac.cols()); ++k) {
    Eigen::Index row = 0, col = 0;
    if (open.maxCoeff(&row, &col) < min_mac) break;
    pairing[static_cast<std::size_t>(row)] = static_cast<int>(col);
    open.row(row).setConstant(-1.0);
    open.col(col).setConstant(-1.0);
  }
  return pairing;
}

}  // namespace flapsim
