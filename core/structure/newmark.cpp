#include "core/structure/newmark.hpp"

#include <numbers>

#include "core/common/errors.hpp"

namespace flapsim {

NewmarkStepper::NewmarkStepper(const FeModel& model, double dt, double stiffness_damping)
    : model_(model), dt_(dt), damping_(stiffness_damping) {
  if (!(dt > 0)) throw InputError("structural time step: expected dt > 0");
  if (!(stiffness_damping >= 0)) throw InputError("structural damping: expected a constant >= 0");
  const SparseMatrix effective = (1 + 2 * damping_ / dt_) * model.K + (4 / (dt_ * dt_)) * model.M;
  if (!effective_.factorize(effective))
    throw InputError("structural dynamics: the effective stiffness K + 4 M / dt^2 is not positive definite");
}

NewmarkState NewmarkStepper::rest() const {
  const auto n = model_.K.rows();
  return {Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
}

Eigen::VectorXd NewmarkStepper::solve(const Eigen::VectorXd& load, const NewmarkState& s) const {
  // Bathe (9.28)-(9.29) with beta = 1/4, gamma = 1/2: the inertia and damping of the predicted motion.
  const Eigen::VectorXd inertia = (4 / (dt_ * dt_)) * s.q + (4 / dt_) * s.v + s.a;
  const Eigen::VectorXd damping = damping_ * ((2 / dt_) * s.q + s.v);
  return effective_.solve(load + model_.M * inertia + model_.K * damping);
}

Eigen::VectorXd NewmarkStepper::rate(const NewmarkState& s, const Eigen::VectorXd& q_next) const {
  return (2 / dt_) * (q_next - s.q) - s.v;
}

NewmarkState NewmarkStepper::advance(const NewmarkState& s, const Eigen::VectorXd& q_next) const {
  NewmarkState n;
  n.q = q_next;
  n.a = (4 / (dt_ * dt_)) * (q_next - s.q) - (4 / dt_) * s.v - s.a;
  n.v = rate(s, q_next);  // = v + dt (a + a_next) / 2
  return n;
}

double stiffness_damping_for(double ratio, double frequency_hz) {
  return 2 * ratio / (2 * std::numbers::pi * frequency_hz);
}

}  // namespace flapsim
