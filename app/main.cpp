// flapsim: flapping, flexible insect wings, simulated and drawn offscreen.
#include <cstdio>

#include "app/command_line.hpp"
#include "app/commands.hpp"
#include "app/exit_status.hpp"

int main(int argc, char** argv) {
  using namespace flapsim::app;
  CLI::App app{"flapsim " FLAPSIM_VERSION
               ": unsteady vortex-lattice aerodynamics and finite-element structure of flapping, flexible "
               "insect wings, drawn offscreen.\nWith no command, runs the main job on the built-in Manduca "
               "sexta case.",
               "flapsim"};
  app.formatter(std::make_shared<HelpFormatter>());  // before the commands: they take the parent's
  app.set_version_flag("--version", "flapsim " FLAPSIM_VERSION, "Print the version and exit");
  app.require_subcommand(0, 1);
  Action action;
  register_main_job(app, action);
  register_figure_command(app, action);
  register_figures_command(app, action);
  register_check_command(app, action);
  register_run_command(app, action);
  register_sweep_command(app, action);
  register_modes_command(app, action);
  register_calibrate_command(app, action);
  register_render_command(app, action);
  register_view_command(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return report_parse_error(app, e);
  }
  try {
    return action ? action() : kExitOk;
  } catch (...) {
    const Failure failure = failure_of(std::current_exception());
    std::fprintf(stderr, "%s\n", failure.line.c_str());
    return failure.status;
  }
}
