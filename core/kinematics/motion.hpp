// Prescribed wing motions: at time t, the pose of {a} in {i} (rotation, origin, their rates) and the shape
// change in {a} (twist with its rates). The freestream is separate (aero config): a fixed wing at angle of
// attack is FixedMotion plus an inclined freestream.
#pragma once

#include <memory>
#include <optional>
#include <span>

#include "core/common/types.hpp"
#include "core/kinematics/frames.hpp"
#include "core/kinematics/periodic_signal.hpp"
#include "core/kinematics/twist.hpp"
#include "core/kinematics/wing_pose.hpp"

namespace flapsim {

class Motion {
 public:
  virtual ~Motion() = default;
  virtual WingPose pose(double t) const = 0;
  // Shape change in {a}: where each undeformed point r_a is at time t, with its velocity and acceleration
  // relative to {a}. The default (rigid) copies the points with zero rates.
  virtual void shape(std::span<const Vec3> r_a, double t, std::span<PointMotion> out) const;
  // True when shape() is the identity at every t (the lattice keeps its shape in {a}).
  virtual bool rigid() const { return true; }
  // s; infinity when the motion is not periodic (fixed wing).
  virtual double period() const = 0;
};

// {a} = {i} at all times.
class FixedMotion final : public Motion {
 public:
  WingPose pose(double) const override { return {}; }
  double period() const override;
};

// Rigid heave h(t) along z_i (m, positive up) and pitch theta(t) (rad, nose-up: trailing edge down) about
// the spanwise axis through (pivot_x, 0, 0) of {a}. For a pivot at chord fraction f of the root chord:
// pivot_x = planform.leading_edge_x(0) + f * planform.chord(0).
class OscillationMotion final : public Motion {
 public:
  OscillationMotion(std::shared_ptr<const PeriodicSignal> heave, std::shared_ptr<const PeriodicSignal> pitch,
                    double pivot_x);
  WingPose pose(double t) const override;
  double period() const override;

 private:
  std::shared_ptr<const PeriodicSignal> heave_;
  std::shared_ptr<const PeriodicSignal> pitch_;
  double pivot_x_;
};

// h(t) = amplitude sin(2 pi f t + phase), m.
std::unique_ptr<OscillationMotion> heave_motion(double amplitude, double frequency_hz, double phase);
// theta(t) = amplitude sin(2 pi f t + phase), rad, about x = pivot_x of {a}.
std::unique_ptr<OscillationMotion> pitch_motion(double amplitude, double frequency_hz, double phase, double pivot_x);

// Root angles of the right wing (docs/conventions.md, Eq. 2) and the root-to-tip twist, rad, as a case or a
// kinematics file gives them. Angles left out are zero; no twist (nullptr) keeps the wing rigid.
struct RootAngleSignals {
  std::shared_ptr<const PeriodicSignal> psi;    // lead-lag about z
  std::shared_ptr<const PeriodicSignal> theta;  // pitch about y at the root
  std::shared_ptr<const PeriodicSignal> phi;    // flap about x
  std::shared_ptr<const PeriodicSignal> twist;  // tip minus root pitch; nullptr: none
};

// The tethered wing: root angles psi, theta, phi (rad) at the root hinge as periodic signals (Eq. 2),
// the hinge at `hinge_b` in {b} (= {i}), optionally a root-to-tip twist changing the shape in {a}.
class RootAngleMotion final : public Motion {
 public:
  struct Angles {
    std::shared_ptr<const PeriodicSignal> psi, theta, phi;
  };
  explicit RootAngleMotion(Angles angles, Vec3 hinge_b = Vec3::Zero(), std::optional<SpanwiseTwist> twist = {});

  WingPose pose(double t) const override;
  void shape(std::span<const Vec3> r_a, double t, std::span<PointMotion> out) const override;
  bool rigid() const override { return !twist_.has_value(); }
  double period() const override;

  // The root angles and their first and second derivatives at t.
  void angles(double t, EulerAngles& value, EulerAngles& rate, EulerAngles& accel) const;

 private:
  Angles angles_;
  Vec3 hinge_b_;
  std::optional<SpanwiseTwist> twist_;
};

}  // namespace flapsim
