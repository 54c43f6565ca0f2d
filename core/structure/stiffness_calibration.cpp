#include "core/structure/stiffness_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include <Eigen/Cholesky>

#include "core/common/errors.hpp"
#include "core/common/format.hpp"
#include "core/structure/mode_tracking.hpp"

namespace flapsim {
namespace {

constexpr double kMinDamping = 1e-12;  // keeps the damped normal matrix positive definite when J^T J is singular
constexpr double kRounding = 1e-15;    // a predicted relative reduction below this is rounding

// The modes the targets follow are the lowest ones: no untargeted mode below or among them.
bool tracked_are_lowest(std::vector<int> tracked) {
  std::sort(tracked.begin(), tracked.end());
  for (std::size_t k = 0; k < tracked.size(); ++k)
    if (tracked[k] != static_cast<int>(k)) return false;
  return true;
}

// One point of the fit: its modes, the targets' tracked modes among them, residuals and Jacobian in x = ln p.
struct Evaluation {
  Eigen::VectorXd p;         // parameter values, (n_param)
  Eigen::VectorXd x;         // ln p, (n_param)
  std::vector<Mode> modes;   // lowest first
  std::vector<int> tracked;  // (n_target), index into modes; -1 where tracking was lost
  Eigen::VectorXd r;         // ln(f_k / target_k), then the prior's rows if any, (n_target [+ n_param])
  Eigen::MatrixXd J;         // dr/dx, (r.size() x n_param)
  double cost = 0;

  bool lost() const { return std::find(tracked.begin(), tracked.end(), -1) != tracked.end(); }
  bool lowest() const { return tracked_are_lowest(tracked); }
  Eigen::VectorXd frequencies() const {
    Eigen::VectorXd f(static_cast<Eigen::Index>(tracked.size()));
    for (std::size_t k = 0; k < tracked.size(); ++k) f[static_cast<Eigen::Index>(k)] = modes[tracked[k]].frequency_hz;
    return f;
  }
};

class Fit {
 public:
  Fit(const StiffnessParametrisation& parametrisation, const std::vector<FrequencyTarget>& targets,
      const CalibrationSettings& settings)
      : parametrisation_(parametrisation), targets_(targets), settings_(settings),
        model_(parametrisation.model_at(parametrisation.initial())), start_(parametrisation.initial().array().log()) {
    const int available = model_.dofs.size() - 1;
    if (targets.empty()) throw InputError(model_label(model_.wing) + ": calibration: no target frequencies");
    for (const auto& t : targets)
      if (!(t.frequency_hz > 0.0))
        throw InputError(model_label(model_.wing) + ": calibration: target frequencies must be positive, got " +
                         format_number(t.frequency_hz) + " Hz");
    if (static_cast<int>(targets.size()) > available)
      throw InputError(model_label(model_.wing) + ": calibration: " + std::to_string(targets.size()) +
                       " target frequencies, but the model has " + std::to_string(available) + " modes");
    modes_ = std::min(static_cast<int>(targets.size()) + std::max(settings.extra_modes, 0), available);
  }

  const FeModel& model() const { return model_; }
  int modes() const { return modes_; }

  // The start: the uncalibrated model's modes, each target following the mode `tracked` names.
  Evaluation start(std::vector<Mode> modes, std::vector<int> tracked) const {
    Evaluation e;
    e.p = parametrisation_.initial();
    e.modes = std::move(modes);
    e.tracked = std::move(tracked);
    fill_residuals(e);
    return e;
  }

  // A trial point p: its modes, each target following the mode that pairs with its mode at `current`
  // (no residuals if some target's mode finds no pair).
  Evaluation evaluate(const Eigen::VectorXd& p, const Evaluation& current) {
    ++analyses_;
    Evaluation e;
    e.p = p;
    const FeModel model = parametrisation_.model_at(p);
    e.modes = modal_analysis(model, {.modes = modes_});
    const std::vector<int> pairing = pair_modes(mac_matrix(model, current.modes, model, e.modes), settings_.min_mac);
    for (int k : current.tracked) e.tracked.push_back(pairing[k]);
    if (!e.lost()) fill_residuals(e);
    return e;
  }

  int analyses() const { return analyses_; }

 private:
  void fill_residuals(Evaluation& e) const {
    e.x = e.p.array().log();
    const auto n = static_cast<Eigen::Index>(targets_.size()), m = e.p.size();
    std::vector<Mode> followed;
    for (int k : e.tracked) followed.push_back(e.modes[k]);
    const Eigen::MatrixXd s = parametrisation_.eigenvalue_sensitivities(followed);  // d(omega^2)/dp
    const bool prior = settings_.prior_weight > 0.0;
    e.r.resize(n + (prior ? m : 0));
    e.J.resize(e.r.size(), m);
    for (Eigen::Index k = 0; k < n; ++k) {
      e.r[k] = std::log(followed[k].frequency_hz / targets_[k].frequency_hz);
      for (Eigen::Index i = 0; i < m; ++i) e.J(k, i) = e.p[i] * s(k, i) / (2.0 * followed[k].eigenvalue);
    }
    if (prior) {  // Tikhonov rows w ln(p / p_start)
      e.r.tail(m) = settings_.prior_weight * (e.x - start_);
      e.J.bottomRows(m) = settings_.prior_weight * Eigen::MatrixXd::Identity(m, m);
    }
    e.cost = 0.5 * e.r.squaredNorm();
  }

  const StiffnessParametrisation& parametrisation_;
  const std::vector<FrequencyTarget>& targets_;
  const CalibrationSettings& settings_;
  FeModel model_;  // the uncalibrated model (its dofs serve every iterate)
  Eigen::VectorXd start_;  // ln p at the start, (n_param)
  int modes_ = 0;
  int analyses_ = 0;
};

// Each target's mode among the uncalibrated model's: labelled targets first, then the others by
// increasing frequency onto the lowest modes left.
std::vector<int> initial_assignment(const FeModel& model, const std::vector<Mode>& modes,
                                    const std::vector<FrequencyTarget>& targets) {
  std::vector<int> tracked(targets.size(), -1);
  std::vector<bool> taken(modes.size(), false);
  for (std::size_t k = 0; k < targets.size(); ++k) {
    if (!targets[k].kind) continue;
    const auto it = std::find_if(modes.begin(), modes.end(), [&](const Mode& m) {
      return m.kind == *targets[k].kind && m.order == targets[k].order;
    });
    Mode wanted;
    wanted.kind = *targets[k].kind;
    wanted.order = targets[k].order;
    if (it == modes.end())
      throw InputError(model_label(model.wing) + ": calibration: no " + wanted.label() + " among the " +
                       std::to_string(modes.size()) + " lowest modes of the uncalibrated model");
    const auto index = static_cast<std::size_t>(it - modes.begin());
    if (taken[index]) throw InputError(model_label(model.wing) + ": calibration: two targets follow the " + wanted.label());
    taken[index] = true;
    tracked[k] = static_cast<int>(index);
  }
  std::vector<std::size_t> order(targets.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return targets[a].frequency_hz < targets[b].frequency_hz; });
  for (std::size_t k : order) {
    if (tracked[k] >= 0) continue;
    const auto free = static_cast<std::size_t>(std::find(taken.begin(), taken.end(), false) - taken.begin());
    taken[free] = true;
    tracked[k] = static_cast<int>(free);
  }
  return tracked;
}

CalibrationIterate iterate_of(const Evaluation& e, double damping, int rejected) {
  return {e.p, e.frequencies(), e.cost, damping, rejected};
}

using Outcome = std::optional<std::pair<CalibrationStatus, std::string>>;

// Bounded Levenberg-Marquardt in x = ln p: unknowns at a bound that the gradient pushes outward are held,
// the others take the damped Gauss-Newton step, and the point is projected back into the box. Nielsen's
// damping update (H. B. Nielsen, Damping parameter in Marquardt's method, IMM DTU, 1999).
class LevenbergMarquardt {
 public:
  LevenbergMarquardt(Fit& fit, const StiffnessParametrisation& parametrisation, const CalibrationSettings& settings,
                     Evaluation start)
      : fit_(fit), settings_(settings), lower_(parametrisation.lower()), upper_(parametrisation.upper()),
        lo_(lower_.array().log()), hi_(upper_.array().log()), current_(std::move(start)),
        damping_(settings.initial_damping), keep_lowest_(settings.keep_targets_lowest && current_.lowest()) {}

  const Evaluation& current() const { return current_; }
  Evaluation take_current() { return std::move(current_); }

  // One accepted step (appended to `history`), or why the iteration stops.
  Outcome step(std::vector<CalibrationIterate>& history) {
    if (current_.cost < settings_.cost_tolerance) return stop(CalibrationStatus::Converged, "targets met to rounding");
    const Eigen::VectorXd g = current_.J.transpose() * current_.r;
    std::vector<Eigen::Index> free;  // unknowns the gradient does not hold at a bound
    double cosine = 0.0;             // largest |cos| of the angle between r and a free column of J (MINPACK's gtol)
    for (Eigen::Index i = 0; i < g.size(); ++i) {
      if ((current_.x[i] <= lo_[i] && g[i] > 0) || (current_.x[i] >= hi_[i] && g[i] < 0)) continue;
      free.push_back(i);
      if (const double norm = current_.J.col(i).norm(); norm > 0.0)
        cosine = std::max(cosine, std::abs(g[i]) / (norm * current_.r.norm()));
    }
    if (cosine < settings_.gradient_tolerance)
      return stop(CalibrationStatus::Converged, "residuals orthogonal to every free direction (a bounded minimum)");
    if (static_cast<int>(history.size()) > settings_.max_iterations)
      return stop(CalibrationStatus::IterationLimit,
                  std::to_string(settings_.max_iterations) + " steps without convergence");
    const auto nf = static_cast<Eigen::Index>(free.size());
    Eigen::MatrixXd JF(current_.J.rows(), nf);
    Eigen::VectorXd gF(nf);
    for (Eigen::Index j = 0; j < nf; ++j) {
      JF.col(j) = current_.J.col(free[j]);
      gF[j] = g[free[j]];
    }
    const Eigen::MatrixXd normal = JF.transpose() * JF;
    // Marquardt's scaling: damping in proportion to each unknown's own curvature (floored where it has none).
    const Eigen::VectorXd scale = normal.diagonal().cwiseMax(1e-12 * normal.diagonal().maxCoeff() + kMinDamping);
    int blocked = 0;  // trial steps rejected because the modes could not follow them
    for (int rejected = 0; damping_ <= settings_.max_damping; ++rejected) {
      const Eigen::VectorXd dF = -(normal + damping_ * Eigen::MatrixXd(scale.asDiagonal())).ldlt().solve(gF);
      Eigen::VectorXd x = current_.x;
      for (Eigen::Index j = 0; j < nf; ++j) x[free[j]] += dF[j];
      x = x.cwiseMax(lo_).cwiseMin(hi_);
      Eigen::VectorXd p = x.array().exp();
      for (Eigen::Index i = 0; i < x.size(); ++i)  // on a bound: the bound itself, not exp(ln bound)
        p[i] = x[i] == lo_[i] ? lower_[i] : x[i] == hi_[i] ? upper_[i] : p[i];
      const Eigen::VectorXd step = x - current_.x;
      const double predicted = current_.cost - 0.5 * (current_.r + current_.J * step).squaredNorm();
      if (predicted <= kRounding * current_.cost) {
        if (blocked == 0) return stop(CalibrationStatus::Converged, "no step lowers the cost above rounding (a minimum)");
        return stop(CalibrationStatus::Stalled, "every step that lowers the cost loses a target's mode or brings an "
                                                "untargeted mode among the targets");
      }
      std::optional<Evaluation> trial;
      try {
        trial = fit_.evaluate(p, current_);
      } catch (const NumericalError& e) {
        return stop(CalibrationStatus::NumericalFailure, e.what());
      }
      const bool admissible = !trial->lost() && (!keep_lowest_ || trial->lowest());
      blocked += !admissible;
      const double rho = admissible ? (current_.cost - trial->cost) / predicted : -1.0;
      if (!(rho > 1e-4)) {  // no gain, a mode lost or an untargeted mode among the targets: a shorter step
        damping_ *= growth_;
        growth_ *= 2.0;
        continue;
      }
      history.push_back(iterate_of(*trial, damping_, rejected));
      if (settings_.on_step) settings_.on_step(history.back());
      damping_ = std::max(kMinDamping, damping_ * std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3)));
      growth_ = 2.0;
      const double reduction = (current_.cost - trial->cost) / current_.cost;
      current_ = std::move(*trial);
      if (step.cwiseAbs().maxCoeff() < settings_.step_tolerance)
        return stop(CalibrationStatus::Converged, "step below tolerance");
      if (reduction < settings_.reduction_tolerance && predicted / (current_.cost + predicted) < settings_.reduction_tolerance)
        return stop(CalibrationStatus::Converged, "relative cost reduction below tolerance");
      return std::nullopt;
    }
    return stop(CalibrationStatus::Stalled, "no step lowers the cost with the modes tracked (damping above " +
                                                format_number(settings_.max_damping) + ")");
  }

 private:
  static Outcome stop(CalibrationStatus status, std::string message) { return std::pair{status, std::move(message)}; }

  Fit& fit_;
  const CalibrationSettings& settings_;
  Eigen::VectorXd lower_, upper_;  // bounds of p, (n_param)
  Eigen::VectorXd lo_, hi_;        // bounds of x = ln p, (n_param)
  Evaluation current_;
  double damping_, growth_ = 2.0;
  bool keep_lowest_;  // reject steps that let an untargeted mode below a target's (the start has none)
};

}  // namespace

const char* calibration_status_name(CalibrationStatus status) {
  switch (status) {
    case CalibrationStatus::Converged: return "converged";
    case CalibrationStatus::IterationLimit: return "iteration limit";
    case CalibrationStatus::Stalled: return "stalled";
    case CalibrationStatus::NumericalFailure: return "numerical failure";
  }
  return "";
}

double CalibrationIterate::max_relative_error(const std::vector<FrequencyTarget>& targets) const {
  double worst = 0.0;
  for (std::size_t k = 0; k < targets.size(); ++k)
    worst = std::max(worst, std::abs(frequencies_hz[static_cast<Eigen::Index>(k)] / targets[k].frequency_hz - 1.0));
  return worst;
}

double CalibrationResult::max_relative_error(const std::vector<FrequencyTarget>& targets) const {
  return history.back().max_relative_error(targets);
}

bool CalibrationResult::tracked_modes_are_lowest() const { return tracked_are_lowest(tracked); }

CalibrationResult calibrate_stiffness(const StiffnessParametrisation& parametrisation,
                                      const std::vector<FrequencyTarget>& targets,
                                      const CalibrationSettings& settings) {
  Fit fit(parametrisation, targets, settings);
  CalibrationResult result;
  result.initial_modes = modal_analysis(fit.model(), {.modes = fit.modes()});
  result.initial_tracked = initial_assignment(fit.model(), result.initial_modes, targets);
  LevenbergMarquardt lm(fit, parametrisation, settings, fit.start(result.initial_modes, result.initial_tracked));
  result.history.push_back(iterate_of(lm.current(), 0.0, 0));
  Outcome outcome;
  do outcome = lm.step(result.history);
  while (!outcome);
  result.status = outcome->first;
  result.message = outcome->second;
  Evaluation best = lm.take_current();
  result.parameters = best.p;
  result.modes = std::move(best.modes);
  result.tracked = std::move(best.tracked);
  result.mac = mac_matrix(parametrisation.model_at(result.parameters), result.modes, fit.model(), result.initial_modes);
  result.modal_analyses = fit.analyses() + 1;
  return result;
}

}  // namespace flapsim
