#include "core/aero/particles/gaussian_blob.hpp"

namespace flapsim {
namespace blob_detail {
namespace {

// The Chebyshev interpolant of (1 + 2x) erfcx(x) in the mapped variable at kTerms Chebyshev nodes, from
// std::erfc and std::exp in long double (64-bit mantissa: the values carry about 1e-18), as monomials in u.
std::array<double, kTerms> erfcx_polynomial() {
  long double values[kTerms], chebyshev[kTerms];
  for (int k = 0; k < kTerms; ++k) {
    const long double u = std::cos(M_PIl * (k + 0.5L) / kTerms);
    const long double t = kTLow + (kTHigh - kTLow) * (u + 1) / 2;
    const long double x = kMap * (1 + t) / (1 - t);
    values[k] = std::erfc(x) * std::exp(x * x) * (1 + 2 * x);
  }
  for (int j = 0; j < kTerms; ++j) {
    long double sum = 0;
    for (int k = 0; k < kTerms; ++k) sum += values[k] * std::cos(M_PIl * j * (k + 0.5L) / kTerms);
    chebyshev[j] = (j ? 2 : 1) * sum / kTerms;
  }
  // T_j as monomials: T_0 = 1, T_1 = u, T_j = 2 u T_j-1 - T_j-2.
  long double T[kTerms][kTerms] = {}, monomial[kTerms] = {};
  T[0][0] = 1;
  T[1][1] = 1;
  for (int j = 2; j < kTerms; ++j)
    for (int m = 0; m < kTerms; ++m) T[j][m] = (m > 0 ? 2 * T[j - 1][m - 1] : 0) - T[j - 2][m];
  for (int j = 0; j < kTerms; ++j)
    for (int m = 0; m < kTerms; ++m) monomial[m] += chebyshev[j] * T[j][m];
  std::array<double, kTerms> c{};
  for (int m = 0; m < kTerms; ++m) c[m] = static_cast<double>(monomial[m]);
  return c;
}

}  // namespace

const std::array<double, kTerms> kErfcxPolynomial = erfcx_polynomial();

}  // namespace blob_detail

BlobConstants blob_constants(double sigma) {
  const double s2 = sigma * sigma, s3 = s2 * sigma;
  BlobConstants k;
  k.h = 1 / (2 * s2);
  k.w = 1 / (std::sqrt(2.0) * sigma);
  k.f0 = 1 / (std::sqrt(2 * M_PI) * s3);
  k.g0 = k.f0 / (2 * s2);
  k.z0 = 1 / (std::pow(2 * M_PI, 1.5) * s3);
  return k;
}

}  // namespace flapsim
