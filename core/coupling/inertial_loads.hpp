// Inertial loads on the wing structure (Eqs. 8 and 11). The structure feels the d'Alembert force, minus
// mass times the acceleration of each material point; the finite-element side multiplies these
// accelerations by its mass matrix.
#pragma once

#include <span>
#include <vector>

#include "core/common/types.hpp"
#include "core/kinematics/wing_pose.hpp"

namespace flapsim {

// Acceleration relative to {i}, in {a} components, of wing points with deformed positions r_a = r_p + r_d
// and elastic rates (velocity, acceleration relative to {a}) in `local`: Eq. (8) for any pose.
std::vector<Vec3> wing_point_accelerations(const WingPose& pose, std::span<const PointMotion> local);

// The acceleration field of a rigid wing is affine, a(r) = a_O + A r in {a}: this returns A =
// [alpha~ + omega~ omega~] (Eq. 11's bracket for the tethered wing) and a_O, both in {a}.
struct AffineAcceleration {
  Vec3 a_origin = Vec3::Zero();
  Mat3 A = Mat3::Zero();
};
AffineAcceleration rigid_acceleration_field(const WingPose& pose);

// The rigid wing's inertial (d'Alembert) force, -m a_cm, in {i}: mass m (kg) with its centre at
// `centre` in the plane of {a}.
Vec3 rigid_inertial_force(double mass, const Vec2& centre, const WingPose& pose);

}  // namespace flapsim
