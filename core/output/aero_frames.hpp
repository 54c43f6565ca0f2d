// The aerodynamic state of a step (AeroSnapshot, core/aero/snapshot.hpp) as the named arrays of a
// snapshots.bin frame, and back: what `flapsim run` writes and what the renderer reads. docs/outputs.md
// lists the arrays.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "core/aero/snapshot.hpp"
#include "core/output/snapshot_file.hpp"

namespace flapsim {

// The file header's metadata: the run (with the dynamic pressure q_ref of Delta Cp, Pa, when given: > 0)
// and, per wing (real wings, then their mirror images), its name, whether it is an image, of which wing,
// its panel counts and, with a structure model, its structure.
nlohmann::json aero_frames_metadata(const AeroSnapshot& first, const std::string& case_name, double dt, int steps,
                                    double dynamic_pressure = 0);

SnapshotFrame aero_frame(const AeroSnapshot& snapshot);

// The inverse of aero_frame() given the file's metadata: geometry, circulation, Delta Cp and the wake of
// every wing, its placement, structure and node displacement (each left at its default when a file
// written before them lacks it), the particles (none if the frame has no particles.* arrays), each
// wing's force_i, moment_i and power, and the totals (force_i,
// moment_i, lift, drag, side, CL, CD, CY, power). Throws InputError naming the array if one is missing
// or misshapen.
AeroSnapshot aero_snapshot(const SnapshotFrame& frame, const nlohmann::json& metadata);

}  // namespace flapsim
