#include "core/case/run_cost.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/common/errors.hpp"
#include "core/common/format.hpp"

namespace flapsim {
namespace {

// Rates of one core of the reference machine (docs/performance.md, "What check estimates").
constexpr double kWakeEvaluationsPerSecond = 1.15e9;    // vectorised Biot-Savart kernel, segment-point pairs
constexpr double kInfluenceEvaluationsPerSecond = 5e7;  // the influence matrix's segment-point pairs
constexpr double kLuFlopsPerSecond = 8e9;               // Eigen's PartialPivLU, 2/3 n^3 flops
constexpr double kParticleTreeRate = 1.5e6;             // the particle wake's tree sums, N log2(images N) a second
constexpr std::uint64_t kParticleBytes = 512;           // a particle's arrays: field, rates, the step before, tree

constexpr std::uint64_t kDouble = sizeof(double), kVec3 = 3 * sizeof(double);

// Whether the wing's geometry seen from its own axes changes every step, so the influence matrix is built
// and factorized again (AeroSolver refactorizes when it does): a flapping pair moves against its mirror
// image, a prescribed twist or a free wing deforms the lattice.
bool refactorizes_every_step(const CaseSpec& spec) {
  for (const CaseWing& w : spec.more_wings)  // wings moving against each other
    if (w.motion.periodic() || spec.motion.periodic()) return true;
  if (spec.motion.kind != MotionKind::RootAngles) return false;
  return spec.wing.symmetric || spec.motion.angles.twist || spec.coupling.condition == WingCondition::Free;
}

// The particle wake's particle count at each step, from the wing's size (docs/performance.md, "What check
// estimates"). Every step the wing's oldest lattice row becomes particles: its ns spanwise lines, each
// s / ns long, and its ns + 1 streamwise sides, each about U dt long (the flapping's own speed left out),
// become l / h particles each, at least one; they go once they are the removal distance R behind the wing,
// R / (U dt) - lattice_rows steps after they were made. h and R as the solver's defaults (AeroSolver):
// the median panel's shorter mid-line, about min(mean chord / nc, s / ns), and twice the distance of the
// farthest corner from the root hinge, about 2 hypot(s, root chord).
struct ParticleCount {
  double per_step = 0;          // made a step
  std::uint64_t lifetime = 0;   // steps a particle lives
  std::uint64_t first = 0;      // the step that makes the first

  double at(std::uint64_t k) const {
    return k < first ? 0.0 : per_step * static_cast<double>(std::min(k - first + 1, lifetime));
  }
};

ParticleCount particle_count(const CaseSpec& spec, const Planform* planform) {
  const double s = planform ? planform->span() : spec.wing.semispan();
  const double root_chord = planform ? planform->chord(0.0) : spec.wing.chord;
  const double area = planform ? planform->area()
                               : (spec.wing.planform == PlanformKind::Ellipse ? M_PI / 4 : 1.0) * s * root_chord;
  if (!(s > 0 && root_chord > 0)) return {};  // a wing model's outline, not read yet: see the header
  const WakeSpec& w = spec.wake;
  const double nc = spec.lattice.n_chord, ns = spec.lattice.n_span, step_length = spec.flow.speed * spec.time.dt;
  const double h = w.particle_spacing > 0 ? w.particle_spacing : std::min(area / s / nc, s / ns);
  const double R = w.removal_distance > 0 ? w.removal_distance : 2 * std::hypot(s, root_chord);
  const auto pieces = [h](double length) { return std::max(1.0, std::round(length / h)); };
  ParticleCount c;
  // Every wing taken as the first; a mirror image makes none.
  c.per_step = spec.wing_count() * (ns * pieces(s / ns) + (ns + 1) * pieces(step_length));
  const double steps = static_cast<double>(spec.time.steps);
  c.lifetime = static_cast<std::uint64_t>(std::max(1.0, std::min(R / step_length - w.lattice_rows, steps)));
  c.first = static_cast<std::uint64_t>(w.lattice_rows);
  return c;
}

}  // namespace

RunCost estimate_run_cost(const CaseSpec& spec, const Planform* planform) {
  // Several wings ([[wing]] tables) count as one with their panels, nodes and segments side by side.
  const std::uint64_t wings = spec.wing_count();
  const std::uint64_t nc = spec.lattice.n_chord, ns = wings * spec.lattice.n_span, steps = spec.time.steps;
  const std::uint64_t panels = nc * ns;
  const std::uint64_t corners = (nc + 1) * (ns + wings);
  const std::uint64_t bound_segments = (nc + 1) * ns + nc * (ns + wings);
  const double images = spec.wing.symmetric ? 2.0 : 1.0;  // the mirror image doubles every evaluation
  const bool wake = spec.wake.model != WakeModel::none;
  const bool particles = spec.wake.model == WakeModel::particles;
  const bool free_wake = spec.wake.model == WakeModel::free || particles;
  // Lattice wake rows at their most: the particle wake keeps lattice_rows (and the row shed meanwhile).
  const std::uint64_t lattice_rows = particles ? std::min<std::uint64_t>(spec.wake.lattice_rows, steps) : steps;
  const std::uint64_t wake_rows = wake ? std::min(steps, lattice_rows + (particles ? 1 : 0)) : 0;
  const ParticleCount count = particles ? particle_count(spec, planform) : ParticleCount{};

  RunCost cost;
  // AeroSolver: the influence matrix and its LU factors, the sheet of bound and wake nodes (11 arrays), its
  // ring strengths, the targets and velocities of the largest evaluation, the wing's own arrays, the step
  // history; the run keeps one force and one wing-beat row a step (~ 0.5 KiB together).
  const std::uint64_t sheet_nodes = (nc + wake_rows + 1) * (ns + wings);
  cost.influence_bytes = 2 * panels * panels * kDouble;
  const std::uint64_t targets = std::max({panels, sheet_nodes, bound_segments});
  cost.memory_bytes = cost.influence_bytes + 11 * sheet_nodes * kDouble + (nc + wake_rows) * ns * kDouble +
                      2 * targets * kVec3 + (12 * corners + 8 * panels) * kVec3 + 600 * steps;
  // The snapshot of the last step (wake nodes and strengths), made once a step.
  cost.memory_bytes += sheet_nodes * (kVec3 + kDouble);
  double most_particles = 0;
  for (std::uint64_t k = 0; k < steps; ++k) most_particles = std::max(most_particles, count.at(k));
  cost.memory_bytes += static_cast<std::uint64_t>(most_particles) * kParticleBytes;

  const double n = static_cast<double>(panels);
  const double factorize = (2.0 / 3.0) * n * n * n / kLuFlopsPerSecond +
                           n * static_cast<double>(bound_segments) * images / kInfluenceEvaluationsPerSecond;
  const double bound = static_cast<double>(bound_segments);
  const auto step_time = [&](std::uint64_t k) {  // step k: k shed rows behind the wing (at most lattice_rows)
    const double rows = static_cast<double>(wake ? std::min(k, lattice_rows) : 0);
    const double wake_segments = rows * static_cast<double>(2 * ns + wings);
    const double wake_nodes = wake ? (rows + 1) * static_cast<double>(ns + wings) : 0.0;
    double evaluations = n * wake_segments * images;                              // the wake at the control points
    if (free_wake) evaluations += wake_nodes * (wake_segments + bound) * images;  // the wake convected
    // The tree sums of the particle wake: its particles' velocities and gradients from themselves and their
    // images (and the lattice), and its share at the control points, load points and lattice nodes.
    const double N = count.at(k);
    const double tree = N > 0 ? N * std::log2(std::max(2.0, images * N)) / kParticleTreeRate : 0.0;
    return evaluations / kWakeEvaluationsPerSecond + tree;
  };
  const bool refactorize = refactorizes_every_step(spec);
  cost.first_step_s = factorize + step_time(0);
  cost.last_step_s = step_time(steps - 1) + (refactorize || steps == 1 ? factorize : 0.0);
  for (std::uint64_t k = 0; k < steps; ++k) cost.total_s += step_time(k) + (refactorize || k == 0 ? factorize : 0.0);
  return cost;
}

void require_within_budget(const CaseSpec& spec, const RunCost& cost, const RunBudget& budget) {
  if (cost.memory_bytes <= budget.max_memory_bytes) return;
  throw InputError(spec.file.string(), 0,
                   "[lattice] " + std::to_string(spec.lattice.n_chord) + " x " + std::to_string(spec.lattice.n_span) +
                       " panels and [time] " + std::to_string(spec.time.steps) + " steps need about " +
                       format_bytes(cost.memory_bytes) + " (the influence matrix " + format_bytes(cost.influence_bytes) +
                       "), more than the budget of " + format_bytes(budget.max_memory_bytes) +
                       " (--max-memory); use fewer panels or steps");
}

std::optional<std::string> slow_step_warning(const CaseSpec& spec, const RunCost& cost, const RunBudget& budget) {
  const double slowest = std::max(cost.first_step_s, cost.last_step_s);
  if (slowest <= budget.step_warning_s) return std::nullopt;
  return spec.file.string() + ": a step may take about " + about_seconds(slowest) + " on one core (" +
         std::to_string(spec.lattice.n_chord * spec.lattice.n_span) + " panels a wing, " +
         std::to_string(spec.time.steps) + " steps); the whole run about " + about_seconds(cost.total_s);
}

std::string about_seconds(double seconds) {
  char buf[32];
  if (seconds < 0.01) return "0.01 s or less";
  std::snprintf(buf, sizeof buf, seconds < 100 ? "%.2g s" : "%.0f s", seconds);
  return buf;
}

}  // namespace flapsim
