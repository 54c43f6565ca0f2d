// What can be known about a run before its first step and is worth a warning: settings it ignores, a
// length or time step that leaves the statistics or the wing-beat plot without the steps they need.
// `flapsim check` prints them, `flapsim run` prints them before step 0 and lists them in summary.json, so
// nothing found after the solve can throw the solve away.
#pragma once

#include <string>
#include <vector>

#include "core/case/case_spec.hpp"

namespace flapsim {

// The steps of the run's last period of the motion: min(steps, floor(T / dt) + 1); `steps` for a motion
// without a period. The wing-beat plot (core/scene/forces_figure.hpp last_wing_beat) needs two.
int last_period_steps(const CaseSpec& spec);

// In the order found, each one sentence without a trailing period.
std::vector<std::string> case_warnings(const CaseSpec& spec);

}  // namespace flapsim
