// The shipped forced moth (assets/cases/manduca_forced.toml: root angles, twist, [structure]) on 4 x 6
// panels per wing and 16 steps a beat, so a beat runs in a fraction of a second.
#pragma once

#include "core/case/case_spec.hpp"
#include "core/io/shipped_data.hpp"

namespace flapsim::test_support {

inline CaseSpec coarse_forced_moth() {
  CaseSpec spec = load_case(asset_path("cases/manduca_forced.toml"));
  spec.lattice.n_chord = 4;
  spec.lattice.n_span = 6;
  spec.time.dt = spec.motion.period() / 16;
  return spec;
}

}  // namespace flapsim::test_support
