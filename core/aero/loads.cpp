#include "core/aero/loads.hpp"

#include "core/kinematics/frames.hpp"

namespace flapsim {

WindAxes wind_axes(const Vec3& v) {
  const double speed = v.norm();
  if (speed == 0) return {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  WindAxes w;
  w.drag = v / speed;
  w.lift = (Vec3::UnitZ() - Vec3::UnitZ().dot(w.drag) * w.drag).normalized();
  w.side = w.lift.cross(w.drag);
  return w;
}

namespace {

void add_panel(WingLoads& wl, const Vec3& f, const Vec3& force_point, const Vec3& force_point_velocity,
               const WingPose& pose) {
  wl.force_i += f;
  wl.moment_i += (force_point - pose.origin).cross(f);
  wl.power -= f.dot(force_point_velocity);
}

// The other frames' and the wind axes' components of a resultant summed in {i}.
void resolve(WingLoads& wl, const WingPose& pose, const WindAxes& axes) {
  wl.force_a = pose.T_ia.transpose() * wl.force_i;
  wl.force_b = pose.T_ib.transpose() * wl.force_i;
  wl.moment_a = pose.T_ia.transpose() * wl.moment_i;
  wl.moment_b = pose.T_ib.transpose() * wl.moment_i;
  wl.lift = wl.force_i.dot(axes.lift);
  wl.drag = wl.force_i.dot(axes.drag);
  wl.side = wl.force_i.dot(axes.side);
}

}  // namespace

WingLoads wing_loads(std::span<const Vec3> panel_force, std::span<const Vec3> force_point,
                     std::span<const Vec3> force_point_velocity, const WingPose& pose, const WindAxes& axes) {
  WingLoads wl;
  for (std::size_t q = 0; q < panel_force.size(); ++q)
    add_panel(wl, panel_force[q], force_point[q], force_point_velocity[q], pose);
  resolve(wl, pose, axes);
  return wl;
}

std::vector<WingLoads> part_loads(const WingParts& parts, std::span<const Vec3> panel_force,
                                  std::span<const Vec3> force_point, std::span<const Vec3> force_point_velocity,
                                  std::span<const Vec3> strip_suction, const WingPose& pose, const WindAxes& axes) {
  std::vector<WingLoads> out(parts.names.size());
  for (std::size_t q = 0; q < panel_force.size(); ++q)
    add_panel(out[parts.of_panel[q]], panel_force[q], force_point[q], force_point_velocity[q], pose);
  for (std::size_t j = 0; j < strip_suction.size(); ++j) out[parts.of_panel[j]].suction_i += strip_suction[j];
  for (WingLoads& wl : out) resolve(wl, pose, axes);
  return out;
}

WingLoads mirror_image_loads(const WingLoads& real, const WingPose& pose, const WindAxes& axes) {
  const Mat3 M = mirror_y();
  WingLoads im = real;
  im.force_i = M * real.force_i;
  im.moment_i = -(M * real.moment_i);
  const Mat3 T_ib_image = M * pose.T_ib * M;
  im.force_b = T_ib_image.transpose() * im.force_i;
  im.moment_b = T_ib_image.transpose() * im.moment_i;
  im.moment_a = -real.moment_a;
  im.side = im.force_i.dot(axes.side);
  im.suction_i = M * real.suction_i;
  return im;
}

}  // namespace flapsim
