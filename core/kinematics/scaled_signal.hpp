// A periodic signal with its swing about the mean and its rate changed: g(t) = m + a (f(s t) - m), where
// m is f's mean over a period, a the amplitude factor and s the time factor (s > 1: faster, period / s).
// What an interactive session does to a case's root angles when a slider changes an amplitude or the
// frequency.
#pragma once

#include <memory>

#include "core/kinematics/periodic_signal.hpp"

namespace flapsim {

// The mean and half the peak-to-peak swing of `signal` over one period, from 1024 even samples (exact
// for a Fourier series of degree < 512; a periodic spline is smooth enough for it).
struct SignalSwing {
  double mean = 0, amplitude = 0;
};
SignalSwing signal_swing(const PeriodicSignal& signal);

class ScaledSignal final : public PeriodicSignal {
 public:
  // Throws InputError unless time_factor > 0.
  ScaledSignal(std::shared_ptr<const PeriodicSignal> base, double amplitude_factor, double time_factor);
  SignalValue at(double t) const override;
  double period() const override { return base_->period() / time_factor_; }

 private:
  std::shared_ptr<const PeriodicSignal> base_;
  double mean_, amplitude_factor_, time_factor_;
};

}  // namespace flapsim
