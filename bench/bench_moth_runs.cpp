// The three moth runs of Smith (1996) as shipped (assets/cases/manduca_{forced,free,nowake}.toml: 6 x 12
// panels per wing, a symmetric pair, 40 steps a beat, 3 beats), the whole run with its files but without
// snapshots. docs/performance.md, "The moth runs".
// Run: build/bench/bench_moth_runs --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <omp.h>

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

BENCHMARK(BM_MothForced)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_MothFree)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_MothNoWake)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
