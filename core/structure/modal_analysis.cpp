#include "core/structure/modal_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include "core/common/errors.hpp"
#include "core/structure/mode_classification.hpp"
#include "core/structure/singular_stiffness.hpp"
#include "core/structure/sparse_cholesky.hpp"

namespace flapsim {
namespace {

// y = (K - sigma M)^-1 x through a CHOLMOD factor: the operator Spectra's shift-invert mode needs.
class ShiftInvertOperator {
 public:
  using Scalar = double;

  explicit ShiftInvertOperator(const FeModel& model) : model_(model) {}
  Eigen::Index rows() const { return model_.K.rows(); }
  Eigen::Index cols() const { return model_.K.cols(); }

  void set_shift(double sigma) {
    if (sigma >= 0.0) require_supported(model_);  // K - sigma M is singular or indefinite otherwise
    const SparseMatrix shifted = model_.K - sigma * model_.M;
    if (cholesky_.factorize(shifted)) return;
    if (sigma == 0.0) throw_singular_stiffness(model_);
    throw NumericalError(model_label(model_.wing) + ": K - sigma M is not positive definite for the shift sigma = " +
                         std::to_string(sigma) + " (rad/s)^2");
  }
  void perform_op(const double* x, double* y) const { cholesky_.solve(x, y); }

 private:
  const FeModel& model_;
  SparseCholesky cholesky_;
};

}  // namespace

std::string Mode::label() const {
  if (kind == ModeKind::RigidBody) return "rigid body";
  const int tens = order % 100;
  const char* suffix = (tens >= 11 && tens <= 13) ? "th"
                       : order % 10 == 1          ? "st"
                       : order % 10 == 2          ? "nd"
                       : order % 10 == 3          ? "rd"
                                                  : "th";
  const char* name = kind == ModeKind::Bending ? "bending" : kind == ModeKind::Torsion ? "torsion" : "in-plane";
  return std::to_string(order) + suffix + " " + name;
}

std::optional<ModeLabel> parse_mode_label(const std::string& text) {
  const std::size_t digits = text.find_first_not_of("0123456789");
  if (digits == 0 || digits == std::string::npos || digits > 4) return std::nullopt;
  Mode mode;
  mode.order = std::stoi(text.substr(0, digits));
  for (ModeKind kind : {ModeKind::Bending, ModeKind::Torsion, ModeKind::InPlane}) {
    mode.kind = kind;
    if (mode.order > 0 && mode.label() == text) return ModeLabel{kind, mode.order};
  }
  return std::nullopt;
}

std::vector<Mode> modal_analysis(const FeModel& model, const ModalOptions& options) {
  const int n = model.dofs.size();
  if (options.modes < 1 || options.modes > n - 1)
    throw InputError(model_label(model.wing), 0,
                     std::to_string(options.modes) + " modes asked for, but the model has " + std::to_string(n) +
                         " dof (at most " + std::to_string(std::max(n - 1, 0)) + " modes)");
  ShiftInvertOperator op(model);
  Spectra::SparseSymMatProd<double> mass(model.M);
  const int subspace = std::min(n, std::max(2 * options.modes + 1, 20));
  Spectra::SymGEigsShiftSolver<ShiftInvertOperator, Spectra::SparseSymMatProd<double>, Spectra::GEigsMode::ShiftInvert>
      solver(op, mass, options.modes, subspace, options.shift);
  solver.init();
  solver.compute(Spectra::SortRule::LargestMagn, 1000, 1e-10);
  if (solver.info() != Spectra::CompInfo::Successful)
    throw NumericalError(model_label(model.wing) + ": modal analysis did not converge for " +
                         std::to_string(options.modes) + " modes");
  const Eigen::VectorXd values = solver.eigenvalues();
  const Eigen::MatrixXd vectors = solver.eigenvectors();
  std::vector<Mode> modes(values.size());
  for (int k = 0; k < values.size(); ++k) {
    Mode& mode = modes[k];
    mode.eigenvalue = values[k];
    mode.frequency_hz = std::sqrt(std::max(values[k], 0.0)) / (2.0 * std::numbers::pi);
    mode.shape = vectors.col(k);
  }
  std::sort(modes.begin(), modes.end(), [](const Mode& a, const Mode& b) { return a.eigenvalue < b.eigenvalue; });
  for (Mode& mode : modes) {  // sign: the largest translation positive
    Eigen::Index largest = 0;
    for (int k = 0; k < n; ++k)
      if (model.dofs.dof_of(k) <= Dof::W && std::abs(mode.shape[k]) > std::abs(mode.shape[largest])) largest = k;
    if (mode.shape[largest] < 0) mode.shape = -mode.shape;
  }
  classify_modes(model, modes);
  return modes;
}

}  // namespace flapsim
