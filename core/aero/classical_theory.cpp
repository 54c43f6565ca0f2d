#include "core/aero/classical_theory.hpp"

#include <cmath>

namespace flapsim {

std::complex<double> theodorsen(double k) {
  if (k <= 0) return 1.0;
  const std::complex<double> i(0, 1);
  const std::complex<double> H0 = std::cyl_bessel_j(0.0, k) - i * std::cyl_neumann(0.0, k);
  const std::complex<double> H1 = std::cyl_bessel_j(1.0, k) - i * std::cyl_neumann(1.0, k);
  return H1 / (H1 + i * H0);
}

double wagner_jones(double s) { return 1.0 - 0.165 * std::exp(-0.0455 * s) - 0.335 * std::exp(-0.3 * s); }

std::complex<double> theodorsen_lift(double k, std::complex<double> h_over_b, std::complex<double> alpha, double a) {
  const std::complex<double> i(0, 1);
  const std::complex<double> apparent_mass = M_PI * (-k * k * h_over_b + i * k * alpha + k * k * a * alpha);
  const std::complex<double> circulatory = 2 * M_PI * theodorsen(k) * (i * k * h_over_b + alpha + i * k * (0.5 - a) * alpha);
  return apparent_mass + circulatory;
}

double garrick_plunge_thrust(double k, double h0_over_b) { return M_PI * k * k * h0_over_b * h0_over_b * std::norm(theodorsen(k)); }

double thin_airfoil_zero_lift_angle(const CamberLine& camber, int intervals) {
  double sum = 0;
  const double h = M_PI / intervals;
  for (int k = 0; k < intervals; ++k) {
    const double th = (k + 0.5) * h;
    sum += camber.slope(0.5 * (1 - std::cos(th))) * (std::cos(th) - 1);
  }
  return -sum * h / M_PI;
}

}  // namespace flapsim
