// A periodic interpolating spline of odd degree (quintic by default) through the samples of one period:
// the smooth form tabulated kinematics take (docs/conventions.md: `t_over_T,...`). Knots sit at the samples; the
// spline is C^(degree-1) everywhere, across the period boundary too, and its rate and acceleration are
// analytic (derivatives of the B-spline sum), never finite differences.
//
// Periodic interpolation at the knots by an odd degree 2m+1 is uniquely solvable for any knot spacing: a
// periodic spline vanishing at every knot has, by m partial integrations, integral (s^(m+1))^2 =
// +-sum_i s^(2m+1)|_i (s(t_i+1) - s(t_i)) = 0, so it is a periodic polynomial, a constant, zero.
#pragma once

#include <array>
#include <vector>

#include "core/kinematics/periodic_signal.hpp"

namespace flapsim {

class PeriodicSpline final : public PeriodicSignal {
 public:
  static constexpr int kMaxDegree = 7;

  // `times` strictly increasing and spanning less than one `period` (s); `values` at those times. Needs
  // degree 3, 5 or 7 and at least degree + 1 samples; throws std::invalid_argument otherwise
  // (file data are checked, with file and line, by the loader before they get here).
  PeriodicSpline(std::vector<double> times, const std::vector<double>& values, double period, int degree = 5);

  SignalValue at(double t) const override;
  double period() const override { return period_; }
  int degree() const { return degree_; }

 private:
  using Basis = std::array<double, kMaxDegree + 1>;
  // Knot i of the periodic extension: times_[i mod n] + floor(i / n) * period.
  double knot(long i) const;
  long wrap(long i) const;
  // The nonzero B-splines of degrees degree-2, degree-1 and degree at t in [knot(s), knot(s+1)):
  // entry k of degree d is N_{s-d+k, d}(t).
  void basis(long s, double t, Basis& deg_p, Basis& deg_p1, Basis& deg_p2) const;

  int degree_;
  double period_;
  std::vector<double> times_;  // knots in one period, (n)
  std::vector<double> c0_;     // B-spline coefficients of the value, (n)
  std::vector<double> c1_;     // coefficients of the rate, degree - 1, (n)
  std::vector<double> c2_;     // coefficients of the acceleration, degree - 2, (n)
};

}  // namespace flapsim
