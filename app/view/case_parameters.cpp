#include "app/view/case_parameters.hpp"

#include <cmath>

#include "core/case/input/wing_model_file.hpp"
#include "core/common/errors.hpp"
#include "core/common/units.hpp"
#include "core/kinematics/scaled_signal.hpp"

namespace flapsim::view {
namespace {

double amplitude_deg(const std::shared_ptr<const PeriodicSignal>& signal) {
  return signal ? signal_swing(*signal).amplitude / kRadPerDeg : 0.0;
}

template <class E, std::size_t N>
E parse_name(const EnumNames<E, N>& names, const std::string& name, const std::string& key) {
  if (const auto value = value_named(names, name)) return *value;
  throw InputError(key, 0, "expected " + joined_names(names, "\"", " or ") + ", not \"" + name + "\"");
}

// new / old, where an amplitude the case leaves at zero can only stay zero.
double amplitude_factor(double old_deg, double new_deg, const char* key) {
  if (!(new_deg >= 0) || !std::isfinite(new_deg)) throw InputError(key, 0, "expected an amplitude >= 0 degrees");
  if (new_deg == old_deg) return 1.0;
  if (old_deg == 0) throw InputError(key, 0, "the case has no such motion to scale (its amplitude is 0)");
  return new_deg / old_deg;
}

std::shared_ptr<const PeriodicSignal> scaled(std::shared_ptr<const PeriodicSignal> signal, double amplitude_factor,
                                             double time_factor) {
  if (!signal || (amplitude_factor == 1.0 && time_factor == 1.0)) return signal;
  return std::make_shared<ScaledSignal>(std::move(signal), amplitude_factor, time_factor);
}

}  // namespace

CaseParameters parameters_of(const CaseSpec& spec) {
  CaseParameters p;
  const MotionSpec& m = spec.motion;
  p.frequency_hz = m.periodic() ? m.frequency_hz : 0.0;
  if (m.kind == MotionKind::RootAngles) {
    p.flap_amplitude_deg = amplitude_deg(m.angles.phi);
    p.pitch_amplitude_deg = amplitude_deg(m.angles.theta);
    p.twist_amplitude_deg = amplitude_deg(m.angles.twist);
  } else if (m.kind == MotionKind::Pitch) {
    p.pitch_amplitude_deg = std::abs(m.amplitude) / kRadPerDeg;
  }
  p.speed = spec.flow.speed;
  if (spec.structure)
    p.stiffness_factor = spec.structure->stiffness_factor
                             ? *spec.structure->stiffness_factor
                             : load_wing_model(spec.structure->model_or_moth()).out_of_plane_stiffness_factor;
  p.wake = spec.wake.model;
  p.wing = spec.coupling.condition;
  return p;
}

ParameterAvailability availability_of(const CaseSpec& spec) {
  const CaseParameters p = parameters_of(spec);
  ParameterAvailability a;
  a.frequency = spec.motion.periodic();
  a.flap = p.flap_amplitude_deg > 0;
  a.pitch = p.pitch_amplitude_deg > 0;
  a.twist = p.twist_amplitude_deg > 0;
  a.structure = spec.structure.has_value();
  return a;
}

CaseSpec with_parameters(const CaseSpec& base, const CaseParameters& p) {
  const CaseParameters old = parameters_of(base);
  CaseSpec spec = base;
  MotionSpec& m = spec.motion;
  if (p.frequency_hz != old.frequency_hz) {
    if (!m.periodic()) throw InputError("frequency_hz", 0, "the case's wing does not move periodically");
    if (!(p.frequency_hz > 0) || !std::isfinite(p.frequency_hz))
      throw InputError("frequency_hz", 0, "expected a positive frequency");
  }
  const double time_factor = m.periodic() ? p.frequency_hz / old.frequency_hz : 1.0;
  const double flap = amplitude_factor(old.flap_amplitude_deg, p.flap_amplitude_deg, "flap_amplitude_deg");
  const double pitch = amplitude_factor(old.pitch_amplitude_deg, p.pitch_amplitude_deg, "pitch_amplitude_deg");
  const double twist = amplitude_factor(old.twist_amplitude_deg, p.twist_amplitude_deg, "twist_amplitude_deg");
  if (m.kind == MotionKind::RootAngles) {
    m.angles.psi = scaled(m.angles.psi, 1.0, time_factor);
    m.angles.theta = scaled(m.angles.theta, pitch, time_factor);
    m.angles.phi = scaled(m.angles.phi, flap, time_factor);
    m.angles.twist = scaled(m.angles.twist, twist, time_factor);
  } else if (m.kind == MotionKind::Pitch) {
    m.amplitude *= pitch;
  }
  if (m.periodic()) {
    m.frequency_hz = p.frequency_hz;
    spec.time.dt /= time_factor;  // the same steps per beat
  }

  const bool hover = p.speed == 0 && old.speed == 0;  // a hover case may stay one
  if (!(p.speed > 0 || hover) || !std::isfinite(p.speed)) throw InputError("speed", 0, "expected a speed > 0 m/s");
  spec.flow.speed = p.speed;
  spec.wake.model = p.wake;
  if (spec.structure) {
    if (!(p.stiffness_factor > 0) || !std::isfinite(p.stiffness_factor))
      throw InputError("stiffness_factor", 0, "expected a factor > 0");
    if (p.stiffness_factor != old.stiffness_factor) spec.structure->stiffness_factor = p.stiffness_factor;
  } else if (p.stiffness_factor != 0 || p.wing == WingCondition::Free) {
    throw InputError(p.wing == WingCondition::Free ? "wing" : "stiffness_factor", 0,
                     "the case has no [structure] section to make the wing elastic");
  }
  spec.coupling.condition = p.wing;
  return spec;
}

WakeModel parse_wake_model(const std::string& name, const std::string& key) {
  return parse_name(kWakeModelNames, name, key);
}

WingCondition parse_wing_condition(const std::string& name, const std::string& key) {
  return parse_name(kWingConditionNames, name, key);
}

}  // namespace flapsim::view
