// exp(-s) for s in [0, 700] without branches, so that loops calling it vectorise: Cody-Waite reduction
// s = k ln 2 + r, |r| <= ln 2 / 2, then e^-r by its Taylor polynomial (degree 13: truncation below 5e-18)
// and 2^-k assembled in the exponent bits. Relative error below 2e-16; the same bits on every instruction
// set, since it uses only IEEE +, *, and integer shifts.
#pragma once

#include <bit>
#include <cstdint>

namespace flapsim {

[[gnu::always_inline]] inline double exp_neg(double s) {
  constexpr double kLog2e = 1.4426950408889634, kShifter = 0x1.8p52;  // t - kShifter = round(s log2 e)
  constexpr double kLn2Hi = 0x1.62e42fee00000p-1, kLn2Lo = 0x1.a39ef35793c76p-33;  // k * kLn2Hi is exact
  const double t = s * kLog2e + kShifter;
  const double k = t - kShifter;
  const double r = (k * kLn2Hi - s) + k * kLn2Lo;  // -(s - k ln 2)
  double p = 1.0 / 6227020800.0;                   // 1/13!, then Horner down to 1/0!
  p = p * r + 1.0 / 479001600.0;
  p = p * r + 1.0 / 39916800.0;
  p = p * r + 1.0 / 3628800.0;
  p = p * r + 1.0 / 362880.0;
  p = p * r + 1.0 / 40320.0;
  p = p * r + 1.0 / 5040.0;
  p = p * r + 1.0 / 720.0;
  p = p * r + 1.0 / 120.0;
  p = p * r + 1.0 / 24.0;
  p = p * r + 1.0 / 6.0;
  p = p * r + 0.5;
  p = p * r + 1.0;
  p = p * r + 1.0;
  const std::int64_t kb = std::bit_cast<std::int64_t>(t) - std::bit_cast<std::int64_t>(kShifter);
  return p * std::bit_cast<double>((1023 - kb) << 52);
}

}  // namespace flapsim
