// `forces` (Figs. 6-8): the last wing beat of a run's wing_beat.csv: of the shipped Manduca sexta cases
// forced, free and no wake, or of a case, each run into a staging directory that is never committed (so
// nothing is left behind); or of a finished run, read from its directory.
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <string>

#include "app/figure_scenes.hpp"
#include "app/progress.hpp"
#include "core/case/case_run.hpp"
#include "core/common/errors.hpp"
#include "core/common/stop_request.hpp"
#include "core/io/csv_table.hpp"
#include "core/io/shipped_data.hpp"
#include "core/io/staged_output.hpp"
#include "core/scene/forces_figure.hpp"

namespace flapsim::app {
namespace {

struct ForcesCase {
  const char* name;   // legend text
  const char* asset;  // under assets/
};
constexpr ForcesCase kCases[] = {
    {"forced", "cases/manduca_forced.toml"},
    {"free", "cases/manduca_free.toml"},
    {"no wake", "cases/manduca_nowake.toml"},
};

// In the system's temporary directory (TMPDIR, else /tmp): a TMPDIR that names no directory is the user's
// to fix, so it is said plainly rather than as the library's "temp_directory_path" error.
std::filesystem::path scratch_dir() {
  static std::atomic<int> serial{0};
  std::error_code error;
  const std::filesystem::path tmp = std::filesystem::temp_directory_path(error);
  if (error)
    throw InputError("no temporary directory for the forces figure's runs (TMPDIR, else /tmp): " + error.message());
  return tmp / ("flapsim-forces-" + std::to_string(::getpid()) + "-" + std::to_string(serial++));
}

scene::ForceHistory last_beat_of(CaseSpec spec, const std::string& legend, bool quiet) {
  CaseRun run(std::move(spec));
  StagedOutput out(scratch_dir());
  CaseRunOptions options;
  options.snapshots = false;
  Progress progress("forces: run " + run.spec().name, run.spec().time.steps, !quiet);
  options.on_step = [&progress](int done) { progress.update(done); };
  const RunSummary summary = run.run(out, options);
  progress.finish();
  if (summary.status == "interrupted") throw Interrupted(summary.signal);
  if (summary.status != "ok") throw NumericalError(run.spec().file.string() + ": " + summary.error);
  return scene::last_wing_beat(CsvTable::read(out.file("wing_beat.csv").string()), legend, run.spec().motion.period());
}

}  // namespace

std::string forces_unavailable(const FigureSource& source) {
  if (source.spec && source.spec->motion.kind != MotionKind::RootAngles)
    return std::string("the case's motion is ") + name_of(kMotionKindNames, source.spec->motion.kind) +
           ", not root angles: it has no wing_beat.csv";
  if (!source.run_dir.empty() && !std::filesystem::exists(source.run_dir / "wing_beat.csv"))
    return "the run has no wing_beat.csv";
  return "";
}

scene::PlotFigure forces_figure(const FigureOptions& options) {
  const FigureSource& source = options.source;
  if (!source.spec) {
    std::vector<scene::ForceHistory> runs;
    for (const ForcesCase& c : kCases) runs.push_back(last_beat_of(load_case(asset_path(c.asset)), c.name, options.quiet));
    return scene::forces_plot("Aerodynamic force over the last wing beat, Manduca sexta at 3.36 m/s (cf. Figs. 6–8)",
                              runs);
  }
  const CaseSpec& spec = *source.spec;
  const scene::ForceHistory beat =
      source.run_dir.empty()
          ? last_beat_of(spec, spec.name, options.quiet)
          : scene::last_wing_beat(CsvTable::read((source.run_dir / "wing_beat.csv").string()), spec.name,
                                  spec.motion.period());
  return scene::forces_plot("Aerodynamic force over the last wing beat: " + spec.name, {beat});
}

}  // namespace flapsim::app
