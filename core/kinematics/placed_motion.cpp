#include "core/kinematics/placed_motion.hpp"

#include <vector>

#include "core/kinematics/frames.hpp"

namespace flapsim {

PlacedMotion::PlacedMotion(std::shared_ptr<const Motion> motion, Vec3 root, bool mirrored)
    : motion_(std::move(motion)), root_(std::move(root)), mirrored_(mirrored) {}

WingPose PlacedMotion::pose(double t) const {
  WingPose p = motion_->pose(t);
  if (mirrored_) {  // x -> M x with M = diag(1, -1, 1): rotations conjugate, angular rates (axial) -> -M w
    const Mat3 M = mirror_y();
    p.T_ia = M * p.T_ia * M;
    p.origin = M * p.origin;
    p.velocity = M * p.velocity;
    p.acceleration = M * p.acceleration;
    p.omega = -(M * p.omega);
    p.alpha = -(M * p.alpha);
  }
  p.origin += root_;
  return p;
}

void PlacedMotion::shape(std::span<const Vec3> r_a, double t, std::span<PointMotion> out) const {
  if (!mirrored_) return motion_->shape(r_a, t, out);
  const Mat3 M = mirror_y();
  std::vector<Vec3> right(r_a.size());
  for (std::size_t k = 0; k < r_a.size(); ++k) right[k] = M * r_a[k];
  motion_->shape(right, t, out);
  for (PointMotion& m : out) m = {M * m.position, M * m.velocity, M * m.acceleration};
}

}  // namespace flapsim
