// The three moth runs of Smith (1996) as shipped (assets/cases/manduca_{forced,free,nowake}.toml: 6 x 12
// panels per wing, a symmetric pair, 40 steps a beat, 3 beats), the whole run with its files but without
// snapshots; and the forced moth's aerodynamics over many beats with the particle wake (issue 13).
// docs/performance.md, "The moth runs".
// Run: build/bench/bench_moth_runs --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>

#include "core/case/case_run.hpp"
#include "core/io/shipped_data.hpp"
#include "core/io/staged_output.hpp"

namespace {

using namespace flapsim;

void run_case(benchmark::State& state, const std::string& name) {
  const int threads = static_cast<int>(state.range(0));
  omp_set_num_threads(threads);
  const auto dir = std::filesystem::temp_directory_path() / ("flapsim-bench-" + std::to_string(std::random_device{}()));
  int iterations = 0;
  for (auto _ : state) {
    CaseRun run(load_case(asset_path("cases/" + name + ".toml")));
    StagedOutput out(dir / name);
    CaseRunOptions options;
    options.snapshots = false;
    const RunSummary summary = run.run(out, options);
    if (summary.status != "ok") state.SkipWithError(summary.error.c_str());
    iterations = summary.wing_beat ? summary.wing_beat->coupling_iterations : 0;
  }
  std::filesystem::remove_all(dir);
  state.counters["threads"] = threads;
  state.counters["last_beat_solves"] = iterations;
}

void BM_MothForced(benchmark::State& state) { run_case(state, "manduca_forced"); }
void BM_MothFree(benchmark::State& state) { run_case(state, "manduca_free"); }
void BM_MothNoWake(benchmark::State& state) { run_case(state, "manduca_nowake"); }

// The forced moth with the wake model switched to particles (default settings), `beats` wing beats on one
// thread, the solver alone (the forced wing's loads need no structure). Counters: the beat-mean lift of
// each of the last 5 beats as the largest relative departure from their mean, and the particles at the end.
void BM_MothForcedParticles(benchmark::State& state) {
  omp_set_num_threads(1);
  CaseSpec spec = load_case(asset_path("cases/manduca_forced.toml"));
  const int beats = static_cast<int>(state.range(0)), per_beat = 40;
  spec.time.steps = beats * per_beat + 1;
  spec.wake.model = WakeModel::particles;
  const AeroConfig config = aero_config(spec, build_case_model(spec));
  for (auto _ : state) {
    AeroSolver solver(config);
    for (int k = 0; k < config.steps; ++k) {
      solver.solve();
      solver.commit();
    }
    std::vector<double> means;
    for (int b = beats - 5; b < beats; ++b) {
      double m = 0;
      for (int k = b * per_beat; k < (b + 1) * per_beat; ++k) m += solver.history()[k].totals.lift / per_beat;
      means.push_back(m);
    }
    double mean = 0, departure = 0;
    for (double m : means) mean += m / means.size();
    for (double m : means) departure = std::max(departure, std::abs(m / mean - 1));
    state.counters["last_5_beats_mean_lift_N"] = mean;
    state.counters["largest_beat_departure"] = departure;
    state.counters["particles"] = solver.particle_summary().particles;
  }
}

BENCHMARK(BM_MothForced)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_MothFree)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_MothNoWake)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_MothForcedParticles)->Arg(20)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
