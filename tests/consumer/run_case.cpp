// Runs the shipped peer case for a few steps through flapsim's API, as a program of its own would: the case
// found in the installed data, its length and lattice overridden, every step taken from the run loop.
#include <cstdio>

#include "core/case/case_run.hpp"
#include "core/case/input/case_overrides.hpp"
#include "core/io/shipped_data.hpp"

int main() {
  const flapsim::CaseSpec spec = flapsim::load_case(flapsim::asset_path("cases/peer_flap.toml"),
                                                    toml::table{{"time.steps", 3}, {"lattice.spanwise", 4}});
  const int steps = flapsim::run_steps(spec, [](const flapsim::CaseStep& step) {
    std::printf("step %d Fz %.17g\n", step.index, step.forces.loads.force_i.z());
    return true;
  });
  std::printf("data %s\nsteps %d\n", flapsim::data_root().c_str(), steps);
  return steps == 3 ? 0 : 1;
}
