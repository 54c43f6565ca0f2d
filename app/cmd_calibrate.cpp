// `flapsim calibrate MODEL_OR_CASE --target F1,F2,... [--labels L1,L2,...] [--parameters P1,P2,...] [-o DIR]`:
// fits the model's stiffness zones and root springs to target natural frequencies (core/case/calibrate_job.hpp;
// docs/structure.md, "Calibration"), a line per accepted step, and writes the calibrated model and the fit's
// tables into DIR. Exit 0 when the fit converged, 3 when it did not (its best point written), 2 for bad input
// (nothing written).
#include <cmath>
#include <cstdio>
#include <string>

#include "app/command_line.hpp"
#include "app/commands.hpp"
#include "app/option_values.hpp"
#include "app/output_dir.hpp"
#include "core/case/modes_job.hpp"
#include "core/case/calibrate_job.hpp"
#include "core/common/errors.hpp"
#include "core/common/stop_request.hpp"
#include "core/structure/calibration_output.hpp"

namespace flapsim::app {
namespace {

struct CalibrateArgs {
  std::string input, targets, labels, parameters, skin, dofs;
  std::filesystem::path out_dir;  // default: out/<name of the input>_calibrated
  std::string factor_bounds = "10,3000", spring_bounds = "1e-5,1";
  int max_iterations = CalibrationSettings{}.max_iterations;
  bool quiet = false;
};

int calibrate(const CalibrateArgs& args) {
  CalibrateJob job;
  job.input = args.input;
  ModesJob named;  // the name `flapsim modes` gives the input
  named.input = args.input;
  job.output_dir = output_dir(args.out_dir, modes_job_name(named) + "_calibrated", args.input);
  job.targets_hz = positive_numbers(args.targets, "--target");
  if (!args.labels.empty()) job.labels = comma_items(args.labels);
  if (!args.parameters.empty()) job.parameters = comma_items(args.parameters);
  job.skin = optional_choice(args.skin, kSkinModelNames, "--skin");
  job.dofs = optional_choice(args.dofs, kDofSetNames, "--dofs");
  std::tie(job.bounds.factor_lower, job.bounds.factor_upper) = number_pair(args.factor_bounds, "--factor-bounds");
  std::tie(job.bounds.spring_lower, job.bounds.spring_upper) = number_pair(args.spring_bounds, "--spring-bounds");
  job.settings.max_iterations = args.max_iterations;
  const StopRequest stop;
  const std::vector<FrequencyTarget> targets = frequency_targets(job.targets_hz, job.labels);
  int steps = 0;
  job.settings.on_step = [&](const CalibrationIterate& step) {
    stop.throw_if_requested();
    if (args.quiet) return;
    std::printf("step %d: cost %.3e, largest error %.2f %%, damping %.1e%s\n", ++steps, step.cost,
                100.0 * step.max_relative_error(targets), step.damping,
                step.rejected_steps ? (" (" + std::to_string(step.rejected_steps) + " trial steps rejected)").c_str() : "");
    std::fflush(stdout);
  };

  const CalibrateOutcome outcome = run_calibrate_job(job);
  const CalibrationResult& fit = outcome.fit;
  if (!args.quiet)
    std::printf("%s after %zu steps (%d modal analyses): %s\n%s", calibration_status_name(fit.status),
                fit.history.size() - 1, fit.modal_analyses, fit.message.c_str(),
                calibration_table(outcome.parameters, outcome.targets, fit).c_str());
  std::printf("wrote the calibrated model %s/model.toml, modes.csv, targets.csv, parameters.csv, mac.csv, history.csv\n",
              job.output_dir.c_str());
  if (fit.status != CalibrationStatus::Converged) {
    std::fprintf(stderr, "flapsim: numerical error: the fit did not converge (%s: %s); its best point is in %s\n",
                 calibration_status_name(fit.status), fit.message.c_str(), job.output_dir.c_str());
    return kExitNumericalError;
  }
  return kExitOk;
}

}  // namespace

void register_calibrate_command(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand(
      "calibrate", "Fit the stiffness zones and root springs of a wing model to target natural frequencies; "
                   "the calibrated model and the fit's tables into DIR");
  static CalibrateArgs args;
  cmd->add_option("input", args.input, "A model.toml, a case file (its [structure] section), or 'moth'")
      ->required()
      ->type_name("MODEL|CASE");
  cmd->add_option("--target", args.targets, "Target frequencies in Hz, lowest mode first")
      ->required()
      ->type_name("F1,F2,...");
  cmd->add_option("--labels", args.labels,
                  "The mode each target follows, by the uncalibrated model's labels: \"1st bending,1st torsion\" "
                  "(an empty item: the lowest mode left)")
      ->type_name("L1,L2,...");
  cmd->add_option("--parameters", args.parameters,
                  "What is fitted: ZONE (all its terms), ZONE.beam_bending|beam_torsion|plate_bending, root_springs; "
                  "items joined by + share one value (default: every zone, and root_springs if the model has springs)")
      ->type_name("P1,P2,...");
  add_output_option(cmd, args.out_dir, "out/<model directory>_calibrated, out/<case name>_calibrated or out/moth_calibrated");
  cmd->add_option("--skin", args.skin, "membrane or plate (default: the case's, else the model's)")->type_name("SKIN");
  cmd->add_option("--dofs", args.dofs, "paper or full (default: the case's, else paper)")->type_name("DOFS");
  cmd->add_option("--factor-bounds", args.factor_bounds, "LOWER,UPPER of every fitted factor")
      ->capture_default_str()
      ->type_name("LOWER,UPPER");
  cmd->add_option("--spring-bounds", args.spring_bounds, "LOWER,UPPER of the root springs, N m/rad")
      ->capture_default_str()
      ->type_name("LOWER,UPPER");
  cmd->add_option("--max-iterations", args.max_iterations, "Accepted steps at most")
      ->check(integer_in(1, 10000))
      ->capture_default_str()
      ->type_name("N");
  add_quiet_flag(cmd, args.quiet);
  cmd->callback([&action] { action = [] { return calibrate(args); }; });
}

}  // namespace flapsim::app
