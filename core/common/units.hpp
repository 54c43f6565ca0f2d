// Angles: radians everywhere inside flapsim (docs/conventions.md); degrees only at the edges (case and
// kinematics files, the command line, the session's panels), converted with these two constants.
#pragma once

#include <numbers>

namespace flapsim {

inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;

}  // namespace flapsim
