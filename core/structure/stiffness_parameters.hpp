// The quantities a stiffness calibration fits, and the stiffness matrix as a function of them
// (docs/structure.md, "Calibration"). K is linear in every corrugation factor and root spring:
// K(p) = K_0 + sum_i p_i dK/dp_i, where dK/dp_i is parameter i's own assembled contribution at unit value
// (assembled once, no finite differences). No parameter enters M.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/structure/fe_model.hpp"
#include "core/structure/modal_analysis.hpp"

namespace flapsim {

// One fitted value, given either to zone terms (a dimensionless corrugation factor) or to root springs
// (N m/rad), never to both.
struct StiffnessParameter {
  std::string name;
  std::vector<std::pair<int, StiffnessTerm>> zone_terms;  // (index into wing.stiffness_zones, term)
  std::vector<int> spring_nodes;                          // indices of clamped nodes that hold a root spring
  double lower = 0, upper = 0;                            // bounds, 0 < lower <= upper
};

// One parameter tying every term the listed zones' elements have (beam bending and torsion on veins, plate
// bending on skin when `skin` is the plate): the paper's single factor, over a region of the wing.
StiffnessParameter tied_zone_factor(const WingModel& wing, SkinModel skin, std::string name,
                                    const std::vector<int>& zones, double lower, double upper);
// One parameter for the springs of every clamped node that holds one.
StiffnessParameter root_spring_parameter(const WingModel& wing, double lower, double upper);

class StiffnessParametrisation {
 public:
  // Throws InputError naming the parameter for bounds that are not 0 < lower <= upper, a zone that does
  // not exist, a term or spring claimed by two parameters, a node without a root spring, a parameter that
  // mixes factors and springs or scales nothing on this model (e.g. plate bending with a membrane skin),
  // terms tied together that start from different values, and a starting value outside the bounds.
  StiffnessParametrisation(const WingModel& wing, const StructureOptions& options,
                           std::vector<StiffnessParameter> parameters);

  int size() const { return static_cast<int>(parameters_.size()); }
  const std::vector<StiffnessParameter>& parameters() const { return parameters_; }
  // The values the wing holds: its zone factors (an unset one is the wing-wide factor) and root springs, (n_param).
  const Eigen::VectorXd& initial() const { return initial_; }
  Eigen::VectorXd lower() const;  // (n_param)
  Eigen::VectorXd upper() const;  // (n_param)

  // The wing with the parameters' zone factors and root springs set to p, (n_param).
  WingModel wing_at(const Eigen::VectorXd& p) const;
  // K(p) = K_0 + sum_i p_i dK/dp_i, with the wing's M and dofs; equal to assemble_fe_model(wing_at(p)) up
  // to rounding.
  FeModel model_at(const Eigen::VectorXd& p) const;
  const SparseMatrix& stiffness_derivative(int i) const { return derivatives_[i]; }  // (n_dof x n_dof)

  // d(omega_k^2)/dp_i = phi_k^T (dK/dp_i - omega_k^2 dM/dp_i) phi_k for mass-normalised phi_k (Fox & Kapoor,
  // AIAA J. 6, 1968); dM/dp = 0 here, so phi_k^T dK/dp_i phi_k. (n_modes x n_param)
  Eigen::MatrixXd eigenvalue_sensitivities(const std::vector<Mode>& modes) const;

 private:
  std::vector<StiffnessParameter> parameters_;
  Eigen::VectorXd initial_;
  FeModel base_;  // the wing, its options and dofs, M, and K_0 (every parametrised term and spring at 0)
  std::vector<SparseMatrix> derivatives_;  // (n_param) of (n_dof x n_dof)
};

}  // namespace flapsim
