// What a case costs before it runs (core/case/run_cost.hpp): the memory estimate's closed-form terms, the
// budget refusing a case before anything is allocated, the time warning for the 100 x 100 panels of
// issue 16, the particle wake's cost against its measured one, and the sizes --max-memory takes.
#include <gtest/gtest.h>

#include "core/case/case_run.hpp"
#include "core/case/run_cost.hpp"
#include "core/io/staged_output.hpp"
#include "core/common/format.hpp"
#include "test_case_files.hpp"

namespace flapsim {
namespace {

// assets/cases/fixed_rectangle.toml's wing with n x n panels and `steps` steps.
CaseSpec square_lattice(int n, int steps) {
  return parse_case(R"(
[flow]
speed = 10.0
alpha_deg = 5.0
[wing]
span = 8.0
chord = 1.0
symmetric = true
[lattice]
chordwise = )" + std::to_string(n) + "\nspanwise = " + std::to_string(n) + R"(
[motion]
kind = "fixed"
[wake]
model = "prescribed"
[time]
dt = 0.025
steps = )" + std::to_string(steps) + "\n",
                    "/cases/square.toml");
}

TEST(RunCost, TheInfluenceMatrixIsTwoDenseSquaresOfThePanels) {
  const RunCost cost = estimate_run_cost(square_lattice(100, 60));
  EXPECT_EQ(cost.influence_bytes, 2u * 10'000u * 10'000u * sizeof(double));  // matrix and LU factors
  EXPECT_GT(cost.memory_bytes, cost.influence_bytes);
  EXPECT_LT(cost.memory_bytes, cost.influence_bytes + (std::uint64_t{64} << 20));  // the rest is small here
  // Twice the panels each way: 16 times the matrix.
  EXPECT_EQ(estimate_run_cost(square_lattice(200, 60)).influence_bytes, 16 * cost.influence_bytes);
}

TEST(RunCost, HundredByHundredPanelsAreWarnedOf) {
  const CaseSpec spec = square_lattice(100, 60);
  const RunCost cost = estimate_run_cost(spec);
  // Step 0 factorizes 10 000 unknowns: 2/3 10^12 flops.
  EXPECT_GT(cost.first_step_s, 60.0);
  const auto warning = slow_step_warning(spec, cost, RunBudget{});
  ASSERT_TRUE(warning);
  EXPECT_EQ(warning->rfind("/cases/square.toml: a step may take about ", 0), 0u) << *warning;
  EXPECT_FALSE(slow_step_warning(square_lattice(8, 60), estimate_run_cost(square_lattice(8, 60)), RunBudget{}));
}

TEST(RunCost, ACasePastTheBudgetIsRefusedBeforeAnythingIsAllocated) {
  // 1000 x 1000 panels: a 16 TB influence matrix. Refused at once, not a std::bad_alloc.
  const std::string m = testing::input_error([] { CaseRun run(square_lattice(1000, 10)); });
  EXPECT_EQ(m, "/cases/square.toml: [lattice] 1000 x 1000 panels and [time] 10 steps need about 14.6 TiB (the "
               "influence matrix 14.6 TiB), more than the budget of 8 GiB (--max-memory); use fewer panels or steps");
  RunBudget small;
  small.max_memory_bytes = 1 << 20;
  EXPECT_NE(testing::input_error([&] { CaseRun run(square_lattice(100, 10), small); }).find("more than the budget of 1 MiB"),
            std::string::npos);
  EXPECT_NO_THROW(CaseRun(square_lattice(4, 10), small));
}

TEST(RunCost, TheLongMothRunWithParticlesIsEstimatedWithinAFactorOfThree) {
  // assets/cases/manduca_long.toml: the forced moth, 20 beats (801 steps), the particle wake. Its solver
  // took 11.2 s on one core (docs/performance.md, "Forced moth with particles", BM_MothForcedParticles);
  // the estimate is an order of magnitude, within a factor of 3 of it. The same case with a free lattice
  // wake grows as steps^3: its estimate is far above.
  constexpr double kMeasuredSeconds = 11.2;
  const CaseSpec spec = load_case(asset_path("cases/manduca_long.toml"));
  const CaseModel model = build_case_model(spec);
  const RunCost cost = estimate_run_cost(spec, &model.planform);
  EXPECT_GT(cost.total_s, kMeasuredSeconds / 3);
  EXPECT_LT(cost.total_s, kMeasuredSeconds * 3);
  CaseSpec free_wake = spec;
  free_wake.wake.model = WakeModel::free;
  EXPECT_GT(estimate_run_cost(free_wake, &model.planform).total_s, 5 * cost.total_s);
  // Without the planform (CaseRun's memory check, before the model is read) a wing model's particles are
  // left out: the lattice part alone.
  EXPECT_LT(estimate_run_cost(spec).total_s, cost.total_s);
}

TEST(RunCost, ByteSizes) {
  EXPECT_EQ(parse_byte_size("8G"), std::uint64_t{8} << 30);
  EXPECT_EQ(parse_byte_size("512m"), std::uint64_t{512} << 20);
  EXPECT_EQ(parse_byte_size("1000000"), 1000000u);
  EXPECT_EQ(parse_byte_size("4T"), std::uint64_t{4} << 40);
  for (const char* bad : {"", "G", "8GB", "1e9", "-1", "8 G", "99999999999999999999", "5000000T"})
    EXPECT_FALSE(parse_byte_size(bad)) << bad;
  EXPECT_EQ(format_bytes(100), "100 bytes");
  EXPECT_EQ(format_bytes(std::uint64_t{3} << 29), "1.5 GiB");
}

}  // namespace
}  // namespace flapsim
