// Forces, moments and power of the wings, in the frames the outputs need, and wind axes.
#pragma once

#include <span>
#include <vector>

#include "core/common/types.hpp"
#include "core/geometry/lattice_parts.hpp"
#include "core/kinematics/wing_pose.hpp"

namespace flapsim {

// One wing's resultant. Moments are about the wing's {a} origin (the root hinge). For a mirror image the
// wing-axes components are in the image's own (mirrored, left-handed) axes: force_a equals the real
// wing's, moment_a is its negative.
struct WingLoads {
  Vec3 force_i = Vec3::Zero(), force_b = Vec3::Zero(), force_a = Vec3::Zero();     // N
  Vec3 moment_i = Vec3::Zero(), moment_b = Vec3::Zero(), moment_a = Vec3::Zero();  // N m
  double lift = 0, drag = 0, side = 0;  // N, wind axes
  double power = 0;                     // W: power the wing does on the air, -sum F_panel . v_panel
  Vec3 suction_i = Vec3::Zero();        // N: the attached-flow leading-edge suction of all strips, whatever the
                                        // leading-edge treatment did with it (zero when not computed)
};

// All wings (and images) together; moments about the {i} origin (the tethered body's reference point).
struct TotalLoads {
  Vec3 force_i = Vec3::Zero(), force_b = Vec3::Zero();    // N
  Vec3 moment_i = Vec3::Zero(), moment_b = Vec3::Zero();  // N m
  double lift = 0, drag = 0, side = 0;                    // N, wind axes
  double power = 0;                                       // W, done on the air
  double CL = 0, CD = 0, CY = 0;                          // lift, drag, side / (q_ref S_ref)
  Vec3 suction_i = Vec3::Zero();                          // N, as WingLoads::suction_i
};

// Wind axes (docs/conventions.md): drag along V_inf, lift perpendicular to it in the plane of V_inf and z_i,
// side = lift x drag, so that (drag, side, lift) is right-handed; for alpha = beta = 0 they are +x, +y, +z.
// With no freestream the axes are x_i, y_i, z_i.
struct WindAxes {
  Vec3 drag, side, lift;  // unit vectors in {i}
};
WindAxes wind_axes(const Vec3& freestream_velocity);

// One wing's resultant of panel forces (N, in {i}) acting at their force points (m, in {i}) that move with
// force_point_velocity (m/s): force and moment about the hinge in {i}, {b} and {a}, wind-axes components,
// power. All spans have one entry per panel. suction_i is left zero.
WingLoads wing_loads(std::span<const Vec3> panel_force, std::span<const Vec3> force_point,
                     std::span<const Vec3> force_point_velocity, const WingPose& pose, const WindAxes& axes);

// The loads of each part of a wing (as wing_loads, over the part's panels); strip j's suction (n_span entries,
// or none) goes to the part of its leading-edge panel (0, j), whose index is j.
std::vector<WingLoads> part_loads(const WingParts& parts, std::span<const Vec3> panel_force,
                                  std::span<const Vec3> force_point, std::span<const Vec3> force_point_velocity,
                                  std::span<const Vec3> strip_suction, const WingPose& pose, const WindAxes& axes);

// The loads of the mirror image (y -> -y) of a wing with loads `real` and pose `pose`: forces reflect,
// moments (axial vectors) reflect with a change of sign.
WingLoads mirror_image_loads(const WingLoads& real, const WingPose& pose, const WindAxes& axes);

}  // namespace flapsim
