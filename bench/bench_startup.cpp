// Start-up (docs/performance.md): the program and the Python module spawned as a user starts them, each
// run to its end. `flapsim --version` is the loading alone; `flapsim check` of the peer case adds reading
// and validating the case and building its lattice and solver; `import flapsim` in python3 against the
// interpreter alone and with NumPy (which the module loads only when it makes its first array). Wall time
// per start; the child's CPU time (user + system, from wait4) as the counter child_cpu_ms.
// Run: build/bench/bench_startup --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "bench/child_process.hpp"

namespace {

using flapsim::bench::spawn_and_wait;

void measure(benchmark::State& state, const std::vector<std::string>& argv, const std::vector<std::string>& env = {}) {
  double cpu = 0;
  for (auto _ : state) cpu += spawn_and_wait(argv, env);
  state.counters["child_cpu_ms"] = benchmark::Counter(1e3 * cpu / static_cast<double>(state.iterations()));
}

void BM_FlapsimVersion(benchmark::State& state) { measure(state, {FLAPSIM_BINARY, "--version"}); }
void BM_FlapsimCheck(benchmark::State& state) { measure(state, {FLAPSIM_BINARY, "check", FLAPSIM_PEER_CASE}); }
BENCHMARK(BM_FlapsimVersion)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FlapsimCheck)->Unit(benchmark::kMillisecond)->UseRealTime();

#ifdef FLAPSIM_PYTHON
const std::vector<std::string> kModulePath = {"PYTHONPATH=" FLAPSIM_PYTHON_PATH};
void BM_Python(benchmark::State& state) { measure(state, {FLAPSIM_PYTHON, "-c", "pass"}); }
void BM_PythonImportNumpy(benchmark::State& state) { measure(state, {FLAPSIM_PYTHON, "-c", "import numpy"}); }
void BM_PythonImportFlapsim(benchmark::State& state) {
  measure(state, {FLAPSIM_PYTHON, "-c", "import flapsim"}, kModulePath);
}
BENCHMARK(BM_Python)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PythonImportNumpy)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PythonImportFlapsim)->Unit(benchmark::kMillisecond)->UseRealTime();
#endif

}  // namespace

BENCHMARK_MAIN();
