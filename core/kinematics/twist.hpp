// Root-to-tip twist (docs/conventions.md): each section at span station y rotates about the spanwise y axis of
// {a} by tau(y, t) = tip_twist(t) g(y / span), in the sense of theta (positive: trailing edge down,
// nose-up). g is linear (g = y / span) or tabulated along the span. The wing's shape changes in {a}.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/common/types.hpp"
#include "core/kinematics/periodic_signal.hpp"
#include "core/kinematics/wing_pose.hpp"

namespace flapsim {

// What is wrong with a tabulated twist profile, if anything: the key ("eta" or "fraction") and the problem.
// A profile needs at least two stations eta, strictly increasing in [0, 1], and one finite fraction each.
struct TwistProfileProblem {
  const char* key;
  std::string what;
};
std::optional<TwistProfileProblem> twist_profile_problem(const std::vector<double>& eta,
                                                         const std::vector<double>& fraction);

class SpanwiseTwist {
 public:
  // Linear: g(eta) = eta.
  SpanwiseTwist(std::shared_ptr<const PeriodicSignal> tip_twist, double span);
  // Tabulated: g through (eta[k], fraction[k]), piecewise linear, held constant outside [eta.front(),
  // eta.back()]. Throws InputError naming `source` for a twist_profile_problem().
  SpanwiseTwist(std::shared_ptr<const PeriodicSignal> tip_twist, double span, std::vector<double> eta,
                std::vector<double> fraction, const std::string& source);

  // Twist of the section at station y (rad) with its rate and acceleration at time t.
  SignalValue at(double y, double t) const;
  // Twisted position, and velocity and acceleration relative to {a}, of each undeformed point r_a.
  void apply(std::span<const Vec3> r_a, double t, std::span<PointMotion> out) const;
  double period() const { return tip_twist_->period(); }

 private:
  double fraction(double y) const;  // g(y / span)

  std::shared_ptr<const PeriodicSignal> tip_twist_;
  double span_;
  std::vector<double> eta_;       // tabulated stations y / span; empty: linear
  std::vector<double> fraction_;  // g at eta_
};

}  // namespace flapsim
