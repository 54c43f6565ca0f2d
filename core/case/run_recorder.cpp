#include "core/case/run_recorder.hpp"

#include <limits>
#include <numbers>

#include "core/aero/particles/particle_field.hpp"
#include "core/case/case_warnings.hpp"
#include "core/common/format.hpp"
#include "core/output/wings_csv.hpp"

namespace flapsim {

RunRecorder::RunRecorder(const CaseRun& run, int threads) : run_(run) {
  const CaseSpec& spec = run.spec();
  RunSummary& s = summary_;
  s.case_name = spec.name;
  s.case_file = spec.file;
  s.threads = threads;
  s.steps = spec.time.steps;
  s.dt = spec.time.dt;
  s.period = spec.motion.periodic() ? spec.motion.period() : std::numeric_limits<double>::infinity();
  s.loads_model = loads_model_name(run.solver().config().loads);
  s.leading_edge = leading_edge_name(*run.solver().config().leading_edge);
  s.speed = spec.flow.speed;
  s.mean_chord = run.model().planform.area() / run.model().planform.span();
  if (spec.motion.periodic()) s.frequency_hz = spec.motion.frequency_hz;
  if (spec.motion.periodic() && spec.flow.speed > 0)  // hover has none
    s.reduced_frequency = std::numbers::pi * spec.motion.frequency_hz * s.mean_chord / spec.flow.speed;
  s.dynamic_pressure = run.dynamic_pressure();
  s.reference_area = run.solver().reference_area();
  s.axes = wind_axes(run.solver().config().freestream.velocity());
  s.rows.reserve(spec.time.steps);
  s.warnings = case_warnings(spec);
}

void RunRecorder::record(const CaseStep& step) {
  if (step.coupling && !step.coupling->converged && first_nonconvergence_.empty())
    first_nonconvergence_ = describe_nonconvergence(*step.coupling, step.beat.t, run_.spec().coupling);
  summary_.rows.push_back(step.forces);
  const std::vector<WingRow> rows = wing_rows(step.snapshot);
  if (summary_.wing_names.empty())
    for (const WingRow& row : rows) summary_.wing_names.emplace_back(row.name);
  std::vector<WingForceRow>& forces = summary_.wing_rows.emplace_back();
  for (const WingRow& row : rows) forces.push_back(row.forces);
  beat_rows_.push_back(step.beat);
  if (run_.spec().wake.model == WakeModel::particles) particle_impulse_.push_back(linear_impulse(step.snapshot.particles));
}

void RunRecorder::record_failure(const NumericalError& error) {
  summary_.status = "numerical_error";
  summary_.error = error.what();
}

void RunRecorder::record_interruption(const Interrupted& stop) {
  const std::vector<ForceRow>& rows = summary_.rows;
  summary_.status = "interrupted";
  summary_.signal = stop.signal();
  summary_.error = std::string(stop.what()) +
                   (rows.empty() ? " before the first step" : " after " + step_label(rows.back().step, rows.back().t));
}

RunSummary RunRecorder::summary(double wall_time_s) const {
  RunSummary s = summary_;
  s.wall_time_s = wall_time_s;
  if (run_.spec().motion.kind == MotionKind::RootAngles) {
    const std::size_t first = statistics_window_start(beat_rows_.size(), s.period, s.dt);
    const double work = first < beat_rows_.size() ? run_.solver().work(beat_rows_[first].t, beat_rows_.back().t) : 0.0;
    s.wing_beat = summarize_wing_beat(beat_rows_, first, work);
    if (s.wing_beat->nonconverged_steps > 0)
      s.warnings.push_back(std::to_string(s.wing_beat->nonconverged_steps) +
                           " steps did not converge; the first: " + first_nonconvergence_);
  }
  if (run_.spec().wake.model == WakeModel::particles) s.particle_wake = particle_wake_report(s);
  return s;
}

ParticleWakeReport RunRecorder::particle_wake_report(const RunSummary& s) const {
  const AeroConfig& c = run_.solver().config();
  ParticleWakeReport r{c.lattice_rows, c.tree_theta, c.viscosity, run_.solver().particle_summary()};
  const std::size_t first = statistics_window_start(particle_impulse_.size(), s.period, s.dt);
  if (first < particle_impulse_.size()) {
    r.window_first_step = s.rows[first].step;
    r.window_last_step = s.rows.back().step;
    r.impulse_change = particle_impulse_.back() - particle_impulse_[first];
  }
  return r;
}

}  // namespace flapsim
