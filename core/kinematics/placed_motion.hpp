// A wing's motion placed at its root in body axes ({b} = {i}), optionally as its mirror image: one of several
// wings of a case (docs/case-format.md, Several wings). The motion is described as if the wing's root hinge
// were at the origin; a left wing is the mirror image (y -> -y) of the right wing the motion describes, its
// lattice in {a} mirrored likewise (mirror_lattice()).
#pragma once

#include <memory>

#include "core/kinematics/motion.hpp"

namespace flapsim {

class PlacedMotion final : public Motion {
 public:
  // `root`: where the root hinge is in {i}, m; `mirrored`: the pose and shape reflected in y = 0 before the
  // root is added (the root is given as the mirrored wing's own).
  PlacedMotion(std::shared_ptr<const Motion> motion, Vec3 root, bool mirrored);

  WingPose pose(double t) const override;
  void shape(std::span<const Vec3> r_a, double t, std::span<PointMotion> out) const override;
  bool rigid() const override { return motion_->rigid(); }
  double period() const override { return motion_->period(); }

 private:
  std::shared_ptr<const Motion> motion_;
  Vec3 root_;
  bool mirrored_;
};

}  // namespace flapsim
