#include "core/case/case_panel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/common/units.hpp"

namespace flapsim {
namespace {

std::string format(const char* fmt, double value) {
  char text[64];
  std::snprintf(text, sizeof text, fmt, value);
  return text;
}

// Half the peak-to-peak of a periodic signal, from 256 samples over its period.
double amplitude(const PeriodicSignal& signal) {
  constexpr int kSamples = 256;
  double lo = INFINITY, hi = -INFINITY;
  for (int k = 0; k < kSamples; ++k) {
    const double v = signal.at(signal.period() * k / kSamples).value;
    lo = std::min(lo, v), hi = std::max(hi, v);
  }
  return 0.5 * (hi - lo);
}

using Rows = std::vector<std::pair<std::string, std::string>>;

// One row per amplitude, so that each value fits a narrow panel's column.
Rows amplitude_rows(const MotionSpec& m) {
  switch (m.kind) {
    case MotionKind::Fixed: return {{"motion", "fixed wing"}};
    case MotionKind::Heave: return {{"heave amplitude", format("%.3g mm", 1e3 * m.amplitude)}};
    case MotionKind::Pitch: return {{"pitch amplitude", format("%.3g deg", kDegPerRad * m.amplitude)}};
    case MotionKind::RootAngles: break;
  }
  Rows rows;
  const std::pair<const char*, const PeriodicSignal*> angles[] = {
      {"flap", m.angles.phi.get()}, {"pitch", m.angles.theta.get()}, {"lead-lag", m.angles.psi.get()}};
  for (const auto& [name, signal] : angles)
    if (signal) rows.push_back({std::string(name) + " amplitude", format("%.3g deg", kDegPerRad * amplitude(*signal))});
  if (rows.empty()) rows.push_back({"amplitudes", "none"});
  return rows;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> case_panel_rows(const CaseSpec& spec) {
  const auto& st = spec.structure;
  Rows rows = {
      {"case", spec.name},
      {"frequency", spec.motion.periodic() ? format("%.3g Hz", spec.motion.frequency_hz) : "-"},
  };
  const Rows amplitudes = amplitude_rows(spec.motion);
  rows.insert(rows.end(), amplitudes.begin(), amplitudes.end());
  const Rows rest = {
      {"speed", format("%.3g m/s", spec.flow.speed)},
      {"stiffness factor", !st ? "- (rigid)" : st->stiffness_factor ? format("%.3g", *st->stiffness_factor) : "model's"},
      {"wake model", wake_model_name(spec.wake.model)},
      {"wing", !st ? "rigid" : spec.coupling.condition == WingCondition::Free ? "free (elastic)" : "forced"},
  };
  rows.insert(rows.end(), rest.begin(), rest.end());
  return rows;
}

}  // namespace flapsim
