#include "core/case/case_warnings.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/format.hpp"

namespace flapsim {

int last_period_steps(const CaseSpec& spec) {
  if (!spec.motion.periodic()) return spec.time.steps;
  // Steps at t = k dt lie within one period T of the last: floor(T / dt) + 1 of them (1e-9: rounding).
  const double per_period = std::floor(spec.motion.period() / spec.time.dt * (1 + 1e-9)) + 1;
  return static_cast<int>(std::min<double>(spec.time.steps, per_period));
}

std::vector<std::string> case_warnings(const CaseSpec& spec) {
  std::vector<std::string> w;
  const bool flapping = spec.motion.kind == MotionKind::RootAngles;
  const bool free_wing = spec.structure && spec.coupling.condition == WingCondition::Free;
  if (free_wing && spec.motion.angles.twist)
    w.push_back("[coupling] wing = \"free\": the prescribed twist is not applied (the structure twists the wing)");
  if (spec.structure && !flapping)
    w.push_back("[structure] is used by root-angle motions only (inertial force, free wing): this run ignores it");
  if (!spec.motion.periodic()) return w;
  const double period = spec.motion.period();
  if (2 * spec.time.dt > period)
    w.push_back("[time] dt = " + format_number(spec.time.dt) + " s is more than half the motion's period (" +
                format_number(period) + " s): fewer than two steps a period cannot follow the motion");
  if (spec.time.steps * spec.time.dt < period)
    w.push_back("the run is shorter than one cycle: the statistics cover every step");
  if (flapping && last_period_steps(spec) < 2)
    w.push_back("the last wing beat has " + std::to_string(last_period_steps(spec)) +
                " step: wing_beat.png needs two, so there will be none");
  return w;
}

}  // namespace flapsim
