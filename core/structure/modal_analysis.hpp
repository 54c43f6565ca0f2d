// Natural modes: the lowest eigenpairs of K phi = omega^2 M phi by shift-invert Lanczos (Spectra's
// SymGEigsShiftSolver) on a CHOLMOD factor of K - sigma M, each mode classified by its shape.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/structure/fe_model.hpp"

namespace flapsim {

enum class ModeKind { Bending, Torsion, InPlane, RigidBody };

struct Mode {
  double frequency_hz = 0;
  double eigenvalue = 0;  // omega^2, (rad/s)^2
  Eigen::VectorXd shape;  // mass-normalised (phi^T M phi = 1), largest translation positive, (n_dof)
  ModeKind kind = ModeKind::Bending;
  int order = 1;  // 1-based rank among the modes of its kind

  std::string label() const;  // "1st bending", "2nd torsion", "1st in-plane", "rigid body"
};

// The kind and order a label names, as Mode::label() writes them ("1st torsion": torsion, 1; "12th
// bending"); nullopt for any other text (rigid-body modes carry no order and are not named this way).
struct ModeLabel {
  ModeKind kind;
  int order;
};
std::optional<ModeLabel> parse_mode_label(const std::string& text);

struct ModalOptions {
  int modes = 4;
  // sigma, (rad/s)^2. 0 factors K itself and needs a constrained model (a singular K throws with the
  // reason); a negative shift also handles a free model, whose rigid-body modes come out at 0 Hz.
  double shift = 0.0;
};

// The `options.modes` lowest modes, by increasing frequency. Throws InputError if more modes are asked
// for than the model has dof - 1, NumericalError if the iteration does not converge.
std::vector<Mode> modal_analysis(const FeModel& model, const ModalOptions& options);

}  // namespace flapsim
