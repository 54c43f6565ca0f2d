// Sweep throughput (docs/performance.md, issue 17): `flapsim sweep` of 8 peer cases (the shipped flapping
// plate at 8 speeds, 100 steps each: about a second of one core a case) from an empty directory, in one
// process with --jobs 1 and 2 and, with MPI, under `mpirun -n 2` and `-n 3` (rank 0 hands out, the others
// run: 1 and 2 cases at once). Wall time per sweep, start-up of the processes included; the counter
// cases_per_min.
// Run: build/bench/bench_sweep --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "bench/child_process.hpp"

namespace {

namespace fs = std::filesystem;
constexpr int kCases = 8;

// The sweep file in a scratch directory, removed at exit; the sweep's output goes beside it.
class ScratchSweep {
 public:
  ScratchSweep() : dir_(fs::temp_directory_path() / ("flapsim-bench-sweep-" + std::to_string(::getpid()))) {
    fs::create_directories(dir_);
    std::ofstream(file()) << "case = \"" FLAPSIM_PEER_CASE "\"\nmode = \"zip\"\n[vary]\n"
                             "flow.speed = [2.5, 3.0, 3.36, 3.5, 4.0, 4.5, 5.0, 5.5]\n"
                             "time.steps = [100, 100, 100, 100, 100, 100, 100, 100]\n";
  }
  ~ScratchSweep() { fs::remove_all(dir_); }
  fs::path file() const { return dir_ / "sweep.toml"; }
  fs::path out() const { return dir_ / "out"; }

 private:
  fs::path dir_;
};
const ScratchSweep kSweep;

// `launcher` (nothing, or mpirun -n N) starting the sweep with `options`, into a directory made empty before
// each run; the time is the wall time of the run alone.
void measure(benchmark::State& state, std::vector<std::string> argv, const std::vector<std::string>& options,
             const std::vector<std::string>& env = {}) {
  argv.insert(argv.end(), {FLAPSIM_BINARY, "sweep", kSweep.file().string(), "-q", "-o", kSweep.out().string()});
  argv.insert(argv.end(), options.begin(), options.end());
  double seconds = 0;
  for (auto _ : state) {
    fs::remove_all(kSweep.out());
    const auto start = std::chrono::steady_clock::now();
    flapsim::bench::spawn_and_wait(argv, env);
    const double run = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    state.SetIterationTime(run);
    seconds += run;
  }
  state.counters["cases_per_min"] = benchmark::Counter(60.0 * kCases * static_cast<double>(state.iterations()) / seconds);
}

void BM_SweepJobs(benchmark::State& state) {
  measure(state, {}, {"--jobs", std::to_string(state.range(0))});
}
BENCHMARK(BM_SweepJobs)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseManualTime()->Iterations(1);

#ifdef FLAPSIM_MPIEXEC
// As root OpenMPI starts ranks only when told it may.
const std::vector<std::string> kMpiEnv = {"OMPI_ALLOW_RUN_AS_ROOT=1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"};
void BM_SweepRanks(benchmark::State& state) {
  measure(state, {FLAPSIM_MPIEXEC, "-q", "--oversubscribe", "-n", std::to_string(state.range(0))}, {}, kMpiEnv);
}
BENCHMARK(BM_SweepRanks)->Arg(2)->Arg(3)->Unit(benchmark::kSecond)->UseManualTime()->Iterations(1);
#endif

}  // namespace

BENCHMARK_MAIN();
