// The roots figure (the shipped Manduca sexta kinematics, 4 series of 201 points) drawn by Cairo, no GL:
// laid out and rasterised into an RGBA image at 640 x 360, 1280 x 720 and 2560 x 1440, and written as
// PNG, SVG and PDF at 1280 x 720 (pixels, points) into the temporary directory. Results in
// docs/performance.md.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "core/case/input/kinematics_file.hpp"
#include "core/io/shipped_data.hpp"
#include "core/scene/roots_figure.hpp"
#include "render/plot/plot_output.hpp"

using namespace flapsim;

namespace {

scene::PlotFigure roots_figure() {
  const KinematicsFile k = load_kinematics_toml(asset_path("kinematics/manduca_22hz.toml"));
  return scene::roots_plot(k.name, k.angles, k.frequency_hz);
}

void BM_PlotImage(benchmark::State& state) {
  const scene::PlotFigure figure = roots_figure();
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  for (auto _ : state) benchmark::DoNotOptimize(plot::plot_image(figure, width, height));
}
BENCHMARK(BM_PlotImage)->Args({640, 360})->Args({1280, 720})->Args({2560, 1440})->Unit(benchmark::kMillisecond);

void BM_WritePlot(benchmark::State& state) {
  const scene::PlotFigure figure = roots_figure();
  const auto format = static_cast<plot::PlotFormat>(state.range(0));
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / (std::string("flapsim-bench-roots.") + plot::extension(format));
  state.SetLabel(plot::extension(format));
  for (auto _ : state) plot::write_plot(figure, path, format, 1280, 720);
  std::filesystem::remove(path);
}
BENCHMARK(BM_WritePlot)
    ->Arg(static_cast<int>(plot::PlotFormat::Png))
    ->Arg(static_cast<int>(plot::PlotFormat::Svg))
    ->Arg(static_cast<int>(plot::PlotFormat::Pdf))
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
