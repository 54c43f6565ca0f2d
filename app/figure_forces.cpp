// `forces` (Figs. 6-8): the shipped Manduca sexta cases forced, free and no wake, each run into a staging
// directory that is never committed (so nothing is left behind), the last wing beat of its wing_beat.csv.
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <string>

#include "app/figure_scenes.hpp"
#include "core/case/case_run.hpp"
#include "core/common/errors.hpp"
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

std::filesystem::path scratch_dir() {
  static std::atomic<int> serial{0};
  return std::filesystem::temp_directory_path() /
         ("flapsim-forces-" + std::to_string(::getpid()) + "-" + std::to_string(serial++));
}

scene::ForceHistory last_beat_of(const ForcesCase& c) {
  CaseRun run(load_case(asset_path(c.asset)));
  if (!run.spec().motion.periodic())
    throw InputError(run.spec().file.string() + ": the forces figure needs a periodic motion");
  StagedOutput out(scratch_dir());
  CaseRunOptions options;
  options.snapshots = false;
  const RunSummary summary = run.run(out, options);
  if (summary.status != "ok") throw NumericalError(run.spec().file.string() + ": " + summary.error);
  return scene::last_wing_beat(CsvTable::read(out.file("wing_beat.csv").string()), c.name, run.spec().motion.period());
}

}  // namespace

scene::PlotFigure forces_figure(const FigureOptions&) {
  std::vector<scene::ForceHistory> runs;
  for (const ForcesCase& c : kCases) runs.push_back(last_beat_of(c));
  return scene::forces_plot("Aerodynamic force over the last wing beat, Manduca sexta at 3.36 m/s (cf. Figs. 6–8)",
                            runs);
}

}  // namespace flapsim::app
