#include "core/structure/calibration_output.hpp"

#include <cmath>
#include <cstdio>

#include "core/io/text_file.hpp"

namespace flapsim {
namespace {

std::string g(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

std::string percent_error(double value, double target) { return g(100.0 * (value / target - 1.0)); }

const char* bound_reached(double value, double lower, double upper) {
  return value == lower ? "lower" : value == upper ? "upper" : "";
}

std::string targets_csv(const std::vector<FrequencyTarget>& targets, const CalibrationResult& result) {
  std::string f = "target,label,target_hz,frequency_hz,error_percent,mode,kind,start_mode,start_frequency_hz,start_kind,mac\n";
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const Mode& now = result.modes[result.tracked[k]];
    const Mode& start = result.initial_modes[result.initial_tracked[k]];
    f += std::to_string(k + 1) + "," + target_label(targets[k]) + "," + g(targets[k].frequency_hz) + "," +
         g(now.frequency_hz) + "," + percent_error(now.frequency_hz, targets[k].frequency_hz) + "," +
         std::to_string(result.tracked[k] + 1) + "," + now.label() + "," + std::to_string(result.initial_tracked[k] + 1) +
         "," + g(start.frequency_hz) + "," + start.label() + "," + g(result.mac(result.tracked[k], result.initial_tracked[k])) +
         "\n";
  }
  return f;
}

std::string parameters_csv(const std::vector<StiffnessParameter>& parameters, const CalibrationResult& result) {
  std::string f = "parameter,start,value,lower,upper,at_bound\n";
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    const StiffnessParameter& p = parameters[k];
    const auto i = static_cast<Eigen::Index>(k);
    f += p.name + "," + g(result.history.front().parameters[i]) + "," + g(result.parameters[i]) + "," + g(p.lower) +
         "," + g(p.upper) + "," + bound_reached(result.parameters[i], p.lower, p.upper) + "\n";
  }
  return f;
}

std::string mac_csv(const CalibrationResult& result) {
  std::string f = "mode,frequency_hz,kind";
  for (std::size_t j = 0; j < result.initial_modes.size(); ++j) f += ",start_" + std::to_string(j + 1);
  f += "\n";
  for (Eigen::Index i = 0; i < result.mac.rows(); ++i) {
    const Mode& mode = result.modes[static_cast<std::size_t>(i)];
    f += std::to_string(i + 1) + "," + g(mode.frequency_hz) + "," + mode.label();
    for (Eigen::Index j = 0; j < result.mac.cols(); ++j) f += "," + g(result.mac(i, j));
    f += "\n";
  }
  return f;
}

std::string history_csv(const std::vector<StiffnessParameter>& parameters, const std::vector<FrequencyTarget>& targets,
                        const CalibrationResult& result) {
  std::string f = "step,cost,max_error_percent,damping,rejected_steps";
  for (const auto& p : parameters) f += "," + p.name;
  for (std::size_t k = 0; k < targets.size(); ++k) f += ",target_" + std::to_string(k + 1) + "_hz";
  f += "\n";
  for (std::size_t s = 0; s < result.history.size(); ++s) {
    const CalibrationIterate& it = result.history[s];
    f += std::to_string(s) + "," + g(it.cost) + "," + g(100.0 * it.max_relative_error(targets)) + "," + g(it.damping) + "," +
         std::to_string(it.rejected_steps);
    for (Eigen::Index i = 0; i < it.parameters.size(); ++i) f += "," + g(it.parameters[i]);
    for (Eigen::Index k = 0; k < it.frequencies_hz.size(); ++k) f += "," + g(it.frequencies_hz[k]);
    f += "\n";
  }
  return f;
}

}  // namespace

std::string target_label(const FrequencyTarget& target) {
  if (!target.kind) return "";
  Mode mode;
  mode.kind = *target.kind;
  mode.order = target.order;
  return mode.label();
}

void write_calibration_tables(const StagedOutput& out, const std::vector<StiffnessParameter>& parameters,
                              const std::vector<FrequencyTarget>& targets, const CalibrationResult& result) {
  write_text_file(out.file("targets.csv"), targets_csv(targets, result));
  write_text_file(out.file("parameters.csv"), parameters_csv(parameters, result));
  write_text_file(out.file("mac.csv"), mac_csv(result));
  write_text_file(out.file("history.csv"), history_csv(parameters, targets, result));
}

std::string calibration_table(const std::vector<StiffnessParameter>& parameters,
                              const std::vector<FrequencyTarget>& targets, const CalibrationResult& result) {
  std::string table = "target  target_hz  result_hz  error      mode  kind\n";
  char line[256];
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const Mode& now = result.modes[result.tracked[k]];
    std::snprintf(line, sizeof line, "%6zu  %9.2f  %9.2f  %+6.2f %%  %4d  %s%s\n", k + 1, targets[k].frequency_hz,
                  now.frequency_hz, 100.0 * (now.frequency_hz / targets[k].frequency_hz - 1.0), result.tracked[k] + 1,
                  now.label().c_str(), targets[k].kind ? (" (target: " + target_label(targets[k]) + ")").c_str() : "");
    table += line;
  }
  table += "parameter                          start        value        bounds\n";
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    const StiffnessParameter& p = parameters[k];
    const auto i = static_cast<Eigen::Index>(k);
    const char* bound = bound_reached(result.parameters[i], p.lower, p.upper);
    std::snprintf(line, sizeof line, "%-32s  %11.5g  %11.5g  [%g, %g]%s%s\n", p.name.c_str(),
                  result.history.front().parameters[i], result.parameters[i], p.lower, p.upper,
                  *bound ? " at the " : "", *bound ? " bound" : "");
    table += line;
  }
  return table;
}

}  // namespace flapsim
