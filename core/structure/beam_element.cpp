#include "core/structure/beam_element.hpp"

#include <array>

namespace flapsim {
namespace {

// Local dof order per end: u1 (axial), u2 (lateral, in plane), u3 (= w), theta1 (torsion), theta2, theta3.
constexpr int kAxial = 0, kLateral = 1, kNormal = 2, kTwist = 3, kRotLateral = 4, kRotNormal = 5;

// Adds a 2-node matrix of a linear field (axial or torsion) on local freedom `dof` at both ends.
void add_linear(Mat12& m, int dof, double end, double cross) {
  m(dof, dof) += end;
  m(dof + 6, dof + 6) += end;
  m(dof, dof + 6) += cross;
  m(dof + 6, dof) += cross;
}

// Adds a Hermite bending matrix over (v1, v1', v2, v2'), with deflection on local freedom `deflection`
// and the slope v' = sign * rotation on local freedom `rotation`.
void add_hermite(Mat12& m, const Eigen::Matrix4d& h, int deflection, int rotation, double sign) {
  const std::array<int, 4> dof{deflection, rotation, deflection + 6, rotation + 6};
  const std::array<double, 4> s{1.0, sign, 1.0, sign};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) m(dof[i], dof[j]) += s[i] * s[j] * h(i, j);
}

Eigen::Matrix4d hermite_stiffness(double EI, double L) {
  Eigen::Matrix4d k;
  k << 12, 6 * L, -12, 6 * L,
       6 * L, 4 * L * L, -6 * L, 2 * L * L,
       -12, -6 * L, 12, -6 * L,
       6 * L, 2 * L * L, -6 * L, 4 * L * L;
  return EI / (L * L * L) * k;
}

Eigen::Matrix4d hermite_mass(double mass_per_length, double L) {
  Eigen::Matrix4d m;
  m << 156, 22 * L, 54, -13 * L,
       22 * L, 4 * L * L, 13 * L, -3 * L * L,
       54, 13 * L, 156, -22 * L,
       -13 * L, -3 * L * L, -22 * L, 4 * L * L;
  return mass_per_length * L / 420.0 * m;
}

// Local-to-wing-axes rotation: local = T * wing for all four 3-vectors of the element.
Mat12 rotation_to_local(const Vec2& a, const Vec2& b) {
  const Vec2 e1 = (b - a).normalized();
  Mat3 r;
  r << e1.x(), e1.y(), 0,  //
      -e1.y(), e1.x(), 0,  // e2 = z x e1
      0, 0, 1;
  Mat12 t = Mat12::Zero();
  for (int k = 0; k < 4; ++k) t.block<3, 3>(3 * k, 3 * k) = r;
  return t;
}

Mat12 to_wing_axes(const Mat12& local, const Vec2& a, const Vec2& b) {
  const Mat12 t = rotation_to_local(a, b);
  return t.transpose() * local * t;
}

}  // namespace

BeamRigidity beam_rigidity(const BeamSection& section, const Material& material, double bending_factor,
                           double torsion_factor) {
  const double E = material.E1;
  const double G = E / (2.0 * (1.0 + material.nu12));
  return {E * section.area,
          bending_factor * E * section.I_bend,
          E * section.I_bend,
          torsion_factor * G * section.J,
          material.density * section.area,
          material.density * 2.0 * section.I_bend};
}

Mat12 beam_stiffness(const Vec2& a, const Vec2& b, const BeamRigidity& r) {
  const double L = (b - a).norm();
  Mat12 k = Mat12::Zero();
  add_linear(k, kAxial, r.EA / L, -r.EA / L);
  add_linear(k, kTwist, r.GJ / L, -r.GJ / L);
  add_hermite(k, hermite_stiffness(r.EI_in_plane, L), kLateral, kRotNormal, +1.0);      // du2/dx1 = +theta3
  add_hermite(k, hermite_stiffness(r.EI_out_of_plane, L), kNormal, kRotLateral, -1.0);  // dw/dx1 = -theta2
  return to_wing_axes(k, a, b);
}

Mat12 beam_mass(const Vec2& a, const Vec2& b, const BeamRigidity& r) {
  const double L = (b - a).norm();
  const double m = r.mass_per_length * L, ip = r.polar_inertia_per_length * L;
  Mat12 mass = Mat12::Zero();
  add_linear(mass, kAxial, m / 3.0, m / 6.0);
  add_linear(mass, kTwist, ip / 3.0, ip / 6.0);
  add_hermite(mass, hermite_mass(r.mass_per_length, L), kLateral, kRotNormal, +1.0);
  add_hermite(mass, hermite_mass(r.mass_per_length, L), kNormal, kRotLateral, -1.0);
  return to_wing_axes(mass, a, b);
}

}  // namespace flapsim
