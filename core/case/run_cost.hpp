// What a case will cost before it runs, from the counts of its CaseSpec alone (nothing is allocated): the
// memory the solver's arrays take at their largest and the time of its steps on one core of the reference
// machine (docs/performance.md, "What check estimates"). CaseRun refuses a case past the memory budget
// before it allocates anything; `flapsim check` prints the estimate, and check and run warn past the time
// budget (docs/case-format.md, Limits).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/case/case_spec.hpp"
#include "core/geometry/planform.hpp"

namespace flapsim {

struct RunCost {
  std::uint64_t memory_bytes = 0;     // the solver's arrays with the wake after the last step
  std::uint64_t influence_bytes = 0;  // of which the influence matrix and its LU factors
  double first_step_s = 0;            // step 0: the influence matrix built and factorized
  double last_step_s = 0;             // the last step, its wake the longest (a free wing: per iteration)
  double total_s = 0;                 // every step (a free wing: one iteration each)
};

// 64-bit arithmetic throughout: no count a case may hold overflows it. The particle wake's count needs the
// wing's size: from `planform` (the case model's) if given, else from [wing] span and chord; a wing
// model's outline is not read here, so without `planform` such a case's estimate leaves the particles out
// (CaseRun's memory check before the model is built: a particle's arrays take about 0.5 KiB).
RunCost estimate_run_cost(const CaseSpec& spec, const Planform* planform = nullptr);

struct RunBudget {
  static constexpr std::uint64_t kDefaultMaxMemory = std::uint64_t{8} << 30;  // 8 GiB
  std::uint64_t max_memory_bytes = kDefaultMaxMemory;  // `--max-memory` of check and run
  double step_warning_s = 10.0;                        // a step estimated longer than this is warned of
};

// Throws InputError "<case>: ... needs about X of memory, more than the budget of Y (--max-memory)".
void require_within_budget(const CaseSpec& spec, const RunCost& cost, const RunBudget& budget);
// The warning for a step estimated to take longer than the budget's, if any.
std::optional<std::string> slow_step_warning(const CaseSpec& spec, const RunCost& cost, const RunBudget& budget);
// An estimate in seconds to two figures: "0.25 s", "83 s", "1234 s".
std::string about_seconds(double seconds);

}  // namespace flapsim
