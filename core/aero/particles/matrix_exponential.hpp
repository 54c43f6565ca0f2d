// exp(A) of a 3 x 3 matrix by scaling and squaring with the Taylor series (Moler & Van Loan 2003, SIAM
// Review 45, method 3): A / 2^s of 1-norm at most 1/2, 13 terms (truncation below 1e-14), s squarings.
#pragma once

#include "core/common/types.hpp"

namespace flapsim {

Mat3 matrix_exponential(const Mat3& a);

}  // namespace flapsim
