// Model updating: the corrugation factors and root springs of a StiffnessParametrisation fitted to target
// natural frequencies by a bounded Levenberg-Marquardt iteration on the analytic eigenvalue sensitivities,
// each target following one mode by MAC from iterate to iterate (docs/structure.md, "Calibration").
//
// Unknowns x_i = ln p_i, in the box [ln lower_i, ln upper_i]; residuals r_k = ln(f_k / target_k) of the
// tracked modes, so dr_k/dx_i = p_i phi_k^T dK/dp_i phi_k / (2 omega_k^2), half the share of mode k's strain
// energy that parameter i carries (a single wing-wide factor is then linear: one step). A trial step is
// rejected, and the damping raised, when it does not lower the cost, when some target's mode finds no
// mode of the trial with MAC >= min_mac, or (keep_targets_lowest) when an untargeted mode comes below a
// target's. Stopping rules after MINPACK's lmder (More, Garbow & Hillstrom, ANL-80-74, 1980).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/structure/stiffness_parameters.hpp"

namespace flapsim {

struct FrequencyTarget {
  double frequency_hz = 0;
  // With `order`: the mode of the uncalibrated model the target follows (e.g. the 1st torsion). Unset: the
  // lowest mode no other target follows, targets taken by increasing frequency.
  std::optional<ModeKind> kind;
  int order = 1;
};

struct CalibrationIterate {
  Eigen::VectorXd parameters;      // p, (n_param)
  Eigen::VectorXd frequencies_hz;  // the tracked modes' frequencies, by target, (n_target)
  double cost = 0;                 // 1/2 sum_k ln(f_k / target_k)^2, plus the prior's terms if any
  double damping = 0;              // lambda of the step that reached it; 0 for the start
  int rejected_steps = 0;          // trial steps rejected before it

  double max_relative_error(const std::vector<FrequencyTarget>& targets) const;  // max_k |f_k / target_k - 1|
};

struct CalibrationSettings {
  int extra_modes = 6;            // modes computed beyond the targets: the candidates a tracked mode may move among
  int max_iterations = 60;        // accepted steps
  double min_mac = 0.6;           // tracking: a target's mode must pair with a trial mode at least this well
  // If the targets' modes are the lowest at the start, a trial step that brings an untargeted mode below
  // one of them is rejected: the calibrated model's lowest modes are the targets' (not merely among them).
  bool keep_targets_lowest = true;
  double initial_damping = 1e-3;  // lambda in J^T J + lambda diag(J^T J) (Marquardt's scaling)
  double max_damping = 1e10;      // a damping above this without an accepted step: stalled
  double cost_tolerance = 1e-22;  // cost 1/2 |r|^2 below this: the targets are met to rounding
  double gradient_tolerance = 1e-8;  // max |cos| between r and a free column of J: a (bounded) minimum
  double step_tolerance = 1e-10;     // accepted step in x (max norm): no further progress
  double reduction_tolerance = 1e-10;  // actual and predicted relative cost reductions of a step: no progress
  // Adds the residuals prior_weight ln(p_i / p_i,start): among the values that meet the targets the fit
  // takes those closest to the start (Tikhonov regularisation, for more parameters than targets); 0: off.
  double prior_weight = 0.0;
  // Called with each accepted step (progress lines); it may throw to stop the fit (Interrupted).
  std::function<void(const CalibrationIterate&)> on_step = nullptr;
};

enum class CalibrationStatus {
  Converged,         // targets met, or a (bounded) minimum of the cost reached
  IterationLimit,    // max_iterations accepted steps without convergence
  Stalled,           // no step lowers the cost while keeping the modes tracked
  NumericalFailure,  // a modal analysis failed at a trial point (message says which)
};
const char* calibration_status_name(CalibrationStatus status);  // "converged", "iteration limit", ...

struct CalibrationResult {
  CalibrationStatus status = CalibrationStatus::Converged;
  std::string message;                   // why the iteration stopped
  Eigen::VectorXd parameters;            // the best point (least cost), (n_param); the wing: wing_at(parameters)
  std::vector<Mode> modes;               // its modes, lowest first, (n_target + extra_modes or fewer)
  std::vector<int> tracked;              // index into `modes` of each target's mode, (n_target)
  std::vector<Mode> initial_modes;       // the uncalibrated model's modes
  std::vector<int> initial_tracked;      // index into `initial_modes` of each target's mode, (n_target)
  Eigen::MatrixXd mac;                   // MAC of `modes` (rows) against `initial_modes`, (n x n)
  std::vector<CalibrationIterate> history;  // the start and every accepted step; the best is the last
  int modal_analyses = 0;                // evaluations, rejected trials included

  double max_relative_error(const std::vector<FrequencyTarget>& targets) const;  // max_k |f_k / target_k - 1|
  // Each target's mode is the k-th lowest of `modes` (no untargeted mode below or between them).
  bool tracked_modes_are_lowest() const;
};

// Fits the parametrisation's values, from its initial() point, to the targets. Throws InputError for no
// targets, a target frequency that is not positive, more targets than the model has modes, or a labelled
// target whose mode is not among the uncalibrated model's computed modes (or is claimed twice);
// NumericalError if the uncalibrated model's modal analysis fails. A fit that does not converge returns
// its best point with the status saying so.
CalibrationResult calibrate_stiffness(const StiffnessParametrisation& parametrisation,
                                      const std::vector<FrequencyTarget>& targets,
                                      const CalibrationSettings& settings = {});

}  // namespace flapsim
