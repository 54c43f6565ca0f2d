// `wake` (Fig. 5): the wake after one wing beat, drawn from ahead and below: of the shipped forced moth or
// a case, run for one beat through the run loop in memory; of a run, its snapshot at the end of the first
// beat (its last one when the run is shorter), read back from its snapshots.bin.
#include <cmath>

#include "app/figure_scenes.hpp"
#include "app/progress.hpp"
#include "core/case/case_panel.hpp"
#include "core/case/case_run.hpp"
#include "core/common/errors.hpp"
#include "core/io/shipped_data.hpp"
#include "core/output/aero_frames.hpp"
#include "core/scene/wake_figure.hpp"

namespace flapsim::app {
namespace {

int one_beat_steps(const CaseSpec& spec) {  // steps round(T / dt) + 1: the last at t = T
  return static_cast<int>(std::lround(spec.motion.period() / spec.time.dt)) + 1;
}

scene::Scene scene_of(const AeroSnapshot& snapshot, const CaseSpec& spec, int width_px, int height_px) {
  const Vec3 freestream = Freestream{spec.flow.speed, spec.flow.alpha, spec.flow.beta}.velocity();
  return scene::wake_figure_scene(snapshot, freestream, case_panel_rows(spec), width_px, height_px);
}

// The run's snapshot at the end of the first beat, or its last.
AeroSnapshot run_snapshot(const std::filesystem::path& run_dir, const CaseSpec& spec) {
  const SnapshotReader reader(run_dir / "snapshots.bin");
  if (reader.frames() == 0) throw InputError((run_dir / "snapshots.bin").string(), 0, "no steps in it");
  const std::size_t index = std::min<std::size_t>(reader.frames(), one_beat_steps(spec)) - 1;
  return aero_snapshot(reader.frame(index), reader.metadata());
}

}  // namespace

std::string wake_unavailable(const FigureSource& source) {
  if (source.spec && !source.spec->motion.periodic()) return "the case's motion is fixed: it has no wing beat";
  if (!source.run_dir.empty() && !std::filesystem::exists(source.run_dir / "snapshots.bin"))
    return "the run has no snapshots.bin (it was run with --no-snapshots)";
  return "";
}

scene::Scene wake_figure_scene(const CaseSpec& spec, int width_px, int height_px, bool quiet) {
  if (!spec.motion.periodic()) throw InputError(spec.file.string(), 0, "the wake figure needs a periodic motion");
  CaseSpec one_beat = spec;
  one_beat.time.steps = one_beat_steps(spec);
  Progress progress("wake: run " + spec.name, one_beat.time.steps, !quiet);
  AeroSnapshot last;
  run_steps(one_beat, [&](const CaseStep& step) {
    if (step.index + 1 == one_beat.time.steps) last = step.snapshot;
    progress.update(step.index + 1);
    return true;
  });
  progress.finish();
  return scene_of(last, spec, width_px, height_px);
}

scene::Scene wake_figure(const FigureOptions& options) {
  const auto& spec = options.source.spec;
  if (spec && !options.source.run_dir.empty())
    return scene_of(run_snapshot(options.source.run_dir, *spec), *spec, options.width_px, options.height_px);
  return wake_figure_scene(spec ? *spec : load_case(asset_path("cases/manduca_forced.toml")), options.width_px,
                           options.height_px, options.quiet);
}

}  // namespace flapsim::app
