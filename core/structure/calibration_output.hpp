// Files and table of a stiffness calibration (`flapsim calibrate`; docs/structure.md, "Calibration").
#pragma once

#include <string>
#include <vector>

#include "core/io/staged_output.hpp"
#include "core/structure/stiffness_calibration.hpp"

namespace flapsim {

// Into `out`:
//   targets.csv     target,label,target_hz,frequency_hz,error_percent,mode,kind,start_mode,start_frequency_hz,
//                   start_kind,mac: each target, the calibrated mode it follows (1-based, its label) and the
//                   uncalibrated mode it started from, with the MAC between the two;
//   parameters.csv  parameter,start,value,lower,upper,at_bound (lower, upper or empty);
//   mac.csv         mode,frequency_hz,kind,start_1,...,start_n: the MAC of every calibrated mode against every
//                   uncalibrated one;
//   history.csv     step,cost,max_error_percent,damping,rejected_steps, then each parameter's value (columns
//                   named by the parameters) and each target's frequency (target_K_hz): the start and every
//                   accepted step, the best last.
// The parameters' starting values are the first iterate's.
void write_calibration_tables(const StagedOutput& out, const std::vector<StiffnessParameter>& parameters,
                              const std::vector<FrequencyTarget>& targets, const CalibrationResult& result);

// The table printed to the terminal: per target its frequency, the result, the error and the mode's label;
// per parameter its start, value and bounds.
std::string calibration_table(const std::vector<StiffnessParameter>& parameters,
                              const std::vector<FrequencyTarget>& targets, const CalibrationResult& result);

// "1st torsion" for a labelled target, "" for one without a label.
std::string target_label(const FrequencyTarget& target);

}  // namespace flapsim
