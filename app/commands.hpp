// The subcommands of the `flapsim` program. Each registers itself on the CLI11 app and sets `action`
// to the work it does once the command line has been parsed; the action returns the exit status.
#pragma once

#include <functional>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "core/case/run_cost.hpp"

namespace flapsim::app {

using Action = std::function<int()>;

// Exit statuses shared by every command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitInputError = 2;      // bad case, model, option or output path
inline constexpr int kExitNumericalError = 3;  // NaN, divergence, singular matrix: results so far kept
inline constexpr int kExitUnavailable = 4;     // a capability this build or machine lacks (no GL, ...)

// A capability this build or machine lacks (no renderer, no GL context, no H.264 encoder): main() says
// why in one line and exits with kExitUnavailable.
struct Unavailable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct FiguresRequest;  // app/figure.hpp
// The options `flapsim figure` and `flapsim figures` share (app/cmd_figure.cpp).
void add_figure_options(CLI::App* cmd, FiguresRequest& request);
// `--max-memory SIZE` (8G, 512M, bytes) into budget.max_memory_bytes, for check and run (app/cmd_check.cpp).
void add_max_memory_option(CLI::App& cmd, RunBudget& budget);

void register_main_job(CLI::App& app, Action& action);  // `flapsim` with no subcommand
void register_figure_command(CLI::App& app, Action& action);
void register_figures_command(CLI::App& app, Action& action);  // app/cmd_figures.cpp
void register_check_command(CLI::App& app, Action& action);  // app/cmd_check.cpp
void register_run_command(CLI::App& app, Action& action);    // app/cmd_run.cpp
void register_sweep_command(CLI::App& app, Action& action);  // app/cmd_sweep.cpp
void register_modes_command(CLI::App& app, Action& action);  // app/cmd_modes.cpp
void register_calibrate_command(CLI::App& app, Action& action);  // app/cmd_calibrate.cpp
void register_render_command(CLI::App& app, Action& action);  // app/cmd_render.cpp
void register_view_command(CLI::App& app, Action& action);   // app/cmd_view.cpp

}  // namespace flapsim::app
