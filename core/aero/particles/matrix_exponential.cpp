#include "core/aero/particles/matrix_exponential.hpp"

#include <cmath>

namespace flapsim {

Mat3 matrix_exponential(const Mat3& a) {
  const double norm = a.cwiseAbs().colwise().sum().maxCoeff();
  const int s = norm > 0.5 ? static_cast<int>(std::ceil(std::log2(norm / 0.5))) : 0;
  const Mat3 scaled = std::ldexp(1.0, -s) * a;
  Mat3 term = Mat3::Identity(), sum = Mat3::Identity();
  for (int k = 1; k <= 13; ++k) {
    term = (term * scaled) / k;
    sum += term;
  }
  for (int k = 0; k < s; ++k) sum = sum * sum;
  return sum;
}

}  // namespace flapsim
