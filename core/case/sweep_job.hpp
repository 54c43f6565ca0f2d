// The work of `flapsim sweep SWEEP.toml -o DIR` (docs/sweeps.md): a case run once per set of values of
// its varied keys (core/case/input/sweep_file.hpp), several cases at once, into DIR:
//   sweep.json      what the sweep is (the case file's text, mode, keys and values): a directory holding
//                   another sweep is refused, one holding this sweep is resumed
//   cases/NNN/      each case's forces.csv, wing_beat.csv (root-angle motions) and summary.json, committed
//                   whole when the case has ended (a numerical failure included, as `flapsim run` keeps it)
//   sweep.csv       a row per finished case, in case order (core/output/sweep_table.hpp)
// Each case runs on one OpenMP thread, so the files do not depend on how many cases run at once.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/case/case_spec.hpp"
#include "core/case/input/sweep_file.hpp"
#include "core/case/run_cost.hpp"
#include "core/io/staged_output.hpp"
#include "core/output/sweep_table.hpp"

namespace flapsim {

struct SweepResult {
  SweepSpec spec;
  std::vector<SweepRow> rows;  // every finished case, in case order
  std::vector<SweepRow> richardson;  // mode = "refine": the order and extrapolated rows (richardson_rows)
  int ran = 0;                 // cases run by this call
  int skipped = 0;             // cases an earlier run of the same sweep had finished
};

struct SweepJob {
  std::filesystem::path sweep_file;
  std::filesystem::path output_dir;
  int jobs = 1;       // cases run at once (>= 1)
  RunBudget budget;   // of each case (core/case/run_cost.hpp)
  // Called once per case run, as it ends, one call at a time: its row (status and outputs).
  std::function<void(const SweepCase&, const SweepRow&)> on_case;
  // Files added to DIR with sweep.csv, committed with it (`flapsim sweep`: sweep.png).
  std::function<void(const SweepResult&, const StagedOutput&)> extra_output;
};

// A sweep read and checked, each of its cases loaded with its values: the steps of a sweep, shared by
// run_sweep (threads of one process) and `flapsim sweep` under MPI (app/sweep_ranks.hpp: rank 0 claims the
// directory, hands the cases out and writes the table; the other ranks run the cases it gives them).
class Sweep {
 public:
  // Loads the sweep and every one of its cases with its values; writes nothing (InputError "<sweep
  // file>:<line>: [vary]: case NNN (key = value, ...): <the case's error>"; in refine mode, levels that
  // do not all end at the same time: "[vary] time.dt: ...").
  explicit Sweep(SweepJob job);

  const SweepJob& job() const { return job_; }
  const SweepSpec& spec() const { return spec_; }
  const std::vector<SweepCase>& cases() const { return cases_; }

  // Refuses a DIR holding another sweep, or files but no sweep.json (InputError naming it, DIR untouched);
  // records this sweep in a new one. Returns the cases not finished yet (indices of cases()), in order.
  std::vector<std::size_t> claim_directory() const;
  // Runs case c into DIR/cases/NNN on the calling thread and one OpenMP thread, committed whole when it
  // has ended (a numerical failure included); a stop request ends it uncommitted and throws Interrupted.
  void run_case(std::size_t c) const;
  // Case c's row, if its directory is there (an earlier run or run_case finished it).
  std::optional<SweepRow> row(std::size_t c) const;
  // Writes sweep.csv of every finished case (a refine sweep's Richardson rows after them, once every level
  // has finished) and job().extra_output's files, committed together.
  SweepResult write_table(int ran, int skipped) const;

 private:
  SweepJob job_;
  SweepSpec spec_;
  std::vector<SweepCase> cases_;
  std::vector<CaseSpec> case_specs_;  // (cases_.size())
};

// The whole sweep in this process: Sweep's steps with the cases not finished run `jobs` at a time, then
// sweep.csv of every finished case. A stop request (Ctrl-C, core/common/stop_request.hpp) lets the cases
// running end unfinished and uncommitted, starts no other, writes sweep.csv of the finished ones and
// rethrows Interrupted.
SweepResult run_sweep(const SweepJob& job);

}  // namespace flapsim
