// Structural dynamics of the finite-element wing, M q'' + D q' + K q = f (Smith 1996, Eq. 9 without the
// aerodynamic stiffness, which the coupling iteration supplies): Newmark's average-acceleration rule
// (beta = 1/4, gamma = 1/2; unconditionally stable, no numerical damping; Bathe, "Finite Element
// Procedures", 9.2.4) with stiffness-proportional Rayleigh damping D = c K.
#pragma once

#include <Eigen/Core>

#include "core/structure/fe_model.hpp"
#include "core/structure/sparse_cholesky.hpp"

namespace flapsim {

struct NewmarkState {
  Eigen::VectorXd q, v, a;  // deflection, its rate and acceleration over the active dofs, (n_dof) each
};

class NewmarkStepper {
 public:
  // `stiffness_damping` c >= 0 (s): a mode of circular frequency w gets the damping ratio c w / 2.
  // Throws InputError if dt <= 0 or the effective stiffness K (1 + 2c/dt) + 4 M / dt^2 is not positive definite.
  NewmarkStepper(const FeModel& model, double dt, double stiffness_damping);

  NewmarkState rest() const;  // q = v = a = 0
  // The deflection at t_(n+1) under the load f_(n+1), from the state at t_n.
  Eigen::VectorXd solve(const Eigen::VectorXd& load, const NewmarkState& state) const;
  // The rate at t_(n+1) that the rule gives a deflection q_next: 2 (q_next - q) / dt - v.
  Eigen::VectorXd rate(const NewmarkState& state, const Eigen::VectorXd& q_next) const;
  // The state at t_(n+1) once its deflection is known.
  NewmarkState advance(const NewmarkState& state, const Eigen::VectorXd& q_next) const;

 private:
  const FeModel& model_;
  double dt_, damping_;
  SparseCholesky effective_;  // of K (1 + 2c/dt) + 4 M / dt^2
};

// The stiffness-proportional damping constant c that gives the mode of frequency `frequency_hz` the
// damping ratio `ratio`: c = 2 ratio / (2 pi f).
double stiffness_damping_for(double ratio, double frequency_hz);

}  // namespace flapsim
