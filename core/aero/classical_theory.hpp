// Closed forms of classical (steady and unsteady) thin-airfoil theory, the 2-D limits the vortex-lattice
// solver is validated against. Reduced frequency k = omega b / U with b the semichord.
#pragma once

#include <complex>

#include "core/geometry/camber_line.hpp"

namespace flapsim {

// Theodorsen's function C(k) = H1(k) / (H1(k) + i H0(k)), H_n = J_n - i Y_n the Hankel functions of the
// second kind (Theodorsen 1935, NACA Report 496). C = F + i G; C(0) = 1, C(inf) = 1/2.
std::complex<double> theodorsen(double k);

// Jones' approximation of Wagner's indicial lift function, s = 2 U t / c (semichords travelled):
// Phi(s) = 1 - 0.165 exp(-0.0455 s) - 0.335 exp(-0.3 s) (R. T. Jones, NACA Report 681, 1940).
double wagner_jones(double s);

// Complex amplitude of the section lift coefficient CL = L / (q c) for harmonic motion e^{i omega t}:
// plunge h (positive down, complex amplitude h_over_b in semichords) and pitch alpha (nose-up, rad) about
// the axis at `a` semichords aft of mid-chord (Theodorsen 1935):
// CL = pi (-k^2 h/b + i k alpha + k^2 a alpha) + 2 pi C(k) (i k h/b + alpha + i k (1/2 - a) alpha).
std::complex<double> theodorsen_lift(double k, std::complex<double> h_over_b, std::complex<double> alpha, double a);

// Garrick's mean thrust coefficient T / (q c) of a plate plunging with amplitude h0 (leading-edge suction
// included; Garrick 1936, NACA Report 567): C_T = pi k^2 (h0 / b)^2 (F^2 + G^2).
double garrick_plunge_thrust(double k, double h0_over_b);

// Thin-airfoil theory's zero-lift angle of a mean line, rad (Glauert; Anderson, Fundamentals of
// Aerodynamics, the cambered airfoil, sec. 4.8): alpha_0 = -(1/pi) int_0^pi dz/dx (cos th - 1) dth with
// x/c = (1 - cos th) / 2, by the midpoint rule over `intervals` steps in th. NACA 2412: -2.077 deg (the
// worked example of that section).
double thin_airfoil_zero_lift_angle(const CamberLine& camber, int intervals = 4096);

}  // namespace flapsim
