// The particle wake's tree code (core/aero/particles/tree_sum.hpp) on the rolled-up sheet of the validation
// tests (tests/support/rolled_sheet.hpp): velocity and velocity gradient at every particle, by the tree at
// the default theta and by the direct sum (one leaf), against the particle count; and the kernels'
// throughput: Gaussian blobs and Rankine segments, direct, source-target pairs per second. One thread.
// docs/performance.md, "The particle wake".
// Run: build/bench/bench_particle_tree --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <omp.h>

#include "core/aero/aero_config.hpp"
#include "core/aero/particles/tree_sum.hpp"
#include "tests/support/rolled_sheet.hpp"

namespace {

using namespace flapsim;

// The sheet with n particles (50 stations) and its particles as targets with gradients.
struct Sheet {
  ParticleField field;
  TargetGroups groups;
  explicit Sheet(int n) : field(test::rolled_sheet(50, n / 100)) { groups = group_targets(field.x, field.y, field.z); }
  TreeTargets targets() const { return {field.x, field.y, field.z, &groups, true}; }
};

void sum(benchmark::State& state, bool direct) {
  omp_set_num_threads(1);
  const Sheet sheet(static_cast<int>(state.range(0)));
  const int n = sheet.field.size();
  TreeSumCounts counts;
  for (auto _ : state) {
    const BlobTree tree = build_blob_tree(sheet.field, direct ? n : 16);
    InducedField out;
    out.assign(n, true);
    counts = add_induced(tree, sheet.targets(), {AeroConfig{}.tree_theta, false}, out);
    benchmark::DoNotOptimize(out.ux.data());
  }
  state.counters["particles"] = n;
  state.counters["pairs"] = static_cast<double>(counts.pairs);
  state.counters["cells"] = static_cast<double>(counts.cells);
  state.counters["pairs_per_s"] = benchmark::Counter(static_cast<double>(counts.pairs), benchmark::Counter::kIsIterationInvariantRate);
}

// Tree build and sum, the tree's speed-up being BM_DirectSum's time over this one's at the same n.
void BM_TreeSum(benchmark::State& state) { sum(state, false); }
void BM_DirectSum(benchmark::State& state) { sum(state, true); }

// The blob kernel alone: 2 000 targets, 2 000 sources, velocity (arg 0) or velocity and gradient (arg 1).
void BM_BlobKernel(benchmark::State& state) {
  omp_set_num_threads(1);
  const Sheet sheet(2000);
  const BlobTree tree = build_blob_tree(sheet.field, sheet.field.size());
  TreeTargets targets = sheet.targets();
  targets.gradient = state.range(0) != 0;
  long long pairs = 0;
  for (auto _ : state) {
    InducedField out;
    out.assign(sheet.field.size(), targets.gradient);
    pairs += add_induced(tree, targets, {0.5, false}, out).pairs;
    benchmark::DoNotOptimize(out.ux.data());
  }
  state.counters["pairs_per_s"] = benchmark::Counter(static_cast<double>(pairs), benchmark::Counter::kIsRate);
}

// The segment kernel alone (Rankine-cored, velocity and gradient): 2 000 targets, the sheet's particles
// as 1 000 segments between neighbours.
void BM_SegmentKernel(benchmark::State& state) {
  omp_set_num_threads(1);
  const Sheet sheet(2000);
  SegmentSet segments;
  const ParticleField& f = sheet.field;
  for (int p = 0; p + 1 < f.size(); p += 2) segments.add(f.position(p), f.position(p + 1), 0.01, 0.01);
  const SegmentTree tree = build_segment_tree(segments, segments.size());
  long long pairs = 0;
  for (auto _ : state) {
    InducedField out;
    out.assign(f.size(), true);
    pairs += add_induced(tree, sheet.targets(), {0.5, false}, out).pairs;
    benchmark::DoNotOptimize(out.ux.data());
  }
  state.counters["pairs_per_s"] = benchmark::Counter(static_cast<double>(pairs), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_TreeSum)->Arg(1000)->Arg(2000)->Arg(5000)->Arg(10000)->Arg(20000)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(BM_DirectSum)->Arg(1000)->Arg(2000)->Arg(5000)->Arg(10000)->Arg(20000)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(BM_BlobKernel)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(BM_SegmentKernel)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

}  // namespace

BENCHMARK_MAIN();
