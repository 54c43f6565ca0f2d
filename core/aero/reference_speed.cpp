#include "core/aero/reference_speed.hpp"

#include <cmath>

#include "core/common/errors.hpp"

namespace flapsim {

double mean_tip_speed(const AeroWing& wing, int samples) {
  const Lattice& l = wing.lattice;
  const std::string key = "[aero] reference_speed";
  const double period = wing.motion ? wing.motion->period() : INFINITY;
  if (!std::isfinite(period) || !(period > 0))
    throw InputError(key, 0, "wing '" + wing.name + "' is not flapping: without a freestream, give a reference speed");
  const Vec3 tip = 0.5 * (l.corners[l.node(0, l.n_span)] + l.corners[l.node(l.n_chord, l.n_span)]);
  double sum = 0;
  for (int k = 0; k < samples; ++k) {
    const WingPose p = wing.motion->pose((k + 0.5) * period / samples);
    sum += (p.velocity + p.omega.cross(p.T_ia * tip)).norm();
  }
  const double mean = sum / samples;
  if (!(mean > 0))
    throw InputError(key, 0,
                     "the tip of wing '" + wing.name + "' does not move: without a freestream, give a reference speed");
  return mean;
}

}  // namespace flapsim
