// `flapsim check CASE.toml`: reads and validates a case, builds its geometry and motion, and prints what
// it describes, where `flapsim run` would write it and what it will cost (core/case/run_cost.hpp), without
// running it; then, on stderr, the warnings the run would start with (core/case/case_warnings.hpp, a slow
// step). A bad case, or one past the memory budget (--max-memory), prints its one-line error and exits 2.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "app/commands.hpp"
#include "app/output_dir.hpp"
#include "core/case/case_run.hpp"
#include "core/case/case_warnings.hpp"
#include "core/case/input/wing_model_file.hpp"
#include "core/common/format.hpp"
#include "core/common/units.hpp"

namespace flapsim::app {
namespace {

std::string g(double v) { return format_number(v); }

const char* wake_name(WakeModel w) {
  switch (w) {
    case WakeModel::none: return "none (bound circulation only)";
    case WakeModel::prescribed: return "prescribed (shed rows convect with the freestream)";
    case WakeModel::free: return "free (shed rows move with the local velocity)";
    case WakeModel::particles: return "particles (older shed rows become vortex particles)";
  }
  return "?";
}

std::string motion_text(const MotionSpec& m) {
  const std::string kind = name_of(kMotionKindNames, m.kind);
  switch (m.kind) {
    case MotionKind::Fixed: return kind;
    case MotionKind::Heave:
      return kind + ", " + g(m.frequency_hz) + " Hz, amplitude " + g(m.amplitude) + " m, phase " +
             g(m.phase * kDegPerRad) + " deg";
    case MotionKind::Pitch:
      return kind + ", " + g(m.frequency_hz) + " Hz, amplitude " + g(m.amplitude * kDegPerRad) + " deg about " +
             g(m.pivot_chord) + " of the root chord, phase " + g(m.phase * kDegPerRad) + " deg";
    case MotionKind::RootAngles:
      return kind + ", " + g(m.frequency_hz) + " Hz, " +
             (m.source.empty() ? std::string("inline Fourier series") : "from " + m.source.string()) +
             (m.angles.twist ? (m.twist_eta.empty() ? ", linear twist" : ", tabulated twist") : "") +
             (m.phase != 0 ? ", phase " + g(m.phase * kDegPerRad) + " deg" : "");
  }
  return "?";
}

std::string shape_text(const WingSpec& w) {
  return w.sections ? std::to_string(w.sections->sections().size()) + " sections"
                    : std::string(name_of(kPlanformNames, w.planform));
}

// One of several wings: "hind at (0.1, 0, 0) m, left, rectangle, heave, 1 Hz, ...".
std::string wing_text(const WingSpec& w, const MotionSpec& m) {
  return w.name + " at (" + g(w.root.x()) + ", " + g(w.root.y()) + ", " + g(w.root.z()) + ") m, " +
         (w.left ? "left, " : "") + shape_text(w) + ", " + motion_text(m);
}

// "forewing 52 panels, hindwing 20 panels".
std::string parts_text(const WingParts& parts) {
  std::string text;
  for (std::size_t k = 0; k < parts.names.size(); ++k) {
    const auto n = std::count(parts.of_panel.begin(), parts.of_panel.end(), static_cast<int>(k));
    text += (k ? ", " : "") + parts.names[k] + " " + std::to_string(n) + " panels";
  }
  return text;
}

int check(const std::string& case_file, const RunBudget& budget) {
  const CaseRun run(load_case(case_file), budget);  // validates what `run` would, the solver's settings too
  const CaseSpec& spec = run.spec();
  const CaseModel& model = run.model();
  const auto& w = spec.wing;
  const auto& t = spec.time;
  std::printf("case      %s (%s)\n", spec.name.c_str(), spec.file.string().c_str());
  const std::string dir = safe_file_name(spec.name);
  std::printf("output    %s\n", dir.empty() ? "none but -o DIR: the case's name makes no directory name"
                                             : ("out/" + dir + " (unless -o DIR)").c_str());
  const std::string shape = shape_text(w);
  std::printf("planform  %s, %s, span %s m per wing, root chord %s m, area %s m^2 (all wings)%s\n", shape.c_str(),
              w.symmetric ? "symmetric pair" : "one wing", g(model.planform.span()).c_str(),
              g(model.planform.chord(0.0)).c_str(), g(model.reference_area()).c_str(),
              w.camber.flat() ? "" : ", cambered");
  std::printf("lattice   %d x %d panels per wing (%s x %s), %d in all\n", spec.lattice.n_chord, spec.lattice.n_span,
              name_of(kSpacingNames, spec.lattice.chordwise), name_of(kSpacingNames, spec.lattice.spanwise),
              model.lattice.panels() * model.wings * spec.wing_count());
  for (const AeroWing& a : run.solver().config().wings)
    if (!a.parts.empty()) std::printf("parts     %s: %s\n", a.name.c_str(), parts_text(a.parts).c_str());
  std::printf("flow      U %s m/s, rho %s kg/m^3, alpha %s deg, beta %s deg\n", g(spec.flow.speed).c_str(),
              g(spec.flow.density).c_str(), g(spec.flow.alpha * kDegPerRad).c_str(),
              g(spec.flow.beta * kDegPerRad).c_str());
  if (spec.flow.speed == 0)
    std::printf("hover     reference speed %s m/s\n", g(run.solver().reference_speed()).c_str());
  std::printf("loads     %s, leading edge %s\n", loads_model_name(run.solver().config().loads),
              leading_edge_name(*run.solver().config().leading_edge));
  std::printf("motion    %s\n", motion_text(spec.motion).c_str());
  if (!spec.more_wings.empty()) {
    std::printf("wing      %s\n", wing_text(spec.wing, spec.motion).c_str());
    for (const CaseWing& other : spec.more_wings) std::printf("wing      %s\n", wing_text(other.wing, other.motion).c_str());
  }
  std::printf("wake      %s\n", wake_name(spec.wake.model));
  if (spec.wake.model != WakeModel::none) {
    const AeroConfig& c = run.solver().config();
    std::printf("cores     %s mm bound rings and shed row, %s mm older wake\n", g(1e3 * c.core_radius).c_str(),
                g(1e3 * c.wake_core_radius).c_str());
  }
  const double t_last = t.dt * (t.steps - 1);  // step 0 solves at t = 0
  std::printf("time      dt %s s, %d steps, the last at t = %s s", g(t.dt).c_str(), t.steps, g(t_last).c_str());
  if (spec.motion.periodic()) std::printf(" (%s cycles)", g(t_last / spec.motion.period()).c_str());
  std::printf("\n");
  const RunCost cost = estimate_run_cost(spec, &model.planform);
  std::printf("cost      about %s of memory (budget %s); on one core about %s for step 0, %s for the last, %s in all%s\n",
              format_bytes(cost.memory_bytes).c_str(), format_bytes(budget.max_memory_bytes).c_str(),
              about_seconds(cost.first_step_s).c_str(), about_seconds(cost.last_step_s).c_str(),
              about_seconds(cost.total_s).c_str(),
              spec.coupling.condition == WingCondition::Free ? " (a free wing: per iteration)" : "");
  if (const auto& st = spec.structure)
    std::printf("structure %s, %s dofs, %s skin, %d modes\n", st->model_or_moth().string().c_str(),
                name_of(kDofSetNames, st->dofs), name_of(kSkinModelNames, st->skin_for(load_wing_model(st->model_or_moth()))),
                st->modes);
  if (spec.structure) {
    const CouplingOptions& c = spec.coupling;
    if (c.condition == WingCondition::Forced)
      std::printf("coupling  forced wing (the root angles and twist prescribed; the structure gives the inertial force)\n");
    else
      std::printf("coupling  free wing, %s structure, %s spline, tolerance %s, at most %d iterations, %s\n",
                  c.response == StructuralResponse::Dynamic ? "dynamic" : "quasi-static",
                  c.spline.kind == SplineKind::FiniteSurface ? "finite surface" : "infinite plate", g(c.tolerance).c_str(),
                  c.max_iterations, c.stop_on_nonconvergence ? "stop if a step does not converge" : "continue past a step that does not converge");
  }
  if (const auto warning = slow_step_warning(spec, cost, budget)) std::fprintf(stderr, "flapsim: warning: %s\n", warning->c_str());
  for (const std::string& warning : case_warnings(spec)) std::fprintf(stderr, "flapsim: warning: %s\n", warning.c_str());
  return kExitOk;
}

}  // namespace

void add_max_memory_option(CLI::App& cmd, RunBudget& budget) {
  cmd.add_option_function<std::string>(
         "--max-memory",
         [&budget](const std::string& text) {
           const auto bytes = parse_byte_size(text);
           if (!bytes) throw CLI::ValidationError("--max-memory", "expected a size such as 8G, 512M or 1000000, got '" + text + "'");
           budget.max_memory_bytes = *bytes;
         },
         "Refuse a case estimated to need more memory than this (default 8G)")
      ->type_name("SIZE");
}

void register_check_command(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("check", "Validate a case file and print what it describes, without running it");
  static std::string case_file;
  static RunBudget budget;
  cmd->add_option("case", case_file, "The case file (CASE.toml)")->required()->type_name("CASE");
  add_max_memory_option(*cmd, budget);
  cmd->callback([&action] { action = [] { return check(case_file, budget); }; });
}

}  // namespace flapsim::app
