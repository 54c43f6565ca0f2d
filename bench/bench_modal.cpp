// Finite-element wing: assembly, static factor and solve, modal analysis; the shipped moth (156 dof) and
// the moth refined to ~20 000 dof with plate skin (docs/performance.md, "Structure").
#include <benchmark/benchmark.h>

#include <map>

#include "core/case/input/wing_model_file.hpp"
#include "core/io/shipped_data.hpp"
#include "core/structure/fe_model.hpp"
#include "core/structure/mesh_refinement.hpp"
#include "core/structure/modal_analysis.hpp"
#include "core/structure/static_solver.hpp"

using namespace flapsim;

namespace {

const WingModel& moth() {
  static const WingModel model = load_wing_model(asset_path("moth/model.toml"));
  return model;
}

// Model variants by benchmark argument: 0 the paper's (membrane skin, w theta_x theta_y); 1 the moth
// refined 12 x with plate skin on the paper's dofs (19 890 dof); 2 refined 9 x, plate skin, full dofs.
struct Variant {
  int refinement;
  SkinModel skin;
  DofSet dofs;
};
constexpr Variant kVariants[] = {{1, SkinModel::Membrane, DofSet::Paper},
                                 {12, SkinModel::Plate, DofSet::Paper},
                                 {9, SkinModel::Plate, DofSet::Full}};

const WingModel& wing(int variant) {
  static std::map<int, WingModel> cache;
  auto it = cache.find(variant);
  if (it == cache.end()) it = cache.emplace(variant, refine_wing_model(moth(), kVariants[variant].refinement)).first;
  return it->second;
}

StructureOptions options(int variant) {
  StructureOptions o;
  o.skin = kVariants[variant].skin;
  o.dofs = kVariants[variant].dofs;
  return o;
}

const FeModel& fe(int variant) {
  static std::map<int, FeModel> cache;
  auto it = cache.find(variant);
  if (it == cache.end()) it = cache.emplace(variant, assemble_fe_model(wing(variant), options(variant))).first;
  return it->second;
}

void BM_Assemble(benchmark::State& state) {
  const int v = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(assemble_fe_model(wing(v), options(v)));
  state.counters["dof"] = fe(v).dofs.size();
}

void BM_StaticFactorize(benchmark::State& state) {
  const FeModel& model = fe(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(StaticSolver(model));
  state.counters["dof"] = model.dofs.size();
}

// One q = K^-1 f with the kept factor: the aeroelastic loop's repeated solve.
void BM_StaticSolve(benchmark::State& state) {
  const FeModel& model = fe(static_cast<int>(state.range(0)));
  const StaticSolver solver(model);
  const Eigen::VectorXd load = Eigen::VectorXd::Constant(model.dofs.size(), 1e-6);
  for (auto _ : state) benchmark::DoNotOptimize(solver.solve(load));
  state.counters["dof"] = model.dofs.size();
}

// Modal analysis of an assembled model: args (variant, modes).
void BM_Modal(benchmark::State& state) {
  const FeModel& model = fe(static_cast<int>(state.range(0)));
  const int modes = static_cast<int>(state.range(1));
  for (auto _ : state) benchmark::DoNotOptimize(modal_analysis(model, {.modes = modes}));
  state.counters["dof"] = model.dofs.size();
}

}  // namespace

BENCHMARK(BM_Assemble)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StaticFactorize)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StaticSolve)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Modal)->ArgsProduct({{0, 1, 2}, {4, 10}})->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
