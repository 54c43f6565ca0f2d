// A small flapping case for the session's tests: a symmetric pair of 0.2 x 0.05 m rectangles, 2 x 3 panels
// per wing, phi = 5 + 30 sin(2 pi 10 t) and theta = 10 cos(2 pi 10 t) degrees, free wake, 8 steps a beat.
#pragma once

#include <string>

namespace flapsim::test_support {

inline std::string small_flap_case_toml(int cycles) {
  return R"(
name = "flap"
[flow]
speed = 3.0
[wing]
span = 0.2
chord = 0.05
symmetric = true
[lattice]
chordwise = 2
spanwise = 3
[motion]
kind = "root_angles"
frequency_hz = 10.0
[motion.phi_deg]
mean = 5.0
sin = [30.0]
[motion.theta_deg]
mean = 0.0
cos = [10.0]
[wake]
model = "free"
[time]
steps_per_cycle = 8
cycles = )" + std::to_string(cycles) + "\n";
}

}  // namespace flapsim::test_support
