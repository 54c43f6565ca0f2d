// Case files that are wrong: each kind of mistake stops with one line naming the file, the line, the key
// and what was expected.
#include <gtest/gtest.h>

#include <cmath>

#include "core/case/case_run.hpp"
#include "core/case/case_spec.hpp"
#include "test_case_files.hpp"

namespace flapsim {
namespace {

using testing::input_error;
using testing::ScratchDir;

// Line numbers below count from the "[flow]" line as line 2.
const std::string kGood = R"(
[flow]
speed = 3.36
density = 1.225
[wing]
span = 0.0968
chord = 0.0184
symmetric = true
[lattice]
chordwise = 6
spanwise = 12
[motion]
kind = "heave"
frequency_hz = 22.2
amplitude = 0.01
[time]
dt = 9.127e-4
steps = 149
)";

// kGood with the first `from` replaced by `to`.
std::string with(const std::string& from, const std::string& to) {
  std::string s = kGood;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

std::string error_of(const std::string& text) {
  return input_error([&] { parse_case(text, "/cases/bad.toml"); });
}

// kGood with a structure and the given [coupling] keys.
std::string coupled(const std::string& keys) { return kGood + "[structure]\nmodel = \"moth\"\n[coupling]\n" + keys + "\n"; }

TEST(CaseErrors, TheGoodCaseParses) { EXPECT_NO_THROW(parse_case(kGood, "/cases/good.toml")); }

TEST(CaseErrors, UnknownKeySuggestsTheNearestValidOne) {
  EXPECT_EQ(error_of(with("density", "densty")),
            "/cases/bad.toml:4: [flow] unknown key 'densty' (did you mean 'density'?)");
  EXPECT_EQ(error_of(with("chordwise", "chordwize")),
            "/cases/bad.toml:10: [lattice] unknown key 'chordwize' (did you mean 'chordwise'?)");
  // Far from every valid key: the valid keys are listed.
  EXPECT_EQ(error_of(with("density = 1.225", "density = 1.225\nviscosity = 1.5e-5")),
            "/cases/bad.toml:5: [flow] unknown key 'viscosity'; expected one of 'alpha_deg', 'beta_deg', "
            "'density', 'reference_speed', 'speed'");
}

TEST(CaseErrors, MisspeltRequiredKeyIsNamedAsTheMisspelling) {
  EXPECT_EQ(error_of(with("speed", "sped")), "/cases/bad.toml:3: [flow] unknown key 'sped' (did you mean 'speed'?)");
}

TEST(CaseErrors, MisspeltSectionIsNamedBeforeItIsMissing) {
  EXPECT_EQ(error_of(with("[wing]", "[wings]")), "/cases/bad.toml:5: [wings]: unknown section (did you mean [wing]?)");
}

TEST(CaseErrors, MissingRequiredKeyOrSection) {
  EXPECT_EQ(error_of(with("chord = 0.0184\n", "")),
            "/cases/bad.toml:5: [wing] chord: missing required key (expected a number in [1e-06, 1000], m)");
  EXPECT_EQ(error_of(with("steps = 149", "")),
            "/cases/bad.toml:16: [time] steps: missing required key (expected steps, or cycles)");
  EXPECT_EQ(error_of(with("dt = 9.127e-4", "")),
            "/cases/bad.toml:16: [time] dt: missing required key (expected dt in s, or steps_per_cycle)");
  EXPECT_EQ(error_of(with("amplitude = 0.01", "")),
            "/cases/bad.toml:12: [motion] amplitude: missing required key (expected a number in [0, 1000], m)");
  EXPECT_EQ(error_of("[wing]\nspan = 1\nchord = 1\n[time]\ndt = 1\nsteps = 1\n"),
            "/cases/bad.toml: [flow]: missing required section");
}

TEST(CaseErrors, WrongType) {
  EXPECT_EQ(error_of(with("speed = 3.36", "speed = \"fast\"")),
            "/cases/bad.toml:3: [flow] speed: expected a number, got the string \"fast\"");
  EXPECT_EQ(error_of(with("chordwise = 6", "chordwise = 6.5")),
            "/cases/bad.toml:10: [lattice] chordwise: expected an integer, got the number 6.5");
  EXPECT_EQ(error_of(with("symmetric = true", "symmetric = 1")),
            "/cases/bad.toml:8: [wing] symmetric: expected true or false, got the integer 1");
  EXPECT_EQ(error_of(with("kind = \"heave\"", "kind = \"plunge\"")),
            "/cases/bad.toml:13: [motion] kind: expected one of 'fixed', 'heave', 'pitch', 'root_angles', got "
            "\"plunge\"");
  EXPECT_EQ(error_of(with("[flow]\nspeed = 3.36\ndensity = 1.225\n", "flow = 3\n")),
            "/cases/bad.toml:2: flow: expected a table, got the integer 3");
}

TEST(CaseErrors, ValuesOutsideTheirRange) {
  EXPECT_EQ(error_of(with("speed = 3.36", "speed = -1")),
            "/cases/bad.toml:3: [flow] speed: expected a number in [0, 10000] (m/s; 0: hover), got -1");
  EXPECT_EQ(error_of(with("density = 1.225", "density = 0")),
            "/cases/bad.toml:4: [flow] density: expected a number in [1e-06, 10000] (kg/m^3), got 0");
  EXPECT_EQ(error_of(with("dt = 9.127e-4", "dt = 0.0")),
            "/cases/bad.toml:17: [time] dt: expected a number in [1e-09, 1e+06] (s), got 0");
  EXPECT_EQ(error_of(with("steps = 149", "steps = 0")),
            "/cases/bad.toml:18: [time] steps: expected an integer in [1, 10000000], got 0");
  EXPECT_EQ(error_of(with("chordwise = 6", "chordwise = 0")),
            "/cases/bad.toml:10: [lattice] chordwise: expected an integer in [1, 1000], got 0");
  EXPECT_EQ(error_of(with("spanwise = 12", "spanwise = -3")),
            "/cases/bad.toml:11: [lattice] spanwise: expected an integer in [1, 1000], got -3");
  EXPECT_EQ(error_of(with("density = 1.225", "alpha_deg = 90")),
            "/cases/bad.toml:4: [flow] alpha_deg: expected an angle between -90 and 90 degrees, got 90");
  EXPECT_EQ(error_of(with("speed = 3.36", "speed = nan")),
            "/cases/bad.toml:3: [flow] speed: expected a finite number, got nan");
}

TEST(CaseErrors, WingSectionsAndCamber) {
  const std::string planform = "span = 0.0968\nchord = 0.0184\n";
  EXPECT_EQ(error_of(with(planform, "sections = [{y = 0.0, chord = 0.02}, {y = 0.03, chord = 0.01}, "
                                    "{y = 0.02, chord = 0.01}]\n")),
            "/cases/bad.toml:6: [wing] sections: section 3: y = 0.02 is not above the previous section's y = "
            "0.03: y increases strictly from the root");
  EXPECT_EQ(error_of(with(planform, "sections = [\n  {y = 0.0, chord = 0.02},\n  {y = 0.03, chord = 0.0},\n]\n")),
            "/cases/bad.toml:8: [wing.sections[2]] chord: expected a number in [1e-06, 1000] (m), got 0");
  EXPECT_EQ(error_of(with(planform, "sections = [{y = 0.0, chord = 0.02}, {y = 0.03, chord = -0.01}]\n")),
            "/cases/bad.toml:6: [wing.sections[2]] chord: expected a number in [1e-06, 1000] (m), got -0.01");
  EXPECT_EQ(error_of(with("chord = 0.0184\n", "chord = 0.0184\nsections = [{y = 0.0, chord = 0.02}, "
                                              "{y = 0.03, chord = 0.01}]\n")),
            "/cases/bad.toml:6: [wing] span: the sections give the wing's shape; remove this key or the sections");
  EXPECT_EQ(error_of(with(planform, "sections = [{y = 0.0, chord = 0.02, sweep = 3}, {y = 0.03, chord = 0.01}]\n")),
            "/cases/bad.toml:6: [wing.sections[1]] unknown key 'sweep'; expected one of 'chord', 'twist_deg', "
            "'x_le', 'y', 'z_le'");
  const std::string symmetric = "symmetric = true";
  EXPECT_EQ(error_of(with(symmetric, "symmetric = true\ncamber = \"naca24x2\"")),
            "/cases/bad.toml:9: [wing] camber: unknown camber 'naca24x2': expected a NACA 4-digit name such as "
            "\"naca2412\" or a table of (x/c, z/c)");
  EXPECT_EQ(error_of(with(symmetric, "symmetric = true\ncamber = {x_c = [0.0, 0.6, 0.5, 1.0], z_c = [0.0, 0.02, "
                                     "0.02, 0.0]}")),
            "/cases/bad.toml:9: [wing] camber: camber point 3 (0.5, 0.02): x/c must increase strictly along the "
            "table (previous x/c 0.6)");
  EXPECT_EQ(error_of(with(symmetric, "symmetric = true\ncamber = 2412")),
            "/cases/bad.toml:9: [wing] camber: expected a NACA 4-digit name (\"naca2412\") or a table {x_c = [...], "
            "z_c = [...]}");
}

TEST(CaseErrors, LoadsKeys) {
  EXPECT_EQ(error_of(with("[motion]", "[loads]\nmodel = \"kutta\"\n[motion]")),
            "/cases/bad.toml:13: [loads] model: expected one of 'pressure', 'vortex', got \"kutta\"");
  EXPECT_EQ(error_of(with("[motion]", "[loads]\nleading_edge = \"separated\"\n[motion]")),
            "/cases/bad.toml:13: [loads] leading_edge: expected one of 'attached', 'none', 'polhamus', got "
            "\"separated\"");
}

TEST(CaseErrors, HoverWithoutAScale) {
  const auto edit = [](std::string s, const std::string& from, const std::string& to) {
    return s.replace(s.find(from), from.size(), to);
  };
  const std::string hover = with("speed = 3.36", "speed = 0.0");
  const std::string fixed = edit(hover, "kind = \"heave\"\nfrequency_hz = 22.2\namplitude = 0.01\n", "kind = \"fixed\"\n");
  EXPECT_EQ(error_of(fixed), "/cases/bad.toml:3: [flow] speed: 0 (hover) needs a flapping wing, whose mean tip speed "
                             "scales the coefficients, or [flow] reference_speed");
  EXPECT_NO_THROW(parse_case(edit(fixed, "speed = 0.0", "speed = 0.0\nreference_speed = 2.0"), "/cases/good.toml"));
  // A periodic motion whose tip stays still (no heave): found once the wing is built.
  const std::string still = edit(hover, "amplitude = 0.01", "amplitude = 0.0");
  EXPECT_EQ(input_error([&] { CaseRun run(parse_case(still, "/cases/bad.toml")); }),
            "/cases/bad.toml:3: [flow] speed: 0 (hover), and the wing's tip does not move to scale the coefficients: "
            "give [flow] reference_speed");
}

// docs/case-format.md, Limits: a count is compared as written, before it becomes an int, and refused before
// anything is allocated; a physical quantity outside its range names its key and line, not the solver.
TEST(CaseErrors, CountsHaveUpperBounds) {
  EXPECT_EQ(error_of(with("chordwise = 6", "chordwise = 2147483648")),
            "/cases/bad.toml:10: [lattice] chordwise: expected an integer in [1, 1000], got 2147483648");
  EXPECT_EQ(error_of(with("chordwise = 6", "chordwise = 0x7fffffff")),
            "/cases/bad.toml:10: [lattice] chordwise: expected an integer in [1, 1000], got 2147483647");
  EXPECT_EQ(error_of(with("spanwise = 12", "spanwise = 1000000")),
            "/cases/bad.toml:11: [lattice] spanwise: expected an integer in [1, 1000], got 1000000");
  EXPECT_EQ(error_of(with("steps = 149", "steps = 9223372036854775807")),
            "/cases/bad.toml:18: [time] steps: expected an integer in [1, 10000000], got 9223372036854775807");
  EXPECT_EQ(error_of(coupled("spline_grid = 100000")),
            "/cases/bad.toml:22: [coupling] spline_grid: expected an integer in [2, 200], got 100000");
  EXPECT_EQ(error_of(kGood + "[structure]\nmodes = 5000\n"),
            "/cases/bad.toml:20: [structure] modes: expected an integer in [1, 100], got 5000");
}

TEST(CaseErrors, PhysicalQuantitiesHaveRanges) {
  EXPECT_EQ(error_of(with("span = 0.0968", "span = 1e300")),
            "/cases/bad.toml:6: [wing] span: expected a number in [1e-06, 1000] (m), got 1e+300");
  EXPECT_EQ(error_of(with("speed = 3.36", "speed = 1e-300")),
            "/cases/bad.toml:3: [flow] speed: expected 0 (hover) or a number in [1e-06, 10000] (m/s), got 1e-300");
  EXPECT_EQ(error_of(with("frequency_hz = 22.2", "frequency_hz = 1e300")),
            "/cases/bad.toml:14: [motion] frequency_hz: expected a number in [1e-06, 1e+06] (Hz), got 1e+300");
  EXPECT_EQ(error_of(with("dt = 9.127e-4", "dt = 1e-300")),
            "/cases/bad.toml:17: [time] dt: expected a number in [1e-09, 1e+06] (s), got 1e-300");
  EXPECT_EQ(error_of(kGood + "[wake]\ncore_radius = 1e30\n"),
            "/cases/bad.toml:20: [wake] core_radius: expected a number in [1e-06, 1000] (m), got 1e+30");
}

// [motion.twist_profile]: every station list is checked where it is written, the empty one too.
TEST(CaseErrors, TwistProfileNamesItsKeyAndLine) {
  const std::string flapping = with("kind = \"heave\"\nfrequency_hz = 22.2\namplitude = 0.01",
                                    "kind = \"root_angles\"\nfrequency_hz = 22.2\ntwist_deg = 5\n[motion.twist_profile]");
  const auto profile = [&](const std::string& keys) {
    std::string text = flapping;
    return error_of(text.replace(text.find("[time]"), 6, keys + "\n[time]"));
  };
  EXPECT_EQ(profile("eta = []\nfraction = []"),
            "/cases/bad.toml:17: [motion.twist_profile] eta: expected at least 2 stations (root to tip), got 0");
  EXPECT_EQ(profile("eta = [0, 1]\nfraction = [0]"),
            "/cases/bad.toml:18: [motion.twist_profile] fraction: expected 2 fractions (one per station), got 1");
  EXPECT_EQ(profile("eta = [0, 0.7, 0.5]\nfraction = [0, 1, 1]"),
            "/cases/bad.toml:17: [motion.twist_profile] eta: expected strictly increasing stations (entry 3)");
  EXPECT_EQ(profile("eta = [0, 1.5]\nfraction = [0, 1]"),
            "/cases/bad.toml:17: [motion.twist_profile] eta: expected stations in [0, 1] (entry 2)");
}

// A path that is not a regular file is named for what it is, not as missing.
TEST(CaseErrors, DeviceOrDirectoryGivenAsAFile) {
  EXPECT_EQ(input_error([] { load_case("/dev/null"); }), "/dev/null: a character device, not a file (expected a text file)");
  EXPECT_EQ(input_error([] { load_case("/tmp"); }), "/tmp: a directory, not a file (expected a text file)");
  EXPECT_EQ(input_error([] { load_case("/nonexistent/case.toml"); }), "/nonexistent/case.toml: no such file");
  EXPECT_EQ(error_of(with("span = 0.0968\nchord = 0.0184", "planform = \"moth\"\nmodel = \"/dev/zero\"")),
            "/cases/bad.toml:7: [wing] model: '/dev/zero' is not a regular file");
}

TEST(CaseErrors, ConflictingKeys) {
  EXPECT_EQ(error_of(with("dt = 9.127e-4", "dt = 9.127e-4\nsteps_per_cycle = 50")),
            "/cases/bad.toml:18: [time] steps_per_cycle: give either dt or steps_per_cycle, not both");
  EXPECT_EQ(error_of(with("steps = 149", "steps = 149\ncycles = 3")),
            "/cases/bad.toml:19: [time] cycles: give either steps or cycles, not both");
}

TEST(CaseErrors, SymmetricPairWithSideslip) {
  EXPECT_EQ(error_of(with("density = 1.225", "beta_deg = 3")),
            "/cases/bad.toml:4: [flow] beta_deg: a mirror-symmetric pair needs zero sideslip ([wing] symmetric = true)");
}

TEST(CaseErrors, CycleKeysNeedAPeriodicMotion) {
  const std::string fixed = with("kind = \"heave\"\nfrequency_hz = 22.2\namplitude = 0.01", "kind = \"fixed\"");
  std::string text = fixed;
  text.replace(text.find("dt = 9.127e-4"), 13, "steps_per_cycle = 10");
  EXPECT_EQ(error_of(text), "/cases/bad.toml:15: [time] steps_per_cycle: needs a periodic motion; a fixed wing has no cycle");
}

TEST(CaseErrors, KeyOfAnotherMotionKind) {
  EXPECT_EQ(error_of(with("amplitude = 0.01", "amplitude_deg = 5")),
            "/cases/bad.toml:15: [motion] unknown key 'amplitude_deg' (did you mean 'amplitude'?)");
}

TEST(CaseErrors, TomlSyntax) {
  const std::string m = error_of(with("speed = 3.36", "speed = = 3"));
  EXPECT_EQ(m.rfind("/cases/bad.toml:3: TOML syntax: ", 0), 0u) << m;
}

TEST(CaseErrors, StructureSectionIsReadByItsOwnParser) {
  EXPECT_EQ(error_of(kGood + "[structure]\nskin = \"paper\"\n"),
            "/cases/bad.toml:20: [structure] skin: expected one of 'membrane', 'plate', got \"paper\"");
}

TEST(CaseErrors, CouplingNeedsAStructure) {
  EXPECT_EQ(error_of(kGood + "[coupling]\ntolerance = 0.01\n"),
            "/cases/bad.toml:19: coupling: needs a [structure] section: the wing's finite-element model");
}


TEST(CaseErrors, CouplingKeys) {
  EXPECT_EQ(error_of(coupled("wing = \"floppy\"")),
            "/cases/bad.toml:22: [coupling] wing: expected one of 'forced', 'free', got \"floppy\"");
  EXPECT_EQ(error_of(coupled("spline = \"cubic\"")),
            "/cases/bad.toml:22: [coupling] spline: expected one of 'finite', 'infinite', got \"cubic\"");
  EXPECT_EQ(error_of(coupled("relaxation = 1.5")),
            "/cases/bad.toml:22: [coupling] relaxation: expected a factor in (0, 1], got 1.5");
  EXPECT_EQ(error_of(coupled("max_iterations = 0")),
            "/cases/bad.toml:22: [coupling] max_iterations: expected an integer in [1, 1000], got 0");
  EXPECT_EQ(error_of(coupled("tolerance = -0.01")),
            "/cases/bad.toml:22: [coupling] tolerance: expected a number in [1e-15, 1] (a relative force increment), got -0.01");
  EXPECT_EQ(error_of(coupled("on_nonconvergence = \"retry\"")),
            "/cases/bad.toml:22: [coupling] on_nonconvergence: expected one of 'continue', 'stop', got \"retry\"");
  EXPECT_EQ(error_of(coupled("structure = \"elastic\"")),
            "/cases/bad.toml:22: [coupling] structure: expected one of 'quasi_static', 'dynamic', got \"elastic\"");
  EXPECT_EQ(error_of(coupled("damping_ratio = 1.2")),
            "/cases/bad.toml:22: [coupling] damping_ratio: expected a ratio in [0, 1), got 1.2");
}

// docs/case-format.md, [coupling]: the defaults, and the deflection rate on by default for a dynamic structure.
TEST(CaseErrors, CouplingDefaults) {
  const CouplingOptions none = parse_case(coupled(""), "/cases/good.toml").coupling;
  EXPECT_EQ(none.condition, WingCondition::Forced);
  EXPECT_EQ(none.response, StructuralResponse::QuasiStatic);
  EXPECT_FALSE(none.deflection_rate);
  EXPECT_DOUBLE_EQ(none.tolerance, 0.01);
  EXPECT_EQ(none.max_iterations, 30);
  const CouplingOptions dynamic = parse_case(coupled("structure = \"dynamic\""), "/cases/good.toml").coupling;
  EXPECT_TRUE(dynamic.deflection_rate);
  EXPECT_DOUBLE_EQ(dynamic.damping_ratio, 0.02);
  EXPECT_FALSE(parse_case(coupled("structure = \"dynamic\"\ndeflection_rate = false"), "/cases/good.toml").coupling.deflection_rate);
}

TEST(CaseErrors, RenderKeys) {
  EXPECT_EQ(error_of(kGood + "[render]\ncamera = \"below\"\n"),
            "/cases/bad.toml:20: [render] camera: expected one of 'iso', 'front_underside', 'top', 'side', 'front', "
            "got \"below\"");
  EXPECT_EQ(error_of(kGood + "[render]\nfield = \"pressure\"\n"),
            "/cases/bad.toml:20: [render] field: expected one of 'delta_cp', 'circulation', 'deflection', 'none', "
            "got \"pressure\"");
  EXPECT_EQ(error_of(kGood + "[render]\nelevation_deg = 95\n"),
            "/cases/bad.toml:20: [render] elevation_deg: expected an angle in [-90, 90] deg, got 95");
  EXPECT_EQ(error_of(kGood + "[render]\ndistance = 0\n"),
            "/cases/bad.toml:20: [render] distance: expected a number in [0.001, 1000] (times the distance that frames "
            "the wings and wake), got 0");
  EXPECT_EQ(error_of(kGood + "[render]\nazimuth = 10\n"),
            "/cases/bad.toml:20: [render] unknown key 'azimuth'; expected one of 'azimuth_deg', 'camera', 'distance', "
            "'elevation_deg', 'field', 'wake_style'");
  EXPECT_EQ(error_of(kGood + "[render]\nwake_style = \"ribbons\"\n"),
            "/cases/bad.toml:20: [render] wake_style: expected one of 'lines', 'surfaces', got \"ribbons\"");
}

// docs/case-format.md, [render]: nothing set without the section; the keys over the preset's orbit.
TEST(CaseErrors, RenderDefaultsAndOverrides) {
  const RenderSpec none = parse_case(kGood, "/cases/good.toml").render;
  EXPECT_FALSE(none.field);
  EXPECT_FALSE(none.wake_style);
  EXPECT_FALSE(none.camera);
  const RenderSpec r = parse_case(kGood + "[render]\nfield = \"circulation\"\ncamera = \"front_underside\"\n"
                                          "elevation_deg = -45\ndistance = 1.5\nwake_style = \"surfaces\"\n",
                                  "/cases/good.toml").render;
  EXPECT_EQ(r.field, WingField::Circulation);
  EXPECT_EQ(r.wake_style, WakeStyle::Surfaces);
  ASSERT_TRUE(r.camera);
  EXPECT_DOUBLE_EQ(r.camera->azimuth, 25 * M_PI / 180);  // the preset's (docs/rendering.md)
  EXPECT_DOUBLE_EQ(r.camera->elevation, -45 * M_PI / 180);
  EXPECT_DOUBLE_EQ(r.camera->distance, 1.5);
  // An angle alone starts from the default preset, iso (40, 25).
  const RenderSpec angle = parse_case(kGood + "[render]\nazimuth_deg = 90\n", "/cases/good.toml").render;
  ASSERT_TRUE(angle.camera);
  EXPECT_DOUBLE_EQ(angle.camera->azimuth, M_PI / 2);
  EXPECT_DOUBLE_EQ(angle.camera->elevation, 25 * M_PI / 180);
}

// docs/case-format.md, [wake]: the particle wake's keys, their ranges and the model they need.
TEST(CaseErrors, ParticleWakeKeys) {
  const std::string particles = kGood + "[wake]\nmodel = \"particles\"\n";
  EXPECT_EQ(error_of(particles + "viscosity = -1e-5\n"),
            "/cases/bad.toml:21: [wake] viscosity: expected a number in [0, 1] (kinematic viscosity, m^2/s), got "
            "-1e-05");
  for (const char* theta : {"0", "1.5", "-0.5"})
    EXPECT_EQ(error_of(particles + "tree_theta = " + theta + "\n"),
              std::string("/cases/bad.toml:21: [wake] tree_theta: expected an opening angle in (0, 1], got ") + theta);
  EXPECT_EQ(error_of(particles + "lattice_rows = 0\n"),
            "/cases/bad.toml:21: [wake] lattice_rows: expected an integer in [1, 10000000], got 0");
  EXPECT_EQ(error_of(particles + "particle_core = 0\n"),
            "/cases/bad.toml:21: [wake] particle_core: expected a number in [1e-06, 1000] (m), got 0");
  EXPECT_EQ(error_of(kGood + "[wake]\nmodel = \"free\"\nlattice_rows = 3\n"),
            "/cases/bad.toml:21: [wake] lattice_rows: needs model = \"particles\"");
  EXPECT_EQ(error_of(kGood + "[wake]\nmodel = \"none\"\ncore_growth = true\n"),
            "/cases/bad.toml:21: [wake] core_growth: needs a wake (model is \"none\")");
}

TEST(CaseErrors, ParticleWakeDefaultsAndValues) {
  const WakeSpec none = parse_case(kGood, "/cases/good.toml").wake;
  const AeroConfig defaults;  // the case's defaults are the solver's
  EXPECT_EQ(none.lattice_rows, defaults.lattice_rows);
  EXPECT_EQ(none.viscosity, defaults.viscosity);
  EXPECT_EQ(none.tree_theta, defaults.tree_theta);
  EXPECT_EQ(none.core_growth, defaults.core_growth);
  const WakeSpec w = parse_case(kGood + "[wake]\nmodel = \"particles\"\nlattice_rows = 2\nviscosity = 0\n"
                                        "tree_theta = 1\nparticle_spacing = 0.002\nparticle_core = 0.004\n"
                                        "removal_distance = 0.3\ncore_growth = true\n",
                                "/cases/good.toml").wake;
  EXPECT_EQ(w.model, WakeModel::particles);
  EXPECT_EQ(w.lattice_rows, 2);
  EXPECT_EQ(w.viscosity, 0.0);
  EXPECT_EQ(w.tree_theta, 1.0);
  EXPECT_EQ(w.particle_spacing, 0.002);
  EXPECT_EQ(w.particle_core, 0.004);
  EXPECT_EQ(w.removal_distance, 0.3);
  EXPECT_TRUE(w.core_growth);
}

TEST(CaseErrors, FreeWingNeedsARootDrive) {
  EXPECT_EQ(error_of(coupled("wing = \"free\"")),
            "/cases/bad.toml:22: [coupling] wing: a free wing is driven at the root: [motion] kind must be \"root_angles\"");
}

// Root angles from files.
class KinematicsErrors : public ::testing::Test {
 protected:
  std::string run(const std::string& motion_keys) {
    const auto path = dir.write("case.toml", "[flow]\nspeed = 1\n[wing]\nspan = 1\nchord = 0.2\n[motion]\n"
                                             "kind = \"root_angles\"\n" +
                                                 motion_keys + "\n[time]\ndt = 0.001\nsteps = 10\n");
    return input_error([&] { load_case(path); });
  }
  std::string csv(const std::string& rows) { return dir.write("k.csv", "t_over_T,psi_deg,theta_deg,phi_deg\n" + rows).string(); }
  ScratchDir dir;
};

std::string even_rows(int n) {
  std::string rows;
  for (int i = 0; i < n; ++i) rows += std::to_string(i / double(n)) + ",0,0," + std::to_string(i) + "\n";
  return rows;
}

TEST_F(KinematicsErrors, CsvWithTimeGoingBack) {
  const std::string rows = "0,0,0,0\n0.1,0,0,1\n0.2,0,0,2\n0.15,0,0,3\n0.3,0,0,4\n0.4,0,0,5\n0.5,0,0,6\n"
                           "0.6,0,0,7\n0.7,0,0,8\n0.8,0,0,9\n0.9,0,0,9\n";
  const std::string file = csv(rows);
  EXPECT_EQ(run("frequency_hz = 20\ncsv = \"k.csv\""),
            file + ":5: t_over_T: expected strictly increasing values, got 0.15 after 0.2");
}

TEST_F(KinematicsErrors, CsvWithAGap) {
  const std::string file = csv("0,0,0,0\n0.1,0,0,1\n0.2,0,0,2\n0.5,0,0,3\n0.6,0,0,4\n0.7,0,0,5\n0.8,0,0,6\n0.9,0,0,7\n");
  EXPECT_EQ(run("frequency_hz = 20\ncsv = \"k.csv\""),
            file + ":5: t_over_T: gap of 0.3 of the period before this row (at most 1/8 allowed)");
}

TEST_F(KinematicsErrors, CsvWithAGapRoundThePeriodBoundary) {
  const std::string file = csv("0.1,0,0,0\n0.2,0,0,1\n0.3,0,0,2\n0.4,0,0,3\n0.5,0,0,4\n0.6,0,0,5\n0.7,0,0,6\n0.8,0,0,7\n");
  EXPECT_EQ(run("frequency_hz = 20\ncsv = \"k.csv\""),
            file + ":9: t_over_T: gap of 0.3 of the period from this last row round to the first (at most 1/8 allowed)");
}

TEST_F(KinematicsErrors, CsvWithTimeOutsideOnePeriod) {
  const std::string file = csv(even_rows(8) + "1.0,0,0,0\n");
  EXPECT_EQ(run("frequency_hz = 20\ncsv = \"k.csv\""), file + ":10: t_over_T: expected a value in [0, 1), got 1");
}

TEST_F(KinematicsErrors, CsvWithABadNumberOrAMissingColumn) {
  std::string file = csv("0,0,0,x\n0.125,0,0,1\n0.25,0,0,2\n0.375,0,0,3\n0.5,0,0,4\n0.625,0,0,5\n0.75,0,0,6\n0.875,0,0,7\n");
  EXPECT_EQ(run("frequency_hz = 20\ncsv = \"k.csv\""), file + ":2: column 'phi_deg': expected a number, got 'x'");
  dir.write("k.csv", "t_over_T,psi_deg,phi_deg\n0,0,0\n");
  EXPECT_EQ(run("frequency_hz = 20\ncsv = \"k.csv\""), file + ":1: missing column 'theta_deg'");
}

TEST_F(KinematicsErrors, CsvNeedsTheFrequency) {
  csv(even_rows(8));
  EXPECT_EQ(run("csv = \"k.csv\""), (dir.path() / "case.toml").string() +
                                        ":6: [motion] frequency_hz: missing required key (expected a number in [1e-06, 1e+06], Hz)");
}

TEST_F(KinematicsErrors, PeriodOfTheFileDoesNotMatchTheCase) {
  dir.write("k.toml", "frequency_hz = 22.2\n[phi_deg]\nsin = [50]\n");
  EXPECT_EQ(run("frequency_hz = 25\nfile = \"k.toml\""),
            (dir.path() / "case.toml").string() +
                ":8: [motion] frequency_hz: expected the kinematics file's 22.2 Hz (k.toml), got 25; leave the key "
                "out to use the file's");
}

TEST_F(KinematicsErrors, BadKinematicsFile) {
  const std::string file = dir.write("k.toml", "frequency_hz = 22.2\n[phi_deg]\nsine = [50]\n").string();
  EXPECT_EQ(run("file = \"k.toml\""), file + ":3: [phi_deg] unknown key 'sine' (did you mean 'sin'?)");
  dir.write("k.toml", "[phi_deg]\nsin = [50]\n");
  EXPECT_EQ(run("file = \"k.toml\""), file + ":1: frequency_hz: missing required key (expected a number in [1e-06, 1e+06], Hz)");
  dir.write("k.toml", "frequency_hz = 22.2\n[phi_deg]\nsin = [50, \"a\"]\n");
  EXPECT_EQ(run("file = \"k.toml\""),
            file + ":3: [phi_deg] sin: expected an array of finite numbers, item 2 is the string \"a\"");
}

TEST_F(KinematicsErrors, AnglesGivenTwice) {
  dir.write("k.toml", "frequency_hz = 22.2\n[phi_deg]\nsin = [50]\n[twist_deg]\nmean = 3\n");
  const std::string case_file = (dir.path() / "case.toml").string();
  EXPECT_EQ(run("file = \"k.toml\"\n[motion.phi_deg]\nsin = [40]"),
            case_file + ":9: [motion] phi_deg: the angles come from 'file'; remove this key or that file");
  EXPECT_EQ(run("file = \"k.toml\"\ntwist_deg = 2"),
            case_file + ":9: [motion] twist_deg: the kinematics file already gives the twist; remove this key or "
                        "the file's twist");
  csv(even_rows(8));
  EXPECT_EQ(run("frequency_hz = 20\nfile = \"k.toml\"\ncsv = \"k.csv\""),
            case_file + ":10: [motion] csv: give either 'file' or 'csv', not both");
}

TEST_F(KinematicsErrors, MissingFile) {
  EXPECT_EQ(run("file = \"nope.toml\""),
            (dir.path() / "case.toml").string() + ":8: [motion] file: no such file '" +
                (dir.path() / "nope.toml").string() + "'");
}

}  // namespace
}  // namespace flapsim
