#include "core/kinematics/twist.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/errors.hpp"

namespace flapsim {

std::optional<TwistProfileProblem> twist_profile_problem(const std::vector<double>& eta,
                                                         const std::vector<double>& fraction) {
  if (eta.size() < 2)
    return TwistProfileProblem{"eta", "expected at least 2 stations (root to tip), got " + std::to_string(eta.size())};
  if (fraction.size() != eta.size())
    return TwistProfileProblem{"fraction", "expected " + std::to_string(eta.size()) + " fractions (one per station), got " +
                                               std::to_string(fraction.size())};
  for (std::size_t k = 0; k < eta.size(); ++k) {
    const std::string entry = " (entry " + std::to_string(k + 1) + ")";
    if (!(eta[k] >= 0 && eta[k] <= 1)) return TwistProfileProblem{"eta", "expected stations in [0, 1]" + entry};
    if (k > 0 && !(eta[k] > eta[k - 1])) return TwistProfileProblem{"eta", "expected strictly increasing stations" + entry};
    if (!std::isfinite(fraction[k])) return TwistProfileProblem{"fraction", "expected finite fractions" + entry};
  }
  return std::nullopt;
}

SpanwiseTwist::SpanwiseTwist(std::shared_ptr<const PeriodicSignal> tip_twist, double span)
    : tip_twist_(std::move(tip_twist)), span_(span) {
  if (!tip_twist_) throw InputError("twist", 0, "missing tip twist signal");
  if (!(span > 0)) throw InputError("twist", 0, "expected a positive span");
}

SpanwiseTwist::SpanwiseTwist(std::shared_ptr<const PeriodicSignal> tip_twist, double span, std::vector<double> eta,
                             std::vector<double> fraction, const std::string& source)
    : SpanwiseTwist(std::move(tip_twist), span) {
  if (const auto problem = twist_profile_problem(eta, fraction))
    throw InputError(source, 0, std::string(problem->key) + ": " + problem->what);
  eta_ = std::move(eta);
  fraction_ = std::move(fraction);
}

double SpanwiseTwist::fraction(double y) const {
  const double eta = y / span_;
  if (eta_.empty()) return eta;
  if (eta <= eta_.front()) return fraction_.front();
  if (eta >= eta_.back()) return fraction_.back();
  const std::size_t k = std::upper_bound(eta_.begin(), eta_.end(), eta) - eta_.begin();
  const double u = (eta - eta_[k - 1]) / (eta_[k] - eta_[k - 1]);
  return fraction_[k - 1] + u * (fraction_[k] - fraction_[k - 1]);
}

SignalValue SpanwiseTwist::at(double y, double t) const {
  const SignalValue tip = tip_twist_->at(t);
  const double g = fraction(y);
  return {g * tip.value, g * tip.rate, g * tip.accel};
}

void SpanwiseTwist::apply(std::span<const Vec3> r_a, double t, std::span<PointMotion> out) const {
  const SignalValue tip = tip_twist_->at(t);
  for (std::size_t k = 0; k < r_a.size(); ++k) {
    const Vec3& r = r_a[k];
    const double g = fraction(r.y());
    const double tau = g * tip.value, rate = g * tip.rate, accel = g * tip.accel;
    const double c = std::cos(tau), s = std::sin(tau);
    // R2(tau)^T r: the section turned nose-up about y; d/dtau and d2/dtau2 of it give the rates.
    const Vec3 p(c * r.x() + s * r.z(), r.y(), -s * r.x() + c * r.z());
    const Vec3 dp(-s * r.x() + c * r.z(), 0.0, -c * r.x() - s * r.z());
    const Vec3 d2p(-p.x(), 0.0, -p.z());
    out[k].position = p;
    out[k].velocity = rate * dp;
    out[k].acceleration = accel * dp + rate * rate * d2p;
  }
}

}  // namespace flapsim
