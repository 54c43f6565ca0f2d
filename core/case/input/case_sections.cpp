#include "core/case/input/case_sections.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/case/input/kinematics_file.hpp"
#include "core/common/errors.hpp"
#include "core/common/units.hpp"
#include "core/io/shipped_data.hpp"
#include "core/kinematics/shifted_signal.hpp"

namespace flapsim {
namespace {

// The bounds of docs/case-format.md (Limits; the step count's, kMaxSteps, is in case_spec.hpp): counts before
// anything is allocated, physical quantities wide enough for any insect, bird or wind-tunnel model and narrow enough that no product of them overflows.
constexpr double kMinLength = 1e-6, kMaxLength = 1e3;        // m: span, chord, amplitude, core radius
constexpr double kMinSpeed = 1e-6, kMaxSpeed = 1e4;          // m/s
constexpr double kMinDensity = 1e-6, kMaxDensity = 1e4;      // kg/m^3
constexpr double kMinStep = 1e-9, kMaxStep = 1e6;            // s
constexpr double kMaxViscosity = 1.0;                         // m^2/s, kinematic (glycerine: 1e-3)

constexpr EnumNames<bool, 2> kWingSideNames{{{"right", false}, {"left", true}}};

// [flow] speed: 0 (hover) or within the speed bounds.
double speed_or_hover(const TomlSection& s) {
  const double v = s.in_range("speed", "m/s; 0: hover", 0.0, kMaxSpeed);
  if (v > 0 && v < kMinSpeed)
    s.fail("speed", "expected 0 (hover) or a number in [" + format_number(kMinSpeed) + ", " + format_number(kMaxSpeed) +
                        "] (m/s), got " + format_number(v));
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
  const auto frequency = optional_frequency(s);
  KinematicsFile k;
  if (from_file) {
    m.source = resolve_input_path(s, "file", case_dir);
    k = load_kinematics_toml(m.source);
    if (frequency && std::abs(*frequency - k.frequency_hz) > 1e-9 * k.frequency_hz)
      s.fail("frequency_hz", "expected the kinematics file's " + format_number(k.frequency_hz) + " Hz (" +
                                 m.source.filename().string() + "), got " + format_number(*frequency) +
                                 "; leave the key out to use the file's");
  } else {
    k.frequency_hz = frequency ? *frequency : required_frequency(s);  // required here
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
  // phase_deg: every angle (and the twist) leads by phase / (2 pi f), as heave's and pitch's phase does.
  m.phase = s.number_or("phase_deg", 0.0) * kRadPerDeg;
  if (m.phase != 0) {
    const double lead = m.phase / (2 * M_PI * m.frequency_hz);
    for (auto* angle : {&m.angles.psi, &m.angles.theta, &m.angles.phi, &m.angles.twist})
      if (*angle) *angle = time_shifted(std::move(*angle), lead);
  }
}

// `camber`: a NACA 4-digit mean line by name, or a table {x_c = [...], z_c = [...]}; flat if absent.
CamberLine parse_camber(const TomlSection& s) {
  if (!s.has("camber")) return {};
  if (s.is_string("camber")) return CamberLine::naca(s.string("camber"), s.where("camber"));
  if (!s.is_table("camber"))
    s.fail("camber", "expected a NACA 4-digit name (\"naca2412\") or a table {x_c = [...], z_c = [...]}");
  const TomlSection t = s.table("camber");
  const std::vector<double> x = t.numbers_or_empty("x_c"), z = t.numbers_or_empty("z_c");
  t.reject_unknown_keys();
  if (x.size() != z.size())
    t.fail("z_c", "expected as many values as x_c (" + std::to_string(x.size()) + "), got " + std::to_string(z.size()));
  std::vector<Vec2> points;
  for (std::size_t k = 0; k < x.size(); ++k) points.emplace_back(x[k], z[k]);
  return CamberLine::table(std::move(points), s.where("camber"));
}

// `sections = [{y, x_le, z_le, chord, twist_deg}, ...]`: each value checked where it is written; their order
// by SectionedWing.
std::vector<WingSection> parse_sections(const TomlSection& s) {
  std::vector<WingSection> sections;
  for (const TomlSection& t : s.tables_or_empty("sections")) {
    WingSection w;
    w.y = t.in_range("y", "m", -kMaxLength, kMaxLength);
    w.x_le = t.optional_in_range("x_le", "m", -kMaxLength, kMaxLength).value_or(w.x_le);
    w.z_le = t.optional_in_range("z_le", "m", -kMaxLength, kMaxLength).value_or(w.z_le);
    w.chord = t.in_range("chord", "m", kMinLength, kMaxLength);
    w.twist = t.optional_in_range("twist_deg", "degrees", -90.0, 90.0).value_or(0.0) * kRadPerDeg;
    t.reject_unknown_keys();
    sections.push_back(w);
  }
  return sections;
}

// A name that can stand in a CSV field and a file name: 1 to 64 letters, digits, '_' or '-'.
std::string plain_name(const TomlSection& s, std::string_view key, std::string_view what) {
  const std::optional<std::string> name = s.optional_string(key);
  if (!name) s.fail(key, "missing required key (expected the " + std::string(what) + "'s name)");
  const bool plain = !name->empty() && name->size() <= 64 &&
                     std::all_of(name->begin(), name->end(), [](unsigned char ch) { return std::isalnum(ch) || ch == '_' || ch == '-'; });
  if (!plain)
    s.fail(key, "expected 1 to 64 letters, digits, '_' or '-' (it names the " + std::string(what) + " in wings.csv), got \"" + *name + "\"");
  return *name;
}

// `parts = [{name, planform}, ...]`: the regions of the lattice whose loads are reported apart.
std::vector<WingPartSpec> parse_parts(const TomlSection& s) {
  std::vector<WingPartSpec> parts;
  for (const TomlSection& t : s.tables_or_empty("parts")) {
    WingPartSpec p;
    p.name = plain_name(t, "name", "part");
    for (const WingPartSpec& q : parts)
      if (q.name == p.name) t.fail("name", "a part named \"" + p.name + "\" is given twice");
    const std::optional<PlanformKind> planform = t.optional_choice("planform", kPlanformNames);
    if (!planform) t.fail("planform", "missing required key (expected moth_forewing or moth_hindwing)");
    p.planform = *planform;
    if (p.planform != PlanformKind::MothForewing && p.planform != PlanformKind::MothHindwing)
      t.fail("planform", "expected a planform with an outline of its own: moth_forewing or moth_hindwing");
    t.reject_unknown_keys();
    parts.push_back(std::move(p));
  }
  if (parts.size() == 1) s.fail("parts", "expected two or more parts (one part is the wing itself)");
  return parts;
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
  const std::filesystem::file_type type = std::filesystem::status(p, ec).type();
  if (type == std::filesystem::file_type::not_found) section.fail(key, "no such file '" + p.string() + "'");
  if (type != std::filesystem::file_type::regular) section.fail(key, "'" + p.string() + "' is not a regular file");
  return p.lexically_normal();
}

FlowSpec parse_flow_section(const TomlSection& s) {
  FlowSpec f;
  f.speed = speed_or_hover(s);
  f.speed_where = s.where("speed");
  f.reference_speed = s.optional_in_range("reference_speed", "m/s", kMinSpeed, kMaxSpeed).value_or(f.reference_speed);
  f.density = s.optional_in_range("density", "kg/m^3", kMinDensity, kMaxDensity).value_or(f.density);
  f.alpha = angle_below_right(s, "alpha_deg");
  f.beta = angle_below_right(s, "beta_deg");
  s.reject_unknown_keys();
  return f;
}

WingSpec parse_wing_section(const TomlSection& s, const std::filesystem::path& case_dir) {
  WingSpec w;
  w.symmetric = s.boolean_or("symmetric", w.symmetric);
  w.camber = parse_camber(s);
  w.parts = parse_parts(s);
  w.parts_where = s.where("parts");
  if (s.has("sections")) {
    for (const char* key : {"planform", "span", "chord", "model"})
      if (s.has(key)) s.fail(key, "the sections give the wing's shape; remove this key or the sections");
    w.sections.emplace(parse_sections(s), w.camber, s.where("sections"));
    s.reject_unknown_keys();
    return w;
  }
  w.planform = s.choice_or("planform", kPlanformNames, w.planform);
  if (w.planform == PlanformKind::Moth || w.moth_part()) {
    for (const char* key : {"span", "chord"})
      if (s.has(key)) s.fail(key, "the moth planform's size comes from its wing model; remove this key");
    if (w.planform == PlanformKind::Moth)
      w.model = s.has("model") ? resolve_input_path(s, "model", case_dir) : asset_path("moth/model.toml");
    else if (s.has("model"))
      s.fail("model", "the moth's fore and hind wing outlines are shipped with assets/moth; a wing model needs "
                      "planform = \"moth\"");
  } else {
    w.span = s.in_range("span", "m", kMinLength, kMaxLength);
    w.chord = s.in_range("chord", "m", kMinLength, kMaxLength);
  }
  s.reject_unknown_keys();
  return w;
}

CaseWing parse_wing_table(const TomlSection& s, const std::filesystem::path& case_dir) {
  CaseWing w;
  const std::string name = plain_name(s, "name", "wing");
  const std::optional<bool> left = s.optional_choice("side", kWingSideNames);
  Vec3 root = Vec3::Zero();
  if (s.has("root")) {
    const std::vector<double> xyz = s.numbers_or_empty("root", 3);
    if (xyz.size() != 3) s.fail("root", "expected [x, y, z] in m (body axes)");
    for (int k = 0; k < 3; ++k) {
      if (!(std::abs(xyz[k]) <= kMaxLength))
        s.fail("root", "expected coordinates in [" + format_number(-kMaxLength) + ", " + format_number(kMaxLength) + "] m, got " + format_number(xyz[k]));
      root[k] = xyz[k];
    }
  }
  if (auto motion = s.optional_table("motion")) w.motion = parse_motion_section(*motion, case_dir);
  w.wing = parse_wing_section(s, case_dir);
  w.wing.name = name;
  w.wing.root = root;
  w.wing.left = left.value_or(false);
  w.wing.where = s.where("name");
  if (w.wing.left && w.wing.symmetric) s.fail("side", "a symmetric wing has both sides; remove side or symmetric");
  return w;
}

LoadsSpec parse_loads_section(const TomlSection& s) {
  LoadsSpec l;
  l.model = s.choice_or("model", kLoadsModelNames, l.model);
  l.leading_edge = s.optional_choice("leading_edge", kLeadingEdgeNames);
  s.reject_unknown_keys();
  return l;
}

LatticeSpec parse_lattice_section(const TomlSection& s) {
  LatticeSpec l;
  l.n_chord = s.optional_count("chordwise", 1, kMaxPanelsPerSide).value_or(l.n_chord);
  l.n_span = s.optional_count("spanwise", 1, kMaxPanelsPerSide).value_or(l.n_span);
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
      m.frequency_hz = required_frequency(s);
      m.amplitude = s.in_range("amplitude", "m", 0.0, kMaxLength);
      m.phase = s.number_or("phase_deg", 0.0) * kRadPerDeg;
      break;
    case MotionKind::Pitch:
      m.frequency_hz = required_frequency(s);
      m.amplitude = s.in_range("amplitude_deg", "degrees", 0.0, 90.0) * kRadPerDeg;
      m.phase = s.number_or("phase_deg", 0.0) * kRadPerDeg;
      m.pivot_chord = s.optional_in_range("pivot_chord", "root chords from the leading edge", -10.0, 10.0).value_or(m.pivot_chord);
      break;
    case MotionKind::RootAngles:
      parse_root_angles(s, case_dir, m);
      if (auto profile = s.optional_table("twist_profile")) {
        if (!m.angles.twist) s.fail("twist_profile", "needs twist_deg, the tip twist the profile scales");
        m.twist_eta = profile->numbers_or_empty("eta");
        m.twist_fraction = profile->numbers_or_empty("fraction");
        if (const auto problem = twist_profile_problem(m.twist_eta, m.twist_fraction))
          profile->fail(problem->key, problem->what);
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
  r.wake_style = s.optional_choice("wake_style", kWakeStyleNames);
  const auto preset = s.optional_choice("camera", camera_preset_names());
  const auto azimuth = s.optional_number("azimuth_deg");
  const auto elevation = s.optional_number("elevation_deg");
  const auto distance = s.optional_in_range("distance", "times the distance that frames the wings and wake", 1e-3, 1e3);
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
  w.core_radius = s.optional_in_range("core_radius", "m", kMinLength, kMaxLength).value_or(w.core_radius);
  w.shed_fraction = s.optional_positive("shed_fraction", "fraction of U dt").value_or(w.shed_fraction);
  if (w.shed_fraction > 1.0)
    s.fail("shed_fraction", "expected a fraction of U dt in (0, 1], got " + format_number(w.shed_fraction));
  const bool particles = w.model == WakeModel::particles;
  for (const char* key : {"lattice_rows", "tree_theta", "particle_spacing", "particle_core", "removal_distance"})
    if (s.has(key) && !particles) s.fail(key, "needs model = \"particles\"");
  if (s.has("core_growth") && w.model == WakeModel::none) s.fail("core_growth", "needs a wake (model is \"none\")");
  w.lattice_rows = s.optional_count("lattice_rows", 1, kMaxSteps).value_or(w.lattice_rows);
  w.viscosity = s.optional_in_range("viscosity", "kinematic viscosity, m^2/s", 0.0, kMaxViscosity).value_or(w.viscosity);
  w.tree_theta = s.number_or("tree_theta", w.tree_theta);
  if (!(w.tree_theta > 0 && w.tree_theta <= 1))
    s.fail("tree_theta", "expected an opening angle in (0, 1], got " + format_number(w.tree_theta));
  w.particle_spacing = s.optional_in_range("particle_spacing", "m", kMinLength, kMaxLength).value_or(w.particle_spacing);
  w.particle_core = s.optional_in_range("particle_core", "m", kMinLength, kMaxLength).value_or(w.particle_core);
  w.removal_distance = s.optional_in_range("removal_distance", "m", kMinLength, kMaxLength).value_or(w.removal_distance);
  w.core_growth = s.boolean_or("core_growth", w.core_growth);
  s.reject_unknown_keys();
  return w;
}

TimeSpec parse_time_section(const TomlSection& s, const MotionSpec& motion) {
  TimeSpec t;
  const auto dt = s.optional_in_range("dt", "s", kMinStep, kMaxStep);
  const auto per_cycle = s.optional_count("steps_per_cycle", 1, kMaxSteps);
  const auto steps = s.optional_count("steps", 1, kMaxSteps);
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
