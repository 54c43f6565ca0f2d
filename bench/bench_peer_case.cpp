// The peer case (docs/performance.md): a flat rectangular plate, chord 18.4 mm, half span 48.4 mm, mirror
// symmetric with the root chord shared, 6 x 12 panels per half, flapping about the root chord (x axis)
// with phi = 50 deg sin(2 pi 22.2 t) in a 3.36 m/s stream, rho = 1.225, dt = 9.127e-4 s, free wake; and the
// same with the particle wake (issue 13) over 3, 10 and 20 beats.
// Run: build/bench/bench_peer_case --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>

#include "core/aero/aero_solver.hpp"
#include "core/common/units.hpp"

namespace {

using namespace flapsim;

AeroConfig peer_case(int steps, WakeModel wake = WakeModel::free) {
  AeroConfig c;
  const Lattice lattice = make_lattice(Planform::rectangle(0.0484, 0.0184), {6, 12, Spacing::Uniform, Spacing::Uniform});
  auto motion = std::make_shared<RootAngleMotion>(RootAngleMotion::Angles{
      constant_signal(0.0), constant_signal(0.0), sine_signal(50.0 * kRadPerDeg, 22.2, 0.0)});
  c.wings.push_back({"plate", lattice, motion});
  c.symmetric = true;
  c.root_joined = true;
  c.freestream = {3.36, 0.0, 0.0};
  c.density = 1.225;
  c.dt = 9.127e-4;
  c.steps = steps;
  c.wake = wake;
  c.core_radius = default_core_radius(lattice);
  return c;
}

constexpr double kPeriod = 1 / 22.2;

// Mean and rms of the total lift over the last wing beat of a run, N.
void last_beat_lift(const AeroSolver& solver, benchmark::State& state) {
  const auto& h = solver.history();
  const int per_beat = static_cast<int>(std::lround(kPeriod / solver.config().dt));
  double mean = 0, square = 0;
  for (std::size_t k = h.size() - per_beat; k < h.size(); ++k) {
    mean += h[k].totals.lift / per_beat;
    square += h[k].totals.lift * h[k].totals.lift / per_beat;
  }
  state.counters["last_beat_mean_lift_N"] = mean;
  state.counters["last_beat_rms_lift_N"] = std::sqrt(square);
}

// The whole run, set-up included; 149 steps are 3 wing beats.
void BM_PeerCase(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0)), steps = static_cast<int>(state.range(1));
  omp_set_num_threads(threads);
  double lift = 0;
  long long evaluations = 0;
  for (auto _ : state) {
    AeroSolver solver(peer_case(steps));
    for (int k = 0; k < steps; ++k) {
      lift += solver.solve().totals.lift;
      solver.commit();
    }
    evaluations = solver.biot_savart_evaluations();
    if (steps >= 149) last_beat_lift(solver, state);
  }
  benchmark::DoNotOptimize(lift);
  state.counters["threads"] = threads;
  state.counters["steps"] = steps;
  state.counters["biot_savart_evals"] = static_cast<double>(evaluations);
}

// The particle wake, one thread, `beats` wing beats (149 steps are 3), default settings except the removal
// distance in mm (0: the default, one span).
void BM_PeerCaseParticles(benchmark::State& state) {
  omp_set_num_threads(1);
  const int beats = static_cast<int>(state.range(0));
  const int steps = static_cast<int>(std::lround(beats * kPeriod / 9.127e-4)) + 1;
  AeroConfig c = peer_case(steps, WakeModel::particles);
  c.particle_removal_distance = 1e-3 * static_cast<double>(state.range(1));
  ParticleWakeSummary summary;
  for (auto _ : state) {
    AeroSolver solver(c);
    for (int k = 0; k < steps; ++k) {
      solver.solve();
      solver.commit();
    }
    summary = solver.particle_summary();
    last_beat_lift(solver, state);
  }
  state.counters["beats"] = beats;
  state.counters["particles"] = summary.particles;
  state.counters["pairs"] = static_cast<double>(summary.pair_evaluations);
  state.counters["cells"] = static_cast<double>(summary.cell_evaluations);
}

BENCHMARK(BM_PeerCase)->Args({1, 149})->Args({2, 149})->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

// The loads models on one thread, 149 steps: 0 pressure (the default: no suction computed), 1 pressure with
// Polhamus' vortex lift (the suction from the spanwise segments), 2 vortex (Kutta-Joukowski on every segment).
void BM_PeerCaseLoads(benchmark::State& state) {
  const int variant = static_cast<int>(state.range(0));
  omp_set_num_threads(1);
  double thrust = 0;
  long long evaluations = 0;
  for (auto _ : state) {
    AeroConfig c = peer_case(149);
    c.loads = variant == 2 ? LoadsModel::vortex : LoadsModel::pressure;
    if (variant == 1) c.leading_edge = LeadingEdge::polhamus;
    AeroSolver solver(c);
    for (int k = 0; k < c.steps; ++k) {
      thrust -= solver.solve().totals.force_i.x();
      solver.commit();
    }
    evaluations = solver.biot_savart_evaluations();
  }
  benchmark::DoNotOptimize(thrust);
  state.counters["biot_savart_evals"] = static_cast<double>(evaluations);
}
BENCHMARK(BM_PeerCaseLoads)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
// Growth with the number of wing beats on one thread (free wake: O(N^2) in the steps; 50 steps a beat).
BENCHMARK(BM_PeerCase)
    ->Args({1, 50})
    ->Args({1, 100})
    ->Args({1, 200})
    ->Args({1, 300})
    ->Args({1, 400})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

BENCHMARK(BM_PeerCaseParticles)
    ->Args({3, 0})
    ->Args({10, 0})
    ->Args({20, 0})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Iterations(1);
// The removal distance's effect on the loads and the cost, 3 beats (0: the default, 104 mm).
BENCHMARK(BM_PeerCaseParticles)
    ->Args({3, 50})
    ->Args({3, 150})
    ->Args({3, 200})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
