// The Biot-Savart sheet kernel alone: velocity at every node of a wake-sized sheet induced by the whole
// sheet (the free-wake convection's inner loop), in segment-target evaluations per second.
// Run: build/bench/bench_biot_savart --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <vector>

#include "core/aero/biot_savart.hpp"

namespace {

using namespace flapsim;

// A rolled, wavy sheet of rows x cols rings (the peer case's wake at the end of its run is 155 x 12).
struct Sheet {
  int rows, cols;
  std::vector<double> x, y, z, gamma, span, stream;
  std::vector<Vec3> targets;
  Sheet(int r, int c) : rows(r), cols(c) {
    const int nodes = (r + 1) * (c + 1), padded = nodes + kernel_padding(c);
    x.assign(padded, 0.0);
    y.assign(padded, 0.0);
    z.assign(padded, 0.0);
    for (int i = 0; i <= r; ++i)
      for (int j = 0; j <= c; ++j) {
        const int k = i * (c + 1) + j;
        x[k] = 0.003 * i;
        y[k] = 0.004 * j;
        z[k] = 0.01 * std::sin(0.3 * i + 0.2 * j);
        targets.emplace_back(x[k], y[k], z[k]);
      }
    for (int k = 0; k < r * c; ++k) gamma.push_back(0.01 * std::cos(0.1 * k));
    span.assign(padded, 0.0);
    stream.assign(padded, 0.0);
    sheet_segment_strengths(gamma, r, c, span, stream);
  }
  SheetView view() const { return {rows, cols, x.data(), y.data(), z.data(), span.data(), stream.data(), 3e-4}; }
};

void BM_SheetOnItself(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0)), rows = static_cast<int>(state.range(1));
  omp_set_num_threads(threads);
  const Sheet sheet(rows, 12);
  const SheetView view = sheet.view();
  std::vector<Vec3> u(sheet.targets.size());
  BiotSavart bs;
  bs.reserve(view.nodes(), view.cols);
  for (auto _ : state) {
    std::fill(u.begin(), u.end(), Vec3::Zero());
    bs.add(std::span<const SheetView>(&view, 1), sheet.targets, Images::both, u);
    benchmark::DoNotOptimize(u.data());
  }
  state.counters["evals_per_s"] =
      benchmark::Counter(static_cast<double>(bs.evaluations()), benchmark::Counter::kIsRate);
  state.counters["threads"] = threads;
}

BENCHMARK(BM_SheetOnItself)->Args({1, 160})->Args({2, 160})->Args({1, 40})->Args({2, 40})->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
