// What `flapsim run` and `flapsim render` share: the case's run into its output directory, with the
// warnings known before step 0, a progress bar, and Ctrl-C (SIGINT, SIGTERM, SIGHUP) ending the run
// between steps with every step so far kept.
#pragma once

#include <filesystem>
#include <string>

#include "core/case/case_run.hpp"

namespace flapsim::app {

struct RunJobOptions {
  bool quiet = false;     // no progress bar (the warnings are printed all the same)
  int threads = 0;        // OpenMP threads; 0: every core
  bool snapshots = true;  // snapshots.bin
  int fault_step = -1;    // CaseRunOptions::fault_step
};

// Prints the case's warnings (core/case/case_warnings.hpp) on stderr, then runs every step into `out`
// (not committed) with a progress bar. Needs a StopRequest in the caller for Ctrl-C to end the run
// cleanly. The summary's status says how it ended: "ok", "numerical_error" or "interrupted".
RunSummary run_into(CaseRun& run, StagedOutput& out, const RunJobOptions& options);

// For a run that did not end "ok": one line on stderr saying why and that its steps, and `kept` (e.g.
// " and 12 frames"), are in `dir`; returns the exit status (kExitNumericalError, or 128 +
// the signal). kExitOk and nothing printed for an "ok" run.
int unfinished_run_status(const RunSummary& summary, const std::filesystem::path& dir, const std::string& kept = "");

}  // namespace flapsim::app
