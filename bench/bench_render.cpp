// The wing model figure: building its scene (no GL) and drawing it offscreen (render + read back), at
// the image tests' 640 x 360 and the figure's default 1280 x 720; and a frame of `flapsim render` of the
// forced moth with a 3-beat wake at 1280 x 720, with and without the overlay (panel with force history,
// colour bar, labels, time), and with each frame also encoded into an MP4 as `flapsim render --video`
// does. llvmpipe draws with LP_NUM_THREADS threads (default: one per core). The moth frames report the
// process's CPU time (every thread's: the caller's and llvmpipe's), which a shared machine's load does
// not inflate as it does the wall time. Results in docs/performance.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "core/aero/aero_solver.hpp"
#include "core/case/case_model.hpp"
#include "core/case/case_panel.hpp"
#include "core/case/case_run.hpp"
#include "core/case/input/wing_model_file.hpp"
#include "core/geometry/lattice.hpp"
#include "core/io/shipped_data.hpp"
#include "core/model/mass_properties.hpp"
#include "core/output/force_row.hpp"
#include "core/scene/force_history.hpp"
#include "core/scene/mesh_figure.hpp"
#include "core/scene/wing_scene.hpp"
#include "render/offscreen_renderer.hpp"
#include "render/video_encoder.hpp"

using namespace flapsim;

namespace {

scene::Scene moth_mesh_figure() {
  const WingModel model = load_wing_model(asset_path("moth/model.toml"));
  return scene::mesh_figure_scene(model, make_lattice(*model.planform, {8, 16}), mass_properties(model).mass);
}

void BM_BuildMeshFigureScene(benchmark::State& state) {
  const WingModel model = load_wing_model(asset_path("moth/model.toml"));
  const Lattice lattice = make_lattice(*model.planform, {8, 16});
  const double mass = mass_properties(model).mass;
  for (auto _ : state) benchmark::DoNotOptimize(scene::mesh_figure_scene(model, lattice, mass));
}
BENCHMARK(BM_BuildMeshFigureScene)->Unit(benchmark::kMicrosecond);

void BM_RenderMeshFigure(benchmark::State& state) {
  const scene::Scene scene = moth_mesh_figure();
  render::OffscreenRenderer renderer(render::GlBackend::OSMesa, static_cast<int>(state.range(0)),
                                     static_cast<int>(state.range(1)));
  state.SetLabel(renderer.context().renderer());
  for (auto _ : state) benchmark::DoNotOptimize(renderer.render(scene));
}
// Wall-clock time: llvmpipe rasterises on its own threads.
BENCHMARK(BM_RenderMeshFigure)->Args({640, 360})->Args({1280, 720})->UseRealTime()->Unit(benchmark::kMillisecond);

// The last frame of assets/cases/manduca_forced.toml run for three beats (its 6 x 12 lattice, 40 steps a
// beat, free wake), as `flapsim render` draws it; without the overlay: no panel, colour bar, labels, time.
scene::Scene moth_three_beat_frame(bool overlay) {
  CaseSpec spec = load_case(asset_path("cases/manduca_forced.toml"));
  spec.time.steps = 3 * static_cast<int>(std::lround(spec.motion.period() / spec.time.dt)) + 1;
  AeroSolver solver(aero_config(spec, build_case_model(spec)));
  AeroSnapshot snapshot;
  std::vector<ForceRow> rows;
  scene::WingSceneScaler scaler(WingField::DeltaCp);
  for (int k = 0; k < spec.time.steps; ++k) {
    solver.solve();
    solver.commit(&snapshot);
    rows.push_back({snapshot.step, snapshot.time, snapshot.totals});
    scaler.add(snapshot);
  }
  scene::WingSceneOptions options;
  options.freestream = solver.config().freestream.velocity();
  if (overlay) {
    options.panel = scene::Panel{spec.name, case_panel_rows(spec), {}, scene::force_history_plot(rows)};
    options.panel->plot->cursor_x = snapshot.time;
  }
  scene::Scene s = scene::wing_scene(snapshot, options, scaler.scales());
  if (!overlay) {
    s.colour_bars.clear();
    s.time.reset();
    s.labels.clear();
  }
  return s;
}

// Arguments: the overlay (1) or not (0), samples a pixel (render::kAnimationSamples as `render` draws its
// frames, render::kFigureSamples as figures are drawn).
void BM_RenderMothWakeFrame(benchmark::State& state) {
  const bool overlay = state.range(0) != 0;
  const int samples = static_cast<int>(state.range(1));
  static const scene::Scene with = moth_three_beat_frame(true), without = moth_three_beat_frame(false);
  const scene::Scene& scene = overlay ? with : without;
  render::OffscreenRenderer renderer(render::GlBackend::OSMesa, 1280, 720, samples);
  state.SetLabel(std::string(overlay ? "overlay, " : "no overlay, ") + std::to_string(renderer.samples()) +
                 " samples, " + std::to_string(scene.triangle_count()) +
                 " triangles, " + std::to_string(scene.segments.size()) + " segments, " + renderer.context().renderer());
  for (auto _ : state) benchmark::DoNotOptimize(renderer.render(scene));
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderMothWakeFrame)
    ->Args({1, render::kAnimationSamples})
    ->Args({0, render::kAnimationSamples})
    ->Args({1, render::kFigureSamples})
    ->UseRealTime()->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);

// The frame with the overlay, rendered and encoded (libx264 with VideoOptions' defaults, one encoder
// thread): the per-frame cost of `flapsim render --video`. The partial file is removed at the end.
void BM_RenderAndEncodeMothWakeFrame(benchmark::State& state) {
  static const scene::Scene scene = moth_three_beat_frame(true);
  render::OffscreenRenderer renderer(render::GlBackend::OSMesa, 1280, 720, render::kAnimationSamples);
  render::VideoEncoder encoder(std::filesystem::temp_directory_path() / "flapsim_bench_render.mp4", 1280, 720, 30);
  state.SetLabel("overlay, " + encoder.encoder_name() + ", " + renderer.context().renderer());
  for (auto _ : state) encoder.add(renderer.render(scene));
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderAndEncodeMothWakeFrame)->UseRealTime()->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
