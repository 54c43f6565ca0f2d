#include "core/kinematics/scaled_signal.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/errors.hpp"

namespace flapsim {

SignalSwing signal_swing(const PeriodicSignal& signal) {
  const double period = signal.period();
  if (!std::isfinite(period)) {
    const double v = signal.at(0).value;
    return {v, 0.0};
  }
  constexpr int kSamples = 1024;
  double sum = 0, lo = signal.at(0).value, hi = lo;
  for (int k = 0; k < kSamples; ++k) {
    const double v = signal.at(period * k / kSamples).value;
    sum += v;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return {sum / kSamples, 0.5 * (hi - lo)};
}

ScaledSignal::ScaledSignal(std::shared_ptr<const PeriodicSignal> base, double amplitude_factor, double time_factor)
    : base_(std::move(base)), mean_(signal_swing(*base_).mean), amplitude_factor_(amplitude_factor),
      time_factor_(time_factor) {
  if (!(time_factor > 0)) throw InputError("time factor", 0, "expected a positive factor");
}

SignalValue ScaledSignal::at(double t) const {
  const SignalValue f = base_->at(time_factor_ * t);
  const double a = amplitude_factor_, s = time_factor_;
  return {mean_ + a * (f.value - mean_), a * s * f.rate, a * s * s * f.accel};
}

}  // namespace flapsim
