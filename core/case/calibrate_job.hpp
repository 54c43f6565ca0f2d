// The work of `flapsim calibrate`: a wing model's stiffness zones and root springs fitted to target
// natural frequencies (core/structure/stiffness_calibration.hpp), the calibrated model written as files
// with the fit's tables beside it.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/structure/parameter_names.hpp"
#include "core/structure/stiffness_calibration.hpp"
#include "core/structure/structure_options.hpp"

namespace flapsim {

struct CalibrateJob {
  std::string input = "moth";           // as `flapsim modes` takes it: "moth", a model.toml or a case file
  std::filesystem::path output_dir;
  std::vector<double> targets_hz;       // in the order of the modes they stand for
  std::vector<std::string> labels;      // one per target at most; "" (or none): unlabelled
  std::vector<std::string> parameters;  // names (parameter_names.hpp); empty: every zone, and the springs
  std::optional<SkinModel> skin;        // overrides the input's
  std::optional<DofSet> dofs;
  ParameterBounds bounds;
  CalibrationSettings settings;
};

struct CalibrateOutcome {
  std::vector<FrequencyTarget> targets;
  std::vector<StiffnessParameter> parameters;
  CalibrationResult fit;
  WingModel calibrated;  // the input's model at the fitted values, with the skin fitted for
};

// The targets with their labels; InputError naming --labels for a label that is not "1st bending", "2nd
// torsion", ... or for more labels than targets.
std::vector<FrequencyTarget> frequency_targets(const std::vector<double>& targets_hz,
                                               const std::vector<std::string>& labels);

// Checks everything (the model, the targets against the modes it has, the parameters and bounds) before
// the fit, then fits and writes, through one StagedOutput whatever the fit's status (a fit that does not
// converge leaves its best point): the calibrated model (model.toml, nodes.csv, ... as load_wing_model
// reads them, the fit's status in model.toml's header), its modes (modes.csv), targets.csv,
// parameters.csv, mac.csv and history.csv (core/structure/calibration_output.hpp). Bad input throws
// InputError with nothing written.
CalibrateOutcome run_calibrate_job(const CalibrateJob& job);

}  // namespace flapsim
