#include "app/view/ui_state.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>

#include "core/common/errors.hpp"

namespace flapsim::view {
namespace {

using Setter = std::function<void(UiState&, const nlohmann::json&, const std::string&)>;

double number(const nlohmann::json& v, const std::string& key) {
  if (!v.is_number() || !std::isfinite(v.get<double>())) throw InputError(key, 0, "expected a number");
  return v.get<double>();
}
bool boolean(const nlohmann::json& v, const std::string& key) {
  if (!v.is_boolean()) throw InputError(key, 0, "expected true or false");
  return v.get<bool>();
}
std::string text(const nlohmann::json& v, const std::string& key) {
  if (!v.is_string()) throw InputError(key, 0, "expected a string");
  return v.get<std::string>();
}

Setter number_into(double CaseParameters::*field) {
  return [field](UiState& s, const nlohmann::json& v, const std::string& key) { s.parameters.*field = number(v, key); };
}

const std::map<std::string, Setter>& setters() {
  static const std::map<std::string, Setter> table = {
      {"frequency_hz", number_into(&CaseParameters::frequency_hz)},
      {"flap_amplitude_deg", number_into(&CaseParameters::flap_amplitude_deg)},
      {"pitch_amplitude_deg", number_into(&CaseParameters::pitch_amplitude_deg)},
      {"twist_amplitude_deg", number_into(&CaseParameters::twist_amplitude_deg)},
      {"speed", number_into(&CaseParameters::speed)},
      {"stiffness_factor", number_into(&CaseParameters::stiffness_factor)},
      {"wake", [](UiState& s, const nlohmann::json& v, const std::string& k) { s.parameters.wake = parse_wake_model(text(v, k), k); }},
      {"wing", [](UiState& s, const nlohmann::json& v, const std::string& k) { s.parameters.wing = parse_wing_condition(text(v, k), k); }},
      {"playing", [](UiState& s, const nlohmann::json& v, const std::string& k) { s.playback.playing = boolean(v, k); }},
      {"time", [](UiState& s, const nlohmann::json& v, const std::string& k) {
         const double t = number(v, k);
         if (t < 0) throw InputError(k, 0, "expected a time >= 0 s");
         s.playback.time = t;
       }},
      {"beats_per_second", [](UiState& s, const nlohmann::json& v, const std::string& k) {
         const double r = number(v, k);
         if (!(r > 0)) throw InputError(k, 0, "expected a rate > 0");
         s.playback.beats_per_second = r;
       }},
      {"azimuth_deg", [](UiState& s, const nlohmann::json& v, const std::string& k) { s.orbit.azimuth = number(v, k) * kRadPerDeg; }},
      {"elevation_deg", [](UiState& s, const nlohmann::json& v, const std::string& k) { s.orbit.elevation = number(v, k) * kRadPerDeg; }},
      {"zoom", [](UiState& s, const nlohmann::json& v, const std::string& k) {
         s.orbit.distance = 1.0 / std::clamp(number(v, k), kMinZoom, kMaxZoom);
       }},
      {"field", [](UiState& s, const nlohmann::json& v, const std::string& k) { s.draw.field = parse_wing_field(text(v, k), k); }},
      {"wake_visible", [](UiState& s, const nlohmann::json& v, const std::string& k) { s.draw.wake = boolean(v, k); }},
      {"wake_style", [](UiState& s, const nlohmann::json& v, const std::string& k) { s.draw.wake_style = parse_wake_style(text(v, k), k); }},
      {"panel_edges", [](UiState& s, const nlohmann::json& v, const std::string& k) { s.draw.panel_edges = boolean(v, k); }},
      {"veins", [](UiState& s, const nlohmann::json& v, const std::string& k) { s.draw.veins = boolean(v, k); }},
      {"modes", [](UiState& s, const nlohmann::json& v, const std::string& k) { s.draw.modes = boolean(v, k); }},
      {"mode", [](UiState& s, const nlohmann::json& v, const std::string& k) {
         if (!v.is_number_integer() || v.get<int>() < 0) throw InputError(k, 0, "expected a mode index >= 0");
         s.draw.mode = v.get<int>();
       }},
      {"mode_scale", [](UiState& s, const nlohmann::json& v, const std::string& k) {
         const double f = number(v, k);
         if (!(f > 0)) throw InputError(k, 0, "expected a fraction of the span > 0");
         s.draw.mode_scale = f;
       }},
  };
  return table;
}

}  // namespace

CameraOrbit clamped(CameraOrbit o) {
  constexpr double kTurn = 2 * std::numbers::pi;
  o.azimuth = std::fmod(o.azimuth, kTurn);
  if (o.azimuth < 0) o.azimuth += kTurn;
  o.elevation = std::clamp(o.elevation, kMinElevationDeg * kRadPerDeg, kMaxElevationDeg * kRadPerDeg);
  o.distance = std::clamp(o.distance, 1 / kMaxZoom, 1 / kMinZoom);
  return o;
}

void apply_settings(UiState& state, const nlohmann::json& settings, const std::string& where) {
  if (!settings.is_object()) throw InputError(where, 0, "expected an object of settings");
  UiState next = state;
  for (const auto& [key, value] : settings.items()) {
    const auto it = setters().find(key);
    if (it == setters().end()) throw InputError(where, 0, "unknown setting \"" + key + "\"");
    try {
      it->second(next, value, key);
    } catch (const InputError& e) {
      throw InputError(where, 0, e.what());
    }
  }
  next.orbit = clamped(next.orbit);
  state = next;
}

nlohmann::json settings_of(const UiState& s) {
  const CaseParameters& p = s.parameters;
  return {{"frequency_hz", p.frequency_hz},
          {"flap_amplitude_deg", p.flap_amplitude_deg},
          {"pitch_amplitude_deg", p.pitch_amplitude_deg},
          {"twist_amplitude_deg", p.twist_amplitude_deg},
          {"speed", p.speed},
          {"stiffness_factor", p.stiffness_factor},
          {"wake", wake_model_name(p.wake)},
          {"wing", name_of(kWingConditionNames, p.wing)},
          {"playing", s.playback.playing},
          {"time", s.playback.time},
          {"beats_per_second", s.playback.beats_per_second},
          {"azimuth_deg", s.orbit.azimuth * kDegPerRad},
          {"elevation_deg", s.orbit.elevation * kDegPerRad},
          {"zoom", 1.0 / s.orbit.distance},
          {"field", name_of(kWingFieldNames, s.draw.field)},
          {"wake_visible", s.draw.wake},
          {"wake_style", name_of(kWakeStyleNames, s.draw.wake_style)},
          {"panel_edges", s.draw.panel_edges},
          {"veins", s.draw.veins},
          {"modes", s.draw.modes},
          {"mode", s.draw.mode},
          {"mode_scale", s.draw.mode_scale}};
}

void advance(Playback& playback, double wall_seconds, double period, double end) {
  if (!playback.playing || !(end > 0)) return;
  const double beat = std::isfinite(period) ? period : end;  // a fixed wing: the whole run per "beat"
  playback.time += wall_seconds * playback.beats_per_second * beat;
  if (playback.time > end) playback.time = std::fmod(playback.time, end);
}

}  // namespace flapsim::view
