// The reference speed of a flapping wing, for coefficients and the solver's scales in hover (no freestream).
#pragma once

#include "core/aero/aero_config.hpp"

namespace flapsim {

// The mean speed over one period of the motion of the midpoint of the wing's tip chord (its lattice's
// outermost station), moving with the wing's rigid pose. For a sinusoidal stroke of peak-to-peak
// amplitude Phi at frequency f it is Ellington's mean wingtip speed 2 Phi f R (Ellington 1984, Phil. Trans.
// R. Soc. Lond. B 305, "III. Kinematics"), R the hinge-to-tip distance. Averaged over `samples` instants
// (midpoint rule). InputError if the motion is not periodic or the tip does not move.
double mean_tip_speed(const AeroWing& wing, int samples = 256);

}  // namespace flapsim
