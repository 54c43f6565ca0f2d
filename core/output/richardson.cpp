#include "core/output/richardson.hpp"

#include <cmath>
#include <limits>

namespace flapsim {

Richardson richardson(double finest, double middle, double coarsest, double ratio) {
  const double quotient = (coarsest - middle) / (middle - finest);  // r^p
  if (!(quotient > 0.0) || !std::isfinite(quotient))
    return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  const double order = std::log(quotient) / std::log(ratio);
  if (quotient == 1.0) return {order, std::numeric_limits<double>::quiet_NaN()};  // p = 0: no convergence to extrapolate
  return {order, finest + (finest - middle) / (quotient - 1.0)};
}

}  // namespace flapsim
