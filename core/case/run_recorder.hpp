// A run's summary gathered from the run loop, step by step: the force and wing-beat rows, the free wing's
// first missed tolerance, the particles' linear impulse, a numerical failure; at the end the last beat's
// statistics, the particle wake's report and the warnings.
// CaseRun::run() writes it as summary.json; the Python module returns it with the rows in memory.
#pragma once

#include <string>
#include <vector>

#include "core/case/case_run.hpp"
#include "core/common/errors.hpp"
#include "core/output/run_summary.hpp"
#include "core/output/wing_beat.hpp"

namespace flapsim {

class RunRecorder {
 public:
  // The case, its reference quantities and the warnings known before the run; `threads` is recorded.
  RunRecorder(const CaseRun& run, int threads);

  void record(const CaseStep& step);
  void record_failure(const NumericalError& error);  // status "numerical_error", with its message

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
