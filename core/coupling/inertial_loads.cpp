#include "core/coupling/inertial_loads.hpp"

#include "core/kinematics/frames.hpp"

namespace flapsim {

std::vector<Vec3> wing_point_accelerations(const WingPose& pose, std::span<const PointMotion> local) {
  std::vector<Vec3> out(local.size());
  const Mat3 T_ai = pose.T_ia.transpose();
  for (std::size_t k = 0; k < local.size(); ++k) out[k] = T_ai * point_motion(pose, local[k]).acceleration;
  return out;
}

AffineAcceleration rigid_acceleration_field(const WingPose& pose) {
  const Mat3 T_ai = pose.T_ia.transpose();
  const Vec3 w = T_ai * pose.omega, dw = T_ai * pose.alpha;
  return {T_ai * pose.acceleration, skew(dw) + skew(w) * skew(w)};
}

Vec3 rigid_inertial_force(double mass, const Vec2& centre, const WingPose& pose) {
  const AffineAcceleration f = rigid_acceleration_field(pose);
  return -mass * (pose.T_ia * (f.a_origin + f.A * Vec3(centre.x(), centre.y(), 0.0)));
}

}  // namespace flapsim
