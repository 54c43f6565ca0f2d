// Everything an interactive session shows and lets one change, without pixels: the case parameters, the
// playback (play/pause, the time cursor), the camera's orbit and zoom, and what is drawn. The panels
// (app/view/ui_panels.hpp), the browser's events and a demo script all change a UiState; the session
// compares the parameters before and after to know when to re-run the case.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "app/view/case_parameters.hpp"
#include "core/common/units.hpp"
#include "core/output/view_spec.hpp"

namespace flapsim::view {

struct Playback {
  bool playing = false;
  double time = 0;        // the cursor, s of simulated time
  double beats_per_second = 0.5;  // how fast playing advances the cursor: wing beats per wall-clock second
};

// The camera circles the wing (CameraOrbit, core/output/view_spec.hpp); the panels and the settings show
// its angles in degrees and its distance as zoom = 1 / distance (zoom > 1 moves it closer than the
// distance that fits the scene). A session starts from behind the right wing, a little above.
inline constexpr CameraOrbit kSessionOrbit{300 * kRadPerDeg, 20 * kRadPerDeg, 1.0};
// Limits the pointer keeps the orbit within.
inline constexpr double kMinElevationDeg = -89, kMaxElevationDeg = 89, kMinZoom = 0.25, kMaxZoom = 8;
// Azimuth in [0, 360) deg, elevation and zoom within the limits.
CameraOrbit clamped(CameraOrbit orbit);

struct DrawOptions {
  WingField field = WingField::DeltaCp;
  bool wake = true;
  WakeStyle wake_style = WakeStyle::Lines;  // of the lattice wake
  bool panel_edges = true;
  bool veins = true;        // the structure's veins and nodes, when the case has a structure
  bool modes = false;       // the mode-shape view instead of the run
  int mode = 0;             // 0-based, of the modes found
  double mode_scale = 0.1;  // largest displacement of the drawn mode as a fraction of the span

  bool operator==(const DrawOptions&) const = default;
};

struct UiState {
  CaseParameters parameters;
  Playback playback;
  CameraOrbit orbit = kSessionOrbit;
  DrawOptions draw;
};

// Applies the keys of a JSON object to `state`: any CaseParameters field by its name ("frequency_hz",
// "flap_amplitude_deg", ..., "wake": "none" | "prescribed" | "free", "wing": "forced" | "free"), "playing",
// "time", "beats_per_second", "azimuth_deg", "elevation_deg", "zoom", "field", "wake_visible",
// "wake_style" ("lines" | "surfaces"), "panel_edges", "veins", "modes", "mode", "mode_scale". Throws InputError naming `where` and the key for an
// unknown key or a value of the wrong type or range; `state` is unchanged then.
void apply_settings(UiState& state, const nlohmann::json& settings, const std::string& where);

// The same keys, as apply_settings reads them.
nlohmann::json settings_of(const UiState& state);

// Moves the cursor on by `wall_seconds` at the playback rate when playing, wrapping to 0 past `end`
// (the last simulated time there is). Unchanged when paused or when nothing has been simulated.
void advance(Playback& playback, double wall_seconds, double period, double end);

}  // namespace flapsim::view
