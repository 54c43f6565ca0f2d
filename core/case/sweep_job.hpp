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
#include <string>
#include <vector>

#include "core/case/input/sweep_file.hpp"
#include "core/case/run_cost.hpp"
#include "core/io/staged_output.hpp"
#include "core/output/sweep_table.hpp"

namespace flapsim {

struct SweepResult {
  SweepSpec spec;
  std::vector<SweepRow> rows;  // every finished case, in case order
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

// Loads the sweep and every one of its cases with its values before anything is written (InputError
// "<sweep file>:<line>: [vary]: case NNN (key = value, ...): <the case's error>"; a DIR holding another
// sweep or other files: InputError naming it, DIR untouched). Then runs the cases not yet finished,
// `jobs` at a time, and writes sweep.csv of every finished case. A stop request (Ctrl-C,
// core/common/stop_request.hpp) lets the cases running end unfinished and uncommitted, starts no other,
// writes sweep.csv of the finished ones and rethrows Interrupted.
SweepResult run_sweep(const SweepJob& job);

}  // namespace flapsim
