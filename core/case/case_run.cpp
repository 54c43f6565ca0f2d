#include "core/case/case_run.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include "core/case/toml_section.hpp"
#include "core/common/errors.hpp"
#include "core/output/aero_frames.hpp"
#include "core/output/forces_csv.hpp"

namespace flapsim {

AeroConfig aero_config(const CaseSpec& spec, const CaseModel& model) {
  AeroConfig c;
  c.wings = {AeroWing{"right", model.lattice, model.motion}};
  c.symmetric = spec.wing.symmetric;
  c.freestream = {spec.flow.speed, spec.flow.alpha, spec.flow.beta};
  c.density = spec.flow.density;
  c.dt = spec.time.dt;
  c.steps = spec.time.steps;
  c.wake = spec.wake.model;
  c.shed_fraction = spec.wake.shed_fraction;
  c.core_radius = spec.wake.core_radius > 0 ? spec.wake.core_radius : default_core_radius(model.lattice);
  c.reference_area = model.reference_area();
  return c;
}

CaseRun::CaseRun(CaseSpec spec) : spec_(std::move(spec)), model_(build_case_model(spec_)) {
  try {
    solver_ = std::make_unique<AeroSolver>(aero_config(spec_, model_));
  } catch (const InputError& e) {  // the solver knows its setting, not the file it came from
    throw InputError(spec_.file.string(), 0, e.what());
  }
}

RunSummary CaseRun::run(StagedOutput& out, const CaseRunOptions& options) {
  RunSummary summary;
  summary.case_name = spec_.name;
  summary.case_file = spec_.file;
  summary.threads = options.threads;
  summary.steps = spec_.time.steps;
  summary.dt = spec_.time.dt;
  summary.period = spec_.motion.periodic() ? spec_.motion.period() : std::numeric_limits<double>::infinity();
  const double u_ref = solver_->reference_speed();
  summary.dynamic_pressure = 0.5 * spec_.flow.density * u_ref * u_ref;
  summary.reference_area = solver_->reference_area();
  summary.axes = wind_axes(solver_->config().freestream.velocity());
  summary.rows.reserve(spec_.time.steps);
  if (spec_.structure)
    summary.warnings.push_back("[structure] is not used by run: the wing stays rigid (the coupling is issue 5)");
  if (spec_.motion.periodic() && spec_.time.steps * spec_.time.dt < summary.period)
    summary.warnings.push_back("the run is shorter than one cycle: the statistics cover every step");

  const auto start = std::chrono::steady_clock::now();
  ForcesCsvWriter forces(out.file("forces.csv"));
  summary.outputs.push_back("forces.csv");
  std::optional<SnapshotWriter> frames;
  AeroSnapshot snapshot;
  try {
    for (int k = 0; k < spec_.time.steps; ++k) {
      solver_->solve();
      solver_->commit(&snapshot);
      ForceRow row{snapshot.step, snapshot.time, snapshot.totals};
      if (k == options.fault_step) row.loads.force_i.x() = std::numeric_limits<double>::quiet_NaN();
      if (!row.finite())
        throw NumericalError("step " + std::to_string(row.step) + " (t = " + format_number(row.t) +
                             " s): the loads are not finite");
      forces.write(row);
      if (options.snapshots) {
        if (!frames) {
          frames.emplace(out.file("snapshots.bin"),
                         aero_frames_metadata(snapshot, spec_.name, spec_.time.dt, spec_.time.steps));
          summary.outputs.push_back("snapshots.bin");
        }
        frames->write(aero_frame(snapshot));
      }
      summary.rows.push_back(row);
      if (options.on_step) options.on_step(k + 1);
    }
  } catch (const NumericalError& e) {
    summary.status = "numerical_error";
    summary.error = e.what();
  }
  summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  summary.outputs.push_back("summary.json");
  write_summary_json(out.file("summary.json"), summary);
  return summary;
}

}  // namespace flapsim
