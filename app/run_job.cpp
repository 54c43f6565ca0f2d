#include "app/run_job.hpp"

#include <omp.h>

#include <cstdio>

#include "app/commands.hpp"
#include "app/progress.hpp"
#include "core/case/case_warnings.hpp"

namespace flapsim::app {

RunSummary run_into(CaseRun& run, StagedOutput& out, const RunJobOptions& options) {
  for (const std::string& warning : case_warnings(run.spec()))
    std::fprintf(stderr, "flapsim: warning: %s\n", warning.c_str());
  if (options.threads > 0) omp_set_num_threads(options.threads);
  Progress progress("run " + run.spec().name, run.spec().time.steps, !options.quiet);
  CaseRunOptions run_options;
  run_options.snapshots = options.snapshots;
  run_options.threads = omp_get_max_threads();
  run_options.on_step = [&progress](int done) { progress.update(done); };
  run_options.fault_step = options.fault_step;
  RunSummary summary = run.run(out, run_options);
  progress.finish();
  return summary;
}

int unfinished_run_status(const RunSummary& summary, const std::filesystem::path& dir, const std::string& kept) {
  if (summary.status == "ok") return kExitOk;
  const bool interrupted = summary.status == "interrupted";
  std::fprintf(stderr, "flapsim: %s%s; the %zu steps %s%s are in %s\n", interrupted ? "" : "numerical error: ",
               summary.error.c_str(), summary.rows.size(), interrupted ? "so far" : "before it", kept.c_str(),
               dir.string().c_str());
  return interrupted ? 128 + summary.signal : kExitNumericalError;  // the shell's convention for a signal
}

}  // namespace flapsim::app
