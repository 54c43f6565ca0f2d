// Start-up (docs/performance.md): the program and the Python module spawned as a user starts them, each
// run to its end. `flapsim --version` is the loading alone; `flapsim check` of the peer case adds reading
// and validating the case and building its lattice and solver; `import flapsim` in python3 against the
// interpreter alone and with NumPy (which the module loads only when it makes its first array). Wall time
// per start; the child's CPU time (user + system, from wait4) as the counter child_cpu_ms.
// Run: build/bench/bench_startup --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace {

// Runs argv (stdout and stderr to /dev/null, `env` added to this process's environment) to its end; returns
// its CPU time, s. Throws if it cannot start or does not exit 0.
double spawn_and_wait(const std::vector<std::string>& argv, const std::vector<std::string>& env = {}) {
  std::vector<char*> args, envp;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  for (char** e = environ; *e; ++e) envp.push_back(*e);
  for (const auto& e : env) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&files, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int failed = posix_spawn(&pid, args[0], &files, nullptr, args.data(), envp.data());
  posix_spawn_file_actions_destroy(&files);
  if (failed) throw std::runtime_error("cannot start " + argv[0]);
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error(argv[0] + " failed");
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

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
