// Stiffness calibration of the shipped moth (docs/structure.md, "Calibrating the moth"; docs/performance.md,
// "Calibration"): one whole fit per set-up, the parametrised stiffness K(p) and the eigenvalue sensitivities
// of 10 modes.
#include <benchmark/benchmark.h>

#include "tests/support/moth_calibrations.hpp"

using namespace flapsim;
using namespace flapsim::test_support;

namespace {

// Argument: the MothCalibration set-up (0 span thirds + plate, 1 venation + plate, 2 venation + membrane + springs).
StiffnessParametrisation parametrisation(benchmark::State& state) {
  const MothCalibrationSetup setup = moth_calibration_setup(static_cast<MothCalibration>(state.range(0)));
  return {setup.wing, setup.options, setup.parameters};
}

void BM_MothCalibration(benchmark::State& state) {
  const StiffnessParametrisation param = parametrisation(state);
  const auto targets = smith_1996_targets();
  CalibrationResult result;
  for (auto _ : state) benchmark::DoNotOptimize(result = calibrate_stiffness(param, targets));
  state.counters["steps"] = static_cast<double>(result.history.size() - 1);
  state.counters["modal_analyses"] = result.modal_analyses;
  state.counters["max_error"] = result.max_relative_error(targets);
}

// K(p) = K_0 + sum p_i dK/dp_i at the start: the assembly one fit step does.
void BM_ParametrisedStiffness(benchmark::State& state) {
  const StiffnessParametrisation param = parametrisation(state);
  for (auto _ : state) benchmark::DoNotOptimize(param.model_at(param.initial()));
  state.counters["parameters"] = param.size();
}

// d(omega^2)/dp of the 10 modes one fit step computes, for every parameter.
void BM_EigenvalueSensitivities(benchmark::State& state) {
  const StiffnessParametrisation param = parametrisation(state);
  const auto modes = modal_analysis(param.model_at(param.initial()), {.modes = 10});
  for (auto _ : state) benchmark::DoNotOptimize(param.eigenvalue_sensitivities(modes));
  state.counters["parameters"] = param.size();
}

}  // namespace

BENCHMARK(BM_MothCalibration)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ParametrisedStiffness)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EigenvalueSensitivities)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
