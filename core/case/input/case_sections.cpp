#include "core/case/input/case_sections.hpp"

#include <cmath>

#include "core/case/input/kinematics_file.hpp"
#include "core/common/errors.hpp"
#include "core/common/units.hpp"
#include "core/io/shipped_data.hpp"

namespace flapsim {
namespace {

constexpr long kMaxSteps = 10'000'000;  // a bound on what a run preallocates (the wake grows one row a step)

double non_negative(const TomlSection& s, std::string_view key, std::string_view unit) {
  const double v = s.number(key);
  if (v < 0) s.fail(key, "expected a non-negative number (" + std::string(unit) + "), got " + format_number(v));
  return v;
}

// An angle in (-90, 90) degrees (wind axes are undefined at 90), default 0; in rad.
double angle_below_right(const TomlSection& s, std::string_view key) {
  const double deg = s.number_or(key, 0.0);
  if (!(std::abs(deg) < 90.0)) s.fail(key, "expected an angle between -90 and 90 degrees, got " + format_number(deg));
  return deg * kRadPerDeg;
}

// The root angles of [motion] kind = "root_angles": from `file`, `csv` or inline tables, plus the twist.
void parse_root_angles(const TomlSection& s, const std::filesystem::path& case_dir, MotionSpec& m) {
  const bool from_file = s.has("file"), from_csv = s.has("csv");
  if (from_file && from_csv) s.fail("csv", "give either 'file' or 'csv', not both");
  const auto frequency = s.optional_positive("frequency_hz", "Hz");
  KinematicsFile k;
  if (from_file) {
    m.source = resolve_input_path(s, "file", case_dir);
    k = load_kinematics_toml(m.source);
    if (frequency && std::abs(*frequency - k.frequency_hz) > 1e-9 * k.frequency_hz)
      s.fail("frequency_hz", "expected the kinematics file's " + format_number(k.frequency_hz) + " Hz (" +
                                 m.source.filename().string() + "), got " + format_number(*frequency) +
                                 "; leave the key out to use the file's");
  } else {
    k.frequency_hz = frequency ? *frequency : s.positive("frequency_hz", "Hz");  // required here
    if (from_csv) {
      m.source = resolve_input_path(s, "csv", case_dir);
      k = load_kinematics_csv(m.source, k.frequency_hz);
    }
  }
  if (from_file || from_csv) {
    for (const char* angle : {"psi_deg", "theta_deg", "phi_deg"})
      if (s.has(angle)) s.fail(angle, std::string("the angles come from '") + (from_file ? "file" : "csv") +
                                          "'; remove this key or that file");
    if (k.angles.twist && s.has("twist_deg"))
      s.fail("twist_deg", "the kinematics file already gives the twist; remove this key or the file's twist");
    if (!k.angles.twist) k.angles.twist = read_angle_deg(s, "twist_deg", k.frequency_hz);
  } else {
    k.angles = read_root_angles(s, k.frequency_hz);
  }
  m.frequency_hz = k.frequency_hz;
  m.angles = std::move(k.angles);
}

}  // namespace

std::filesystem::path resolve_input_path(const TomlSection& section, std::string_view key,
                                         const std::filesystem::path& case_dir) {
  const auto text = section.optional_string(key);
  if (!text) section.fail(key, "missing required key (expected a file name)");
  constexpr std::string_view kAsset = "asset:";
  const std::filesystem::path p = text->rfind(kAsset, 0) == 0 ? asset_path(text->substr(kAsset.size()))
                                  : std::filesystem::path(*text).is_absolute() ? std::filesystem::path(*text)
                                                                               : case_dir / *text;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec)) section.fail(key, "no such file '" + p.string() + "'");
  return p.lexically_normal();
}

FlowSpec parse_flow_section(const TomlSection& s) {
  FlowSpec f;
  f.speed = s.positive("speed", "m/s");
  f.density = s.optional_positive("density", "kg/m^3").value_or(f.density);
  f.alpha = angle_below_right(s, "alpha_deg");
  f.beta = angle_below_right(s, "beta_deg");
  s.reject_unknown_keys();
  return f;
}

WingSpec parse_wing_section(const TomlSection& s, const std::filesystem::path& case_dir) {
  WingSpec w;
  w.planform = s.choice_or("planform", kPlanformNames, w.planform);
  w.symmetric = s.boolean_or("symmetric", w.symmetric);
  if (w.planform == PlanformKind::Moth) {
    for (const char* key : {"span", "chord"})
      if (s.has(key)) s.fail(key, "the moth planform's size comes from its wing model; remove this key");
    w.model = s.has("model") ? resolve_input_path(s, "model", case_dir) : asset_path("moth/model.toml");
  } else {
    w.span = s.positive("span", "m");
    w.chord = s.positive("chord", "m");
  }
  s.reject_unknown_keys();
  return w;
}

LatticeSpec parse_lattice_section(const TomlSection& s) {
  LatticeSpec l;
  l.n_chord = static_cast<int>(s.optional_at_least("chordwise", 1).value_or(l.n_chord));
  l.n_span = static_cast<int>(s.optional_at_least("spanwise", 1).value_or(l.n_span));
  l.chordwise = s.choice_or("spacing_chordwise", kSpacingNames, l.chordwise);
  l.spanwise = s.choice_or("spacing_spanwise", kSpacingNames, l.spanwise);
  s.reject_unknown_keys();
  return l;
}

MotionSpec parse_motion_section(const TomlSection& s, const std::filesystem::path& case_dir) {
  MotionSpec m;
  m.kind = s.choice_or("kind", kMotionKindNames, m.kind);
  switch (m.kind) {
    case MotionKind::Fixed:
      break;
    case MotionKind::Heave:
      m.frequency_hz = s.positive("frequency_hz", "Hz");
      m.amplitude = non_negative(s, "amplitude", "m");
      m.phase = s.number_or("phase_deg", 0.0) * kRadPerDeg;
      break;
    case MotionKind::Pitch:
      m.frequency_hz = s.positive("frequency_hz", "Hz");
      m.amplitude = non_negative(s, "amplitude_deg", "degrees") * kRadPerDeg;
      m.phase = s.number_or("phase_deg", 0.0) * kRadPerDeg;
      m.pivot_chord = s.number_or("pivot_chord", m.pivot_chord);
      break;
    case MotionKind::RootAngles:
      parse_root_angles(s, case_dir, m);
      if (auto profile = s.optional_table("twist_profile")) {
        if (!m.angles.twist) s.fail("twist_profile", "needs twist_deg, the tip twist the profile scales");
        m.twist_eta = profile->numbers_or_empty("eta");
        m.twist_fraction = profile->numbers_or_empty("fraction");
        m.twist_profile_where = s.file() + ":" + std::to_string(profile->line()) + ": [" + profile->path() + "]";
        profile->reject_unknown_keys();
      }
      break;
  }
  s.reject_unknown_keys();
  return m;
}

RenderSpec parse_render_section(const TomlSection& s) {
  RenderSpec r;
  r.field = s.optional_choice("field", kWingFieldNames);
  const auto preset = s.optional_choice("camera", camera_preset_names());
  const auto azimuth = s.optional_number("azimuth_deg");
  const auto elevation = s.optional_number("elevation_deg");
  const auto distance = s.optional_positive("distance", "times the distance that frames the wings and wake");
  if (preset || azimuth || elevation || distance) {
    r.camera = camera_preset(camera_preset_names()[preset.value_or(0)], "camera");
    if (azimuth) r.camera->azimuth = *azimuth * kRadPerDeg;
    if (elevation) {
      if (std::abs(*elevation) > 90) s.fail("elevation_deg", "expected an angle in [-90, 90] deg, got " + format_number(*elevation));
      r.camera->elevation = *elevation * kRadPerDeg;
    }
    if (distance) r.camera->distance = *distance;
  }
  s.reject_unknown_keys();
  return r;
}

WakeSpec parse_wake_section(const TomlSection& s) {
  WakeSpec w;
  w.model = s.choice_or("model", kWakeModelNames, w.model);
  w.core_radius = s.optional_positive("core_radius", "m").value_or(w.core_radius);
  w.shed_fraction = s.optional_positive("shed_fraction", "fraction of U dt").value_or(w.shed_fraction);
  if (w.shed_fraction > 1.0)
    s.fail("shed_fraction", "expected a fraction of U dt in (0, 1], got " + format_number(w.shed_fraction));
  s.reject_unknown_keys();
  return w;
}

TimeSpec parse_time_section(const TomlSection& s, const MotionSpec& motion) {
  TimeSpec t;
  const auto dt = s.optional_positive("dt", "s");
  const auto per_cycle = s.optional_at_least("steps_per_cycle", 1);
  const auto steps = s.optional_at_least("steps", 1);
  const auto cycles = s.optional_positive("cycles", "periods of the motion");
  if (dt && per_cycle) s.fail("steps_per_cycle", "give either dt or steps_per_cycle, not both");
  if (steps && cycles) s.fail("cycles", "give either steps or cycles, not both");
  for (const char* key : {"steps_per_cycle", "cycles"})
    if (s.has(key) && !motion.periodic()) s.fail(key, "needs a periodic motion; a fixed wing has no cycle");
  if (!dt && !per_cycle) s.fail("dt", "missing required key (expected dt in s, or steps_per_cycle)");
  if (!steps && !cycles) s.fail("steps", "missing required key (expected steps, or cycles)");

  t.dt = dt ? *dt : motion.period() / static_cast<double>(*per_cycle);
  // Steps solve at t = 0, dt, ..., (steps - 1) dt: c cycles end on step round(c T / dt).
  const double n = steps ? static_cast<double>(*steps) : std::round(*cycles * motion.period() / t.dt) + 1.0;
  if (n > kMaxSteps)
    s.fail(steps ? "steps" : "cycles", "expected at most " + std::to_string(kMaxSteps) + " steps, got " + format_number(n));
  t.steps = static_cast<int>(n);
  s.reject_unknown_keys();
  return t;
}

}  // namespace flapsim
