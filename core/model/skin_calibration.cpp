#include "core/model/skin_calibration.hpp"

#include <cmath>
#include <string>

#include <Eigen/Dense>

#include "core/common/errors.hpp"
#include "core/model/mass_properties.hpp"

namespace flapsim {
namespace {

// (mass, ∫ y dm, ∫ y^2 dm) of the whole model, rows scaled by span^-p so they are of one order.
Eigen::Vector3d moments(const WingModel& model) {
  MassMoments total;
  for (const auto& e : model.elements) total += element_mass_moments(model, e);
  const double span = model.span();
  return {total.mass, total.first_y / span, total.second_y / (span * span)};
}

}  // namespace

std::vector<double> calibrate_skin_profile(const WingModel& model, int section, const std::vector<double>& knots,
                                           const MassTargets& targets) {
  const int n = static_cast<int>(knots.size());
  if (n < 3) throw InputError("skin calibration", 0, "needs at least 3 profile knots, got " + std::to_string(n));
  if (section < 0 || section >= static_cast<int>(model.skin_sections.size()))
    throw InputError("skin calibration", 0, "no skin section " + std::to_string(section));

  // The moments are affine in the knot thicknesses: base (all zero) plus one column per unit knot.
  WingModel probe = model;
  SkinSection& skin = probe.skin_sections[section];
  skin.profile_fraction = knots;
  skin.profile_thickness.assign(n, 0.0);
  const Eigen::Vector3d base = moments(probe);
  Eigen::MatrixXd A(3, n);
  for (int k = 0; k < n; ++k) {
    skin.profile_thickness.assign(n, 0.0);
    skin.profile_thickness[k] = 1.0;
    A.col(k) = moments(probe) - base;
  }
  const double span = model.span();
  const double m = targets.mass;
  const Eigen::Vector3d wanted(m, m * targets.centre_of_mass_y / span,
                               m * std::pow(targets.radius_of_gyration / span, 2));

  // Smoothest profile meeting the targets: minimise |D t|^2 subject to A t = wanted (Lagrange multipliers),
  // D the second-difference operator. The thicknesses are scaled so that A's entries are of order one.
  const double unit = 1.0 / A.cwiseAbs().maxCoeff();
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(n - 2, n);
  for (int k = 0; k + 2 < n; ++k) D(k, k) = 1, D(k, k + 1) = -2, D(k, k + 2) = 1;
  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(n + 3, n + 3);
  kkt.topLeftCorner(n, n) = D.transpose() * D;
  kkt.topRightCorner(n, 3) = (A * unit).transpose();
  kkt.bottomLeftCorner(3, n) = A * unit;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + 3);
  rhs.tail(3) = wanted - base;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(kkt);
  if (lu.rank() < n + 3)
    throw NumericalError("skin calibration: the targets do not determine the profile (singular system)");
  const Eigen::VectorXd t = lu.solve(rhs).head(n) * unit;
  for (int k = 0; k < n; ++k)
    if (!(t[k] > 0))
      throw NumericalError("skin calibration: meeting the targets needs a non-positive thickness (" +
                           std::to_string(t[k]) + " m) at knot " + std::to_string(knots[k]));
  return {t.data(), t.data() + n};
}

}  // namespace flapsim
