#include "core/case/calibrate_job.hpp"

#include "core/case/input/wing_model_file.hpp"
#include "core/case/modes_job.hpp"
#include "core/common/errors.hpp"
#include "core/common/format.hpp"
#include "core/io/staged_output.hpp"
#include "core/output/wing_model_files.hpp"
#include "core/structure/calibration_output.hpp"
#include "core/structure/modal_output.hpp"

namespace flapsim {
namespace {

void check_bounds(double lower, double upper, const std::string& option) {
  if (!(lower > 0.0) || !(lower <= upper))
    throw InputError(option + ": expected LOWER,UPPER with 0 < LOWER <= UPPER, got " + format_number(lower) + "," +
                     format_number(upper));
}

std::string targets_text(const std::vector<FrequencyTarget>& targets) {
  std::vector<std::string> hz;
  for (const auto& t : targets) hz.push_back(format_number(t.frequency_hz));
  return name_list(hz) + " Hz";
}

}  // namespace

std::vector<FrequencyTarget> frequency_targets(const std::vector<double>& targets_hz,
                                               const std::vector<std::string>& labels) {
  if (labels.size() > targets_hz.size())
    throw InputError("--labels: " + std::to_string(labels.size()) + " labels for " + std::to_string(targets_hz.size()) +
                     " targets (one per target at most)");
  std::vector<FrequencyTarget> targets;
  for (std::size_t k = 0; k < targets_hz.size(); ++k) {
    FrequencyTarget t{targets_hz[k], std::nullopt, 1};
    if (k < labels.size() && !labels[k].empty()) {
      const auto label = parse_mode_label(labels[k]);
      if (!label)
        throw InputError("--labels: '" + labels[k] + "' names no mode (expected e.g. \"1st bending\", \"2nd torsion\", " +
                         "\"1st in-plane\", or nothing for a target without a label)");
      t.kind = label->kind;
      t.order = label->order;
    }
    targets.push_back(t);
  }
  return targets;
}

CalibrateOutcome run_calibrate_job(const CalibrateJob& job) {
  ModesJob input;
  input.input = job.input;
  input.skin = job.skin;
  input.dofs = job.dofs;
  const StructureOptions options = modes_job_options(input);
  const WingModel wing = load_wing_model(options.model);
  check_bounds(job.bounds.factor_lower, job.bounds.factor_upper, "--factor-bounds");
  check_bounds(job.bounds.spring_lower, job.bounds.spring_upper, "--spring-bounds");

  CalibrateOutcome outcome;
  outcome.targets = frequency_targets(job.targets_hz, job.labels);
  const std::vector<std::string> names = job.parameters.empty() ? default_parameter_names(wing) : job.parameters;
  if (names.empty())
    throw InputError("--parameters: " + model_label(wing) +
                     " has no stiffness zones and no root springs to fit (docs/wing-model-format.md)");
  const SkinModel skin = options.skin_for(wing);
  outcome.parameters = parameters_named(wing, skin, names, job.bounds, "--parameters");
  const StiffnessParametrisation parametrisation(wing, options, outcome.parameters);

  StagedOutput out(job.output_dir);
  outcome.fit = calibrate_stiffness(parametrisation, outcome.targets, job.settings);
  outcome.calibrated = parametrisation.wing_at(outcome.fit.parameters);
  outcome.calibrated.skin = skin;
  outcome.calibrated.out_of_plane_stiffness_factor = options.factor_for(wing);
  const double error = outcome.fit.max_relative_error(outcome.targets);
  write_wing_model(outcome.calibrated, out,
                   "Calibrated by flapsim calibrate to " + targets_text(outcome.targets) + " (" +
                       name_of(kSkinModelNames, skin) + " skin): " + calibration_status_name(outcome.fit.status) +
                       ", " + outcome.fit.message + "; largest error " + format_number(100.0 * error) +
                       " %.\nThe fit's tables are beside this file: targets.csv, parameters.csv, mac.csv, history.csv.");
  write_modes_csv(out.file("modes.csv"), outcome.fit.modes);
  write_calibration_tables(out, outcome.parameters, outcome.targets, outcome.fit);
  out.commit();
  return outcome;
}

}  // namespace flapsim
