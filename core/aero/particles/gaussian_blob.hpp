// The regularised vortex particle of the particle wake: a Gaussian blob (Winckelmans & Leonard 1993, J.
// Comput. Phys. 109; Cottet & Koumoutsakos 2000, ch. 2). A particle at x_p carries the vector strength
// alpha_p (the integral of its vorticity, m^3/s) spread over a core of radius sigma_p:
//
//   omega(x)  = sum_p alpha_p zeta(r),          zeta(r) = exp(-rho^2 / 2) / ((2 pi)^(3/2) sigma^3)
//   u(x)      = 1/(4 pi) sum_p F(r) alpha_p x r,  F(r) = q(rho) / r^3
//   du_i/dx_j = 1/(4 pi) sum_p [F (alpha_p x e_j)_i - G (alpha_p x r)_i r_j],   G(r) = -F'(r) / r
//             = (3 q(rho) - sqrt(2/pi) rho^3 exp(-rho^2 / 2)) / r^5
//
// with r = x - x_p, rho = |r| / sigma_p and q(rho) = erf(rho / sqrt 2) - sqrt(2/pi) rho exp(-rho^2 / 2), the
// fraction of the blob's strength within rho sigma. Beyond 5 sigma a blob acts as a point vortex to 1.5e-5
// in u and 1.4e-4 in grad u (kPointVortexRadius), which is where the tree sums it by multipoles.
//
// Stretching, transpose scheme (W&L 1993, sec. 2.3): d alpha_p / dt = (grad u)^T alpha_p, from particle q
//   1/(4 pi) [F w - G (w . r) r],   w = alpha_p x alpha_q.
// Its pairwise terms are antisymmetric, so for equal cores it conserves the total vorticity sum alpha
// exactly. Chosen over the classical (alpha . grad) u, the stretching of a material line element, because
// the classical scheme blew up in the peer case's tip vortices within a wing beat, where this one stays
// bounded; the classical scheme keeps a deforming filament's impulse better (docs/aero.md).
// Viscous diffusion by core spreading: d(sigma^2)/dt = 2 nu makes every blob the exact solution of the heat
// equation, so a Gaussian (Lamb-Oseen) vortex spreads exactly (Leonard 1980, J. Comput. Phys. 37).
//
// Ring speed. A single filament of these blobs on a circle of radius R >> sigma moves at the velocity the
// filament induces on its own centre line: integrating the Biot-Savart law along the circle,
//   U = Gamma / (4 pi R) [ln(8 R / sigma) - C],  C = ln 2 - int_0^inf (q(t) - H(t - 1)) / t dt = 1 + (ln 2 - gamma) / 2
// (gamma Euler's constant: C = 1.0580), the form of Kelvin's and Saffman's thin-ring formula (Saffman 1992,
// sec. 11.2); kRingConstant. A resolved Gaussian core of radius a (vorticity ~ exp(-r^2 / a^2)) instead
// moves at Saffman's C = 0.558 (ibid., eq. 11.2.21).
#pragma once

#include <array>
#include <cmath>

#include "core/aero/particles/exp_neg.hpp"

namespace flapsim {

constexpr double kPointVortexRadius = 5.0;  // in cores: farther away a blob is a point vortex (see above)
constexpr double kRingConstant = 1.0 + 0.5 * (0.69314718055994531 - 0.57721566490153286);

// Per-blob constants of the kernel, from its core radius.
struct BlobConstants {
  double h = 0;   // 1 / (2 sigma^2): rho^2 / 2 = r^2 h
  double w = 0;   // 1 / (sqrt(2) sigma): rho / sqrt(2) = r w
  double f0 = 0;  // 1 / (sqrt(2 pi) sigma^3): F near r = 0 is f0 times a series in r^2 h
  double g0 = 0;  // 1 / (2 sqrt(2 pi) sigma^5): G likewise
  double z0 = 0;  // 1 / ((2 pi)^(3/2) sigma^3): zeta(0)
};
BlobConstants blob_constants(double sigma);

namespace blob_detail {

// erfcx(x) = exp(x^2) erfc(x) on [kLow, kHigh]: (1 + 2x) erfcx(x) is smooth in t = (x - kMap) / (x + kMap)
// (the map of Weideman 1994, SIAM J. Numer. Anal. 31, sends [0, inf) to [-1, 1)), so a polynomial of degree
// kTerms - 1 in u (t scaled to [-1, 1]) reaches 1e-14: the Chebyshev interpolant, computed at load time from
// std::erfc in long double and stored as monomial coefficients (all below 1.3: no loss in Horner's rule).
constexpr double kLow = 0.5, kHigh = 8.0, kMap = 3.0;
constexpr double kTLow = (kLow - kMap) / (kLow + kMap), kTHigh = (kHigh - kMap) / (kHigh + kMap);
constexpr int kTerms = 16;
extern const std::array<double, kTerms> kErfcxPolynomial;

// Below rho^2 / 2 = kSeriesEnd the closed forms cancel: F and G come from their Taylor series in
// s = rho^2 / 2 instead, F = f0 sum_n f_n s^n, G = g0 sum_n g_n s^n, 12 terms (truncation below 1e-16).
constexpr double kSeriesEnd = kLow * kLow;
struct Series {
  double f[12], g[12];
};
// q / (x^3) = 2/sqrt(pi) sum_{n>=1} (-1)^(n+1) 2n / ((2n+1) n!) s^(n-1) with x^2 = s; G's from the same
// series of q and of x^3 exp(-x^2).
constexpr Series make_series() {
  Series c{};
  double factorial = 1;
  for (int n = 1; n <= 13; ++n) {
    factorial *= n;
    const double sign = n % 2 ? 1.0 : -1.0;
    if (n <= 12) c.f[n - 1] = sign * (2.0 * n / (2 * n + 1)) / factorial;
    if (n >= 2) c.g[n - 2] = -sign * (4.0 * n * (n - 1) / (2 * n + 1)) / factorial;
  }
  return c;
}
constexpr Series kSeriesCoefficients = make_series();

[[gnu::always_inline]] inline double horner12(const double* c, double s) {
  double p = c[11];
#pragma GCC unroll 11
  for (int n = 10; n >= 0; --n) p = p * s + c[n];
  return p;
}

}  // namespace blob_detail

// F(r) and G(r) of the blob at squared distance r2 (see the top of the file), without branches: the closed
// forms, and with kSeries the series too, selected below kSeriesEnd (kSeries false: r2 h >= kSeriesEnd).
template <bool kSeries = true>
[[gnu::always_inline]] inline void blob_factors(double r2, const BlobConstants& k, double& F, double& G) {
  using namespace blob_detail;
  constexpr double kInvSqrtPi = 0.56418958354775629;
  const double s = r2 * k.h;
  const double r = std::sqrt(r2);
  const double rs = r > 1e-300 ? r : 1e-300;  // the closed forms stay finite where the series is used
  const double x_raw = r * k.w, x_low = x_raw > kLow ? x_raw : kLow, x = x_low < kHigh ? x_low : kHigh;
  const double e = exp_neg(x * x);
  // One division for 1/r^3 and the map's 1/(x + kMap) and 1/(1 + 2x).
  const double a = x + kMap, b = 1 + 2 * x;
  const double inv = 1.0 / (r2 * rs * a * b);
  const double inv_ab = r2 * rs * inv;
  const double t = (x - kMap) * inv_ab * b;
  const double u = (2 * t - (kTHigh + kTLow)) / (kTHigh - kTLow);
  double p = kErfcxPolynomial[kTerms - 1];
#pragma GCC unroll 15
  for (int j = kTerms - 2; j >= 0; --j) p = p * u + kErfcxPolynomial[j];
  const double erfcx = p * inv_ab * a;
  // q = erf(x) - 2/sqrt(pi) x e^(-x^2) = 1 - e^(-x^2) (erfcx(x) + 2/sqrt(pi) x), rho = sqrt(2) x.
  const double T = erfcx + 2 * kInvSqrtPi * x;
  const double q = 1 - e * T;
  const double g_numerator = 3 - e * (3 * T + 4 * kInvSqrtPi * x * x * x);
  const double inv_r3 = inv * a * b;
  F = q * inv_r3;
  G = g_numerator * inv_r3 * (inv_r3 * rs);
  if (kSeries) {
    const double F_series = k.f0 * horner12(kSeriesCoefficients.f, s), G_series = k.g0 * horner12(kSeriesCoefficients.g, s);
    F = s < kSeriesEnd ? F_series : F;
    G = s < kSeriesEnd ? G_series : G;
  }
}

// Beyond rho^2 / 2 = kPointFrom (rho = 7) the blob is a point vortex to 2e-9 in F and G.
constexpr double kPointFrom = 24.5;

// F = 1 / r^3 and G = 3 / r^5 of a point vortex.
[[gnu::always_inline]] inline void point_factors(double r2, double& F, double& G) {
  const double inv_r = 1.0 / std::sqrt(r2), inv_r3 = inv_r * inv_r * inv_r;
  F = inv_r3;
  G = 3 * inv_r3 * inv_r * inv_r;
}

// zeta(r) of the blob at squared distance r2.
[[gnu::always_inline]] inline double blob_smoothing(double r2, const BlobConstants& k) {
  const double s = r2 * k.h;
  return k.z0 * exp_neg(s < 700 ? s : 700);
}

}  // namespace flapsim
