// flapsim: flapping, flexible insect wings, simulated and drawn offscreen.
#include <cstdio>
#include <exception>

#include "app/command_line.hpp"
#include "app/commands.hpp"
#include "core/common/errors.hpp"
#include "core/common/stop_request.hpp"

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
  } catch (const flapsim::InputError& e) {
    std::fprintf(stderr, "flapsim: error: %s\n", e.what());
    return kExitInputError;
  } catch (const Unavailable& e) {
    std::fprintf(stderr, "flapsim: unavailable: %s\n", e.what());
    return kExitUnavailable;
  } catch (const flapsim::Interrupted& e) {
    std::fprintf(stderr, "flapsim: %s\n", e.what());
    return 128 + e.signal();  // the shell's convention for a process ended by a signal
  } catch (const flapsim::NumericalError& e) {
    std::fprintf(stderr, "flapsim: numerical error: %s\n", e.what());
    return kExitNumericalError;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "flapsim: error: %s\n", e.what());
    return 1;
  }
}
