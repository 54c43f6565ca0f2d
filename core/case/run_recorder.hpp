// A run's summary gathered from the run loop, step by step: the force rows (totals and each wing's), the
// wing-beat rows, the free wing's
// first missed tolerance, the particles' linear impulse, a numerical failure or a stop request; at the end
// the last beat's statistics and the particle wake's report. The warnings are the case's (case_warnings.hpp)
// and the free wing's missed tolerances.
// CaseRun::run() writes it as summary.json; the Python module returns it with the rows in memory.
#pragma once

#include <string>
#include <vector>

#include "core/case/case_run.hpp"
#include "core/common/errors.hpp"
#include "core/common/stop_request.hpp"
#include "core/output/run_summary.hpp"
#include "core/output/wing_beat.hpp"

namespace flapsim {

class RunRecorder {
 public:
  // The case, its reference quantities and the warnings known before the run; `threads` is recorded.
  RunRecorder(const CaseRun& run, int threads);

  void record(const CaseStep& step);
  void record_failure(const NumericalError& error);  // status "numerical_error", with its message
  // Status "interrupted", the signal, and the message naming the last step done.
  void record_interruption(const Interrupted& stop);

  // Everything recorded so far, the last wing beat summarized (root-angle motions) and `wall_time_s`;
  // `outputs` is left to the caller.
  RunSummary summary(double wall_time_s) const;
  const std::vector<WingBeatRow>& beat_rows() const { return beat_rows_; }

 private:
  // summary.json's "particle_wake" from the particles' linear impulse at each step recorded.
  ParticleWakeReport particle_wake_report(const RunSummary& summary) const;

  const CaseRun& run_;
  RunSummary summary_;
  std::vector<WingBeatRow> beat_rows_;
  std::vector<Vec3> particle_impulse_;  // of each step's snapshot, with the particle wake
  std::string first_nonconvergence_;
};

}  // namespace flapsim
