// 3-D Euler-Bernoulli frame element for a vein: 12 dof (u v w theta_x theta_y theta_z at each end, wing
// axes), cubic Hermite bending in two planes, linear axial and torsion fields (Przemieniecki, Theory of
// Matrix Structural Analysis, 1968, ch. 5 and 11). The beam lies in the wing plane z = 0; its section is
// round, so the bending axes need no orientation.
#pragma once

#include <Eigen/Core>

#include "core/common/types.hpp"
#include "core/model/wing_model.hpp"

namespace flapsim {

using Mat12 = Eigen::Matrix<double, 12, 12>;

struct BeamRigidity {
  double EA = 0;              // axial, N
  double EI_out_of_plane = 0;  // bending that deflects w (about the in-plane axis normal to the beam), N m^2
  double EI_in_plane = 0;     // bending in the wing plane (about z), N m^2
  double GJ = 0;              // torsion, N m^2
  double mass_per_length = 0;  // rho A, kg/m
  double polar_inertia_per_length = 0;  // rho (I_y + I_z), kg m: rotary inertia in torsion only
};

// Rigidities of `section` made of `material`: E = E1, G = E / (2 (1 + nu12)) (an isotropic vein). The
// corrugation factors multiply the stiffness against out-of-plane deflection (docs/structure.md):
// `bending_factor` EI_out_of_plane, `torsion_factor` GJ; EA and EI_in_plane stay as they are.
BeamRigidity beam_rigidity(const BeamSection& section, const Material& material, double bending_factor,
                           double torsion_factor);

// Stiffness and consistent mass in wing axes for a beam from node a to node b. The mass matrix holds the
// translational inertia (Hermite-consistent in bending) and the torsional rotary inertia; the rotary
// inertia of bending is neglected (Euler-Bernoulli).
Mat12 beam_stiffness(const Vec2& a, const Vec2& b, const BeamRigidity& rigidity);
Mat12 beam_mass(const Vec2& a, const Vec2& b, const BeamRigidity& rigidity);

}  // namespace flapsim
