// The case parameters an interactive session lets one change (frequency, flap and pitch amplitudes, twist,
// speed, stiffness factor, wake model, free or forced wing), read from a case and applied to it. Degrees at
// this edge, as in the panels; the case itself stays in SI units and radians.
#pragma once

#include "core/aero/aero_config.hpp"
#include "core/case/case_spec.hpp"
#include "core/coupling/coupling_options.hpp"

namespace flapsim::view {

struct CaseParameters {
  double frequency_hz = 0;         // wing-beat frequency; 0 for a fixed wing
  double flap_amplitude_deg = 0;   // half the peak-to-peak swing of phi (root angles)
  double pitch_amplitude_deg = 0;  // of theta (root angles) or of the pitch motion
  double twist_amplitude_deg = 0;  // of the prescribed tip-minus-root twist (root angles)
  double speed = 0;                // U, m/s
  double stiffness_factor = 0;     // on the out-of-plane stiffness ([structure]); 0 without one
  WakeModel wake = WakeModel::free;
  WingCondition wing = WingCondition::Forced;

  bool operator==(const CaseParameters&) const = default;
};

// Which parameters a case lets one change: an amplitude the case leaves at zero cannot be scaled up, and
// the stiffness and a free wing need [structure].
struct ParameterAvailability {
  bool frequency = false, flap = false, pitch = false, twist = false, structure = false;
};

// The case's own values. Loads the wing model when the case has [structure] and no stiffness factor.
CaseParameters parameters_of(const CaseSpec& spec);
ParameterAvailability availability_of(const CaseSpec& spec);

// `base` with `p` applied: the root angles scaled about their means and in time, the time step scaled with
// the period so each beat keeps its steps, the speed, the wake model, the stiffness and the wing
// condition. Throws InputError naming the parameter when a value is out of range or not available.
CaseSpec with_parameters(const CaseSpec& base, const CaseParameters& p);

// The names of kWakeModelNames and kWingConditionNames; throw InputError naming `key` for another name.
WakeModel parse_wake_model(const std::string& name, const std::string& key);
WingCondition parse_wing_condition(const std::string& name, const std::string& key);

}  // namespace flapsim::view
