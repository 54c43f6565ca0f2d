// The wing model figure: building its scene (no GL) and drawing it offscreen (render + read back), at
// the image tests' 640 x 360 and the figure's default 1280 x 720. llvmpipe draws with LP_NUM_THREADS
// threads (default: one per core). Results in docs/performance.md.
#include <benchmark/benchmark.h>

#include "core/geometry/lattice.hpp"
#include "core/io/staged_output.hpp"
#include "core/model/mass_properties.hpp"
#include "core/model/wing_model.hpp"
#include "core/scene/mesh_figure.hpp"
#include "render/offscreen_renderer.hpp"

using namespace flapsim;

namespace {

scene::Scene moth_mesh_figure() {
  const WingModel model = load_wing_model(asset_path("moth/model.toml"));
  return scene::mesh_figure_scene(model, make_lattice(model.planform, {8, 16}), mass_properties(model).mass);
}

void BM_BuildMeshFigureScene(benchmark::State& state) {
  const WingModel model = load_wing_model(asset_path("moth/model.toml"));
  const Lattice lattice = make_lattice(model.planform, {8, 16});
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

}  // namespace

BENCHMARK_MAIN();
