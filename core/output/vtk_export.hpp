// A run as ParaView files (VTK XML, core/output/vtp_file.hpp), in DIR/vtk/ (docs/outputs.md, "vtk/"):
//   frame_NNNNN.vtp  every wing's lattice at step NNNNN (quads; cell data delta_cp, circulation, wing and,
//                    given the dynamic pressure, delta_p, area, normal, force; point data deflection when a
//                    wing is flexible, 0 on rigid ones)
//   wake_NNNNN.vtp   every wing's wake lattice (quads; cell data circulation, wing, wake_row)
//   veins_NNNNN.vtp  with a structure: every wing's structural nodes (vertices; point data displacement)
//                    and veins (lines) where they are at step NNNNN, deflected and moved with the wing
//   particles_NNNNN.vtp  with the particle wake: its particles and their mirror images (vertices; point
//                    data alpha, sigma, omega = the core vorticity |alpha| / ((2 pi)^(3/2) sigma^3), image)
//   run.pvd          the time index: the files of each step, parts 0, 1 (and 2, 3), at its time t
//   structure.vtp    the structural wing model at rest in wing axes {a}, when the case has one
// Positions in {i}, m (structure: {a}). The files of a step hold its time as field data (TimeValue).
// Quads go (i, j), (i+1, j), (i+1, j+1), (i, j+1) over the lattice rows i (chordwise, aft) and columns j
// (spanwise, from the root): their normal is +z_a on the right wing (dorsal), and the mirror image's is
// reversed by the reflection.
#pragma once

#include <filesystem>
#include <optional>

#include "core/aero/snapshot.hpp"
#include "core/io/staged_output.hpp"
#include "core/model/wing_model.hpp"
#include "core/output/vtp_file.hpp"

namespace flapsim {

// With `dynamic_pressure` (q_ref, Pa) also each panel's delta_p = delta_cp q_ref (Pa), area (m^2), normal
// (unit, toward the upper, dorsal side: where a positive delta_p pushes; on a mirror image the opposite of
// its quad's winding) and force delta_p area normal (N, {i}), from the panel's corners as the solver
// computes them (update_lattice_geometry()).
PolyData wing_surfaces(const AeroSnapshot& snapshot, std::optional<double> dynamic_pressure = std::nullopt);
PolyData wake_lattices(const AeroSnapshot& snapshot);
PolyData particle_points(const AeroSnapshot& snapshot);  // empty without particles
// Nodes as vertices (cell data clamped), beams as lines and skin elements as polygons (cell data section:
// the element's beam or skin section index, element_id: its id in the files).
PolyData structure_mesh(const WingModel& model);
// The structural nodes and veins of every wing with a structure (structure_positions()); point data
// displacement, m, in {a} (0 where the wing's nodes are at rest), cell data wing. Empty if no wing has one.
PolyData wing_structures(const AeroSnapshot& snapshot);

// Writes vtk/frame_*.vtp, vtk/wake_*.vtp, vtk/veins_*.vtp (with a structure), vtk/particles_*.vtp (with
// particles) and vtk/run.pvd of every frame of `snapshots_bin` into `out` (not committed) and returns the
// number of frames. The panel loads need the dynamic pressure of the file's metadata (files written before
// it have none). Throws InputError naming the file if it is not a snapshot file or holds no complete frame.
int write_vtk_series(const std::filesystem::path& snapshots_bin, StagedOutput& out,
                     VtkEncoding encoding = VtkEncoding::Binary);

// Converts RUN_DIR/snapshots.bin into RUN_DIR/vtk/, all files or none; returns the number of frames.
int export_run_vtk(const std::filesystem::path& run_dir, VtkEncoding encoding = VtkEncoding::Binary);

}  // namespace flapsim
