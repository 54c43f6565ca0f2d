// The `[coupling]` section of a case into CouplingOptions (core/coupling/coupling_options.hpp).
#pragma once

#include "core/case/input/toml_section.hpp"
#include "core/coupling/coupling_options.hpp"

namespace flapsim {

// Reads `[coupling]`: wing ("forced" | "free"), spline ("finite" | "infinite"), alpha (> 0), spline_grid
// (>= 2), tolerance (> 0), max_iterations (>= 1), relaxation (0 < r <= 1), on_nonconvergence ("continue" |
// "stop"), deflection_rate (bool), structure ("quasi_static" | "dynamic"), damping_ratio (>= 0). Errors name
// the file, line and key.
CouplingOptions parse_coupling_section(const TomlSection& section);

}  // namespace flapsim
