// A case run through the unsteady vortex-lattice solver into an output directory: forces.csv row by row,
// snapshots.bin frame by frame, wing_beat.csv for root-angle motions, summary.json at the end
// (docs/outputs.md). With [structure] the wing's mass gives the inertial force; with [coupling] wing =
// "free" each step iterates the elastic deflection (core/coupling/free_wing_coupler.hpp); the snapshots
// then carry the structure and where its nodes are (core/case/structure_snapshot.hpp). Everything is
// validated when the CaseRun is made, before anything is written.
#pragma once

#include <functional>
#include <memory>

#include "core/aero/aero_solver.hpp"
#include "core/case/case_model.hpp"
#include "core/case/case_spec.hpp"
#include "core/coupling/free_wing_coupler.hpp"
#include "core/io/staged_output.hpp"
#include "core/output/run_summary.hpp"

namespace flapsim {

// The solver's configuration of a case: its right wing (and the mirror image when symmetric).
AeroConfig aero_config(const CaseSpec& spec, const CaseModel& model);

struct CaseRunOptions {
  bool snapshots = true;                      // write snapshots.bin
  int threads = 1;                            // recorded in the summary (the caller sets OpenMP's)
  std::function<void(int steps_done)> on_step;  // called after every committed step
  std::function<void(const AeroSnapshot&)> on_snapshot;  // each committed step's state, before on_step
  int fault_step = -1;  // testing aid: the loads of this step are made NaN, as a blow-up would make them
};

class CaseRun {
 public:
  // Builds the geometry, motion and solver; throws InputError naming the case file.
  explicit CaseRun(CaseSpec spec);

  const CaseSpec& spec() const { return spec_; }
  const CaseModel& model() const { return model_; }
  const AeroSolver& solver() const { return *solver_; }

  // Runs every step, writing into `out` (not committed). A NumericalError from the solver, or loads that
  // are not finite, stop the run: the summary's status says so and names the step; the files keep every
  // step before it. Call once.
  RunSummary run(StagedOutput& out, const CaseRunOptions& options);

 private:
  WingBeatRow wing_beat_row(const AeroSolution& solution) const;

  CaseSpec spec_;
  CaseModel model_;
  std::unique_ptr<AeroSolver> solver_;
  std::optional<FeMassProperties> wing_mass_;  // with [structure]: of the right wing
  std::shared_ptr<const WingStructure> structure_;  // with [structure]: drawn on every wing of the snapshots
  std::unique_ptr<FreeWingCoupler> coupler_;   // a free wing
};

}  // namespace flapsim
