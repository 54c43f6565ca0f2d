// `flapsim run CASE.toml -o DIR`: validates the case fully, then runs it through the solver into DIR:
// forces.csv, snapshots.bin, summary.json, for root-angle motions wing_beat.csv and its plot wing_beat.png
// and, with --vtk, the ParaView files vtk/ (docs/outputs.md). A bad
// case exits 2 and creates no DIR; a numerical failure exits 3 with every step before it kept in DIR.
#include <omp.h>

#include <cstdio>
#include <string>

#include "app/commands.hpp"
#include "app/draw/wing_beat_plot.hpp"
#include "app/progress.hpp"
#include "core/case/case_run.hpp"
#include "core/case/input/wing_model_file.hpp"
#include "core/common/errors.hpp"
#include "core/output/vtk_export.hpp"

namespace flapsim::app {
namespace {

struct RunArgs {
  std::string case_file;
  std::string out_dir;  // default: out/<case name>
  bool quiet = false;
  int threads = 0;      // 0: every core (OpenMP's default)
  int steps = 0;        // 0: the case's
  bool snapshots = true;
  bool vtk = false;     // convert snapshots.bin into vtk/ after the run
  bool vtk_ascii = false;  // ... as ASCII instead of binary (implies vtk)
  bool plot = true;     // wing_beat.png for a root-angle motion
  int fault_step = -1;
  RunBudget budget;     // --max-memory
};

int run(RunArgs args) {
  args.vtk = args.vtk || args.vtk_ascii;
  if (args.vtk && !args.snapshots)
    throw InputError("--vtk: the VTK files are made from snapshots.bin, which --no-snapshots turns off");
  CaseSpec spec = load_case(args.case_file);
  if (args.steps > 0) spec.time.steps = args.steps;
  CaseRun case_run(std::move(spec), args.budget);  // everything validated here, before any output exists
  if (const auto warning = slow_step_warning(case_run.spec(), estimate_run_cost(case_run.spec()), args.budget))
    std::fprintf(stderr, "flapsim: warning: %s\n", warning->c_str());
  if (args.threads > 0) omp_set_num_threads(args.threads);

  const std::string dir = args.out_dir.empty() ? "out/" + case_run.spec().name : args.out_dir;
  StagedOutput out(dir);
  ProgressBar bar(case_run.spec().time.steps, !args.quiet);
  CaseRunOptions options;
  options.snapshots = args.snapshots;
  options.threads = omp_get_max_threads();
  options.on_step = [&bar](int done) { bar.update(done); };
  options.fault_step = args.fault_step;
  RunSummary summary = case_run.run(out, options);
  bar.finish();
  if (args.plot && summary.wing_beat && !summary.rows.empty()) {
    try {
      write_wing_beat_plot(out.file("wing_beat.csv").parent_path(), summary.case_name, case_run.spec().motion.period());
      summary.outputs.insert(summary.outputs.end() - 1, "wing_beat.png");  // before summary.json, the last
      write_summary_json(out.file("summary.json"), summary);
    } catch (const Unavailable& e) {  // the numbers are what matters: say why there is no picture and go on
      std::fprintf(stderr, "flapsim: no wing_beat.png: %s\n", e.what());
    }
  }
  if (args.vtk) {
    const VtkEncoding encoding = args.vtk_ascii ? VtkEncoding::Ascii : VtkEncoding::Binary;
    write_vtk_series(out.file("snapshots.bin"), out, encoding);
    if (!case_run.spec().wing.model.empty())
      write_vtp(structure_mesh(load_wing_model(case_run.spec().wing.model)), out.file("vtk/structure.vtp"), encoding);
  }
  out.commit();

  if (summary.status != "ok") {
    std::fprintf(stderr, "flapsim: numerical error: %s; the %zu steps before it are in %s\n", summary.error.c_str(),
                 summary.rows.size(), dir.c_str());
    return kExitNumericalError;
  }
  if (!args.quiet)
    std::printf("%s: %zu steps in %s -> %s\n", summary.case_name.c_str(), summary.rows.size(),
                format_duration(summary.wall_time_s).c_str(), dir.c_str());
  return kExitOk;
}

}  // namespace

void register_run_command(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("run", "Run a case and write forces.csv, snapshots.bin and summary.json into DIR");
  static RunArgs args;
  cmd->add_option("case", args.case_file, "The case file (CASE.toml)")->required();
  cmd->add_option("-o,--output", args.out_dir, "Output directory (default: out/<case name>)");
  cmd->add_flag("-q,--quiet", args.quiet, "No progress bar, no closing line");
  cmd->add_option("--threads", args.threads, "OpenMP threads (default: every core)")->check(CLI::PositiveNumber);
  cmd->add_option("--steps", args.steps, "Run this many steps instead of the case's")->check(CLI::PositiveNumber);
  cmd->add_flag("!--no-snapshots", args.snapshots, "Do not write snapshots.bin");
  cmd->add_flag("!--no-plot", args.plot, "Do not draw wing_beat.png (root-angle motions)");
  add_max_memory_option(*cmd, args.budget);
  cmd->add_flag("--vtk", args.vtk, "Also write ParaView files into DIR/vtk/ (one binary .vtp per step, run.pvd)");
  cmd->add_flag("--vtk-ascii", args.vtk_ascii, "The same as --vtk with the .vtp files written as ASCII");
  // Testing aid (tests/app): the loads of step N are made NaN, as a blow-up would make them.
  cmd->add_option("--fault-step", args.fault_step)->group("");
  cmd->callback([&action] { action = [] { return run(args); }; });
}

}  // namespace flapsim::app
