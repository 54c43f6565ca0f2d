// Frames, Euler rates and point kinematics (READING.md Eqs. 2-4; docs/conventions.md signs), checked against
// closed forms and against finite differences of the rotation matrices (independent of the rate formulas).
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/errors.hpp"
#include "core/kinematics/frames.hpp"
#include "core/kinematics/motion.hpp"
#include "core/kinematics/wing_angles.hpp"

using namespace flapsim;

namespace {

constexpr double kDeg = M_PI / 180.0;

// Eq. (2) written out entry by entry, as printed in the paper.
Mat3 paper_T_ab(double ps, double th, double ph) {
  Mat3 m;
  m << std::cos(th) * std::cos(ps), std::cos(th) * std::sin(ps), -std::sin(th),
      std::sin(ph) * std::sin(th) * std::cos(ps) - std::cos(ph) * std::sin(ps),
      std::sin(ph) * std::sin(th) * std::sin(ps) + std::cos(ph) * std::cos(ps), std::sin(ph) * std::cos(th),
      std::cos(ph) * std::sin(th) * std::cos(ps) + std::sin(ph) * std::sin(ps),
      std::cos(ph) * std::sin(th) * std::sin(ps) - std::sin(ph) * std::cos(ps), std::cos(ph) * std::cos(th);
  return m;
}

// Angular velocity in {i} from a central difference of the pose's rotation: skew(w) = R' R^T.
Vec3 omega_by_difference(const Motion& m, double t, double h) {
  const Mat3 dR = (m.pose(t + h).T_ia - m.pose(t - h).T_ia) / (2 * h);
  const Mat3 W = dR * m.pose(t).T_ia.transpose();
  return Vec3(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) / 2;
}

RootAngleMotion flapping_motion() {
  // Three harmonics per angle, different phases: no accidental symmetry.
  const double f = 22.2;
  return RootAngleMotion({std::make_shared<FourierSignal>(f, 0.1, std::vector<double>{0.3, 0.05},
                                                          std::vector<double>{-0.2, 0.02, 0.01}),
                          std::make_shared<FourierSignal>(f, 0.2, std::vector<double>{-0.25, 0.1},
                                                          std::vector<double>{0.15, 0.0, -0.03}),
                          std::make_shared<FourierSignal>(f, -0.1, std::vector<double>{0.6, -0.05},
                                                          std::vector<double>{0.4, 0.1})},
                         Vec3(0.001, 0.002, -0.0005));
}

}  // namespace

TEST(Frames, TabMatchesEquation2AndIsOrthonormal) {
  for (double ps : {-0.7, 0.0, 0.4})
    for (double th : {-1.2, 0.3})
      for (double ph : {-0.9, 0.5, 1.1}) {
        const Mat3 T = T_ab({ps, th, ph});
        EXPECT_LT((T - paper_T_ab(ps, th, ph)).norm(), 1e-15);
        EXPECT_LT((T * T.transpose() - Mat3::Identity()).norm(), 1e-15);
        EXPECT_NEAR(T.determinant(), 1.0, 1e-15);
      }
}

TEST(Frames, SignConventions) {
  // docs/conventions.md: a point fixed on the wing has r_b = T_ab^T r_a.
  const Vec3 tip_a(0, 1, 0), trailing_edge_a(1, 0, 0);
  EXPECT_GT((T_ab({0, 0, 0.3}).transpose() * tip_a).z(), 0.29);               // phi > 0 raises the tip
  EXPECT_LT((T_ab({0, 0.3, 0}).transpose() * trailing_edge_a).z(), -0.29);    // theta > 0: trailing edge down
  EXPECT_LT((T_ab({0.3, 0, 0}).transpose() * tip_a).x(), -0.29);              // psi > 0: tip forward (-x_b)
}

TEST(Frames, EulerRatesRoundTripAndTewInvertsTwe) {
  const EulerAngles e{0.4, -0.6, 1.0}, rate{1.5, -2.0, 0.7};
  const Vec3 w = angular_velocity(e, rate);
  const EulerAngles back = euler_rates(e, w);
  EXPECT_NEAR(back.psi, rate.psi, 1e-14);
  EXPECT_NEAR(back.theta, rate.theta, 1e-14);
  EXPECT_NEAR(back.phi, rate.phi, 1e-14);
  EXPECT_LT((T_ew(e) * T_we(e) - Mat3::Identity()).norm(), 1e-14);
  // Eq. (3) entry by entry: T_ew(0,1) = sin phi tan theta, T_ew(2,2) = cos phi sec theta.
  EXPECT_NEAR(T_ew(e)(0, 1), std::sin(1.0) * std::tan(-0.6), 1e-15);
  EXPECT_NEAR(T_ew(e)(2, 2), std::cos(1.0) / std::cos(-0.6), 1e-15);
  EXPECT_THROW(T_ew({0, M_PI / 2, 0}), NumericalError);
}

TEST(Frames, AngularVelocityMatchesDerivativeOfRotation) {
  const RootAngleMotion m = flapping_motion();
  for (double t : {0.0, 0.011, 0.027}) {
    const Vec3 w = m.pose(t).omega;
    const Vec3 w_fd = omega_by_difference(m, t, 1e-6);
    EXPECT_LT((w - w_fd).norm(), 1e-6 * w.norm()) << "t = " << t;
  }
}

TEST(Frames, AngularAccelerationMatchesDerivativeOfAngularVelocity) {
  const RootAngleMotion m = flapping_motion();
  for (double t : {0.003, 0.019}) {
    const double h = 1e-6;
    const Vec3 a_fd = (m.pose(t + h).omega - m.pose(t - h).omega) / (2 * h);
    const Vec3 a = m.pose(t).alpha;
    EXPECT_LT((a - a_fd).norm(), 1e-6 * a.norm()) << "t = " << t;
  }
}

TEST(PointKinematics, ConstantRateFlapIsCentripetal) {
  // phi = W t about the x axis: a point at radius R on the y_a axis moves on a circle at speed W R with
  // acceleration W^2 R toward the axis, and no tangential component.
  const double W = 2 * M_PI * 22.2, R = 0.05;
  // A constant-rate angle is not a periodic signal: a motion of our own drives phi = W t.
  struct Spin final : Motion {
    double W;
    explicit Spin(double w) : W(w) {}
    WingPose pose(double t) const override {
      WingPose p;
      p.T_ia = T_ab({0, 0, W * t}).transpose();
      p.omega = p.T_ia * angular_velocity({0, 0, W * t}, {0, 0, W});
      p.alpha = p.T_ia * angular_acceleration({0, 0, W * t}, {0, 0, W}, {0, 0, 0});
      return p;
    }
    double period() const override { return 2 * M_PI / W; }
  };
  const Spin spin(W);
  for (double t : {0.0, 0.004, 0.013}) {
    const PointMotion pm = point_motion(spin.pose(t), {Vec3(0.01, R, 0), Vec3::Zero(), Vec3::Zero()});
    const Vec3 radial(0, pm.position.y(), pm.position.z());
    EXPECT_NEAR(pm.position.x(), 0.01, 1e-15);
    EXPECT_NEAR(pm.velocity.norm(), W * R, 1e-12 * W * R);
    EXPECT_LT((pm.acceleration + W * W * radial).norm(), 1e-12 * W * W * R);
  }
}

TEST(PointKinematics, AccelerationMatchesSecondDerivativeOfPosition) {
  // A twisting, flapping wing point with all transport terms active (Coriolis from the twist rate).
  const RootAngleMotion m({std::make_shared<FourierSignal>(22.2, 0.1, std::vector<double>{0.3}, std::vector<double>{-0.2}),
                           constant_signal(0.1),
                           std::make_shared<FourierSignal>(22.2, 0.0, std::vector<double>{0.6}, std::vector<double>{0.4})},
                          Vec3::Zero(),
                          SpanwiseTwist(std::make_shared<FourierSignal>(22.2, 0.1, std::vector<double>{0.2},
                                                                        std::vector<double>{0.3}),
                                        0.05));
  const Vec3 r_a(0.012, 0.035, 0.0);
  auto at = [&](double t) {
    PointMotion local;
    m.shape(std::span<const Vec3>(&r_a, 1), t, std::span<PointMotion>(&local, 1));
    return point_motion(m.pose(t), local);
  };
  const double t = 0.0071, h = 1e-5;
  const PointMotion p = at(t), pm = at(t - h), pp = at(t + h);
  const Vec3 v_fd = (pp.position - pm.position) / (2 * h);
  const Vec3 a_fd = (pp.position - 2 * p.position + pm.position) / (h * h);
  EXPECT_LT((p.velocity - v_fd).norm(), 1e-6 * p.velocity.norm());
  EXPECT_LT((p.acceleration - a_fd).norm(), 1e-4 * p.acceleration.norm());
}

TEST(Twist, LinearTwistTurnsTheTipSectionNoseUp) {
  const double span = 0.05, tip = 20 * kDeg;
  const SpanwiseTwist twist(constant_signal(tip), span);
  const Vec3 pts[3] = {Vec3(0.01, 0.0, 0.0), Vec3(0.01, span / 2, 0.0), Vec3(0.01, span, 0.0)};
  PointMotion out[3];
  twist.apply(pts, 0.0, out);
  EXPECT_LT((out[0].position - pts[0]).norm(), 1e-16);                   // root section unchanged
  EXPECT_NEAR(std::atan2(-out[1].position.z(), out[1].position.x()), tip / 2, 1e-14);  // trailing edge down
  EXPECT_NEAR(std::atan2(-out[2].position.z(), out[2].position.x()), tip, 1e-14);
  EXPECT_NEAR(out[2].position.norm(), pts[2].norm(), 1e-15);            // a rotation: lengths kept
  EXPECT_EQ(out[2].velocity.norm(), 0.0);                               // constant twist: no rate
}

TEST(Twist, TabulatedDistributionAndRates) {
  const double span = 0.04;
  const SpanwiseTwist twist(sine_signal(0.3, 10.0, 0.0), span, {0.0, 0.5, 1.0}, {0.0, 0.8, 1.0}, "twist.toml");
  // At eta = 0.25 the fraction is 0.4; at t = 0 the tip twist is 0 with rate 0.3 * 2 pi 10.
  const SignalValue s = twist.at(0.25 * span, 0.0);
  EXPECT_NEAR(s.value, 0.0, 1e-15);
  EXPECT_NEAR(s.rate, 0.4 * 0.3 * 2 * M_PI * 10, 1e-12);
  const Vec3 p(0.02, 0.25 * span, 0.0);
  PointMotion out;
  twist.apply(std::span<const Vec3>(&p, 1), 0.0, std::span<PointMotion>(&out, 1));
  EXPECT_NEAR(out.velocity.z(), -s.rate * 0.02, 1e-14);  // nose-up rate moves an aft point down
  EXPECT_THROW(SpanwiseTwist(constant_signal(0), span, {0.0, 0.0}, {0.0, 1.0}, "twist.toml"), InputError);
}

TEST(Motion, PitchAboutQuarterChordKeepsThePivotFixed) {
  const auto m = pitch_motion(5 * kDeg, 4.0, 0.3, 0.25);
  for (double t : {0.0, 0.05, 0.11}) {
    const PointMotion pivot = point_motion(m->pose(t), {Vec3(0.25, 0.7, 0.0), Vec3::Zero(), Vec3::Zero()});
    EXPECT_LT((pivot.position - Vec3(0.25, 0.7, 0.0)).norm(), 1e-15);
    EXPECT_LT(pivot.velocity.norm(), 1e-15);
    EXPECT_LT(pivot.acceleration.norm(), 1e-13);
  }
  EXPECT_NEAR(m->period(), 0.25, 1e-15);
}

TEST(Motion, HeaveMovesEveryPointAlike) {
  const double A = 0.1, f = 2.0, phase = 0.4, t = 0.13, w = 2 * M_PI * f;
  const auto m = heave_motion(A, f, phase);
  const PointMotion p = point_motion(m->pose(t), {Vec3(0.6, 1.0, 0.0), Vec3::Zero(), Vec3::Zero()});
  EXPECT_NEAR(p.position.z(), A * std::sin(w * t + phase), 1e-15);
  EXPECT_NEAR(p.velocity.z(), A * w * std::cos(w * t + phase), 1e-14);
  EXPECT_NEAR(p.acceleration.z(), -A * w * w * std::sin(w * t + phase), 1e-12);
}

TEST(WingAngles, ZeroRotationGivesThePapersReading) {
  // Smith (1996): psi = h and phi = theta_exp = atan(tan v cos h).
  for (double v : {-40 * kDeg, 10 * kDeg, 55 * kDeg})
    for (double h : {-30 * kDeg, 0.0, 25 * kDeg}) {
      const EulerAngles e = root_angles_from_wing_planes({v, h, 0.0});
      EXPECT_NEAR(e.psi, h, 1e-14);
      EXPECT_NEAR(e.phi, std::atan(std::tan(v) * std::cos(h)), 1e-14);
      EXPECT_NEAR(e.theta, 0.0, 1e-15);
    }
}

TEST(WingAngles, RootAnglesReproduceTheMeasuredAngles) {
  const WingPlaneAngles w{35 * kDeg, -20 * kDeg, 30 * kDeg};
  const Mat3 T = T_ab(root_angles_from_wing_planes(w));
  const Vec3 y_a = T.row(1).transpose(), x_a = T.row(0).transpose();
  EXPECT_NEAR(std::atan2(y_a.z(), y_a.y()), w.v, 1e-14);
  EXPECT_NEAR(std::atan2(-y_a.x(), y_a.y()), w.h, 1e-14);
  // Rotation about the RT axis from the horizontal-chord orientation.
  const Vec3 x0 = y_a.cross(Vec3::UnitZ()).normalized(), z0 = x0.cross(y_a);
  EXPECT_NEAR(std::atan2(-x_a.dot(z0), x_a.dot(x0)), w.rotation, 1e-14);
}
