// The description of one run as read from a CASE.toml (docs/case-format.md): plain structs with defaults,
// SI units and radians (the file's degrees are converted at the edge). load_case() fills and validates
// every field, so whatever consumes a CaseSpec can trust it.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/aero/aero_config.hpp"
#include "core/common/enum_names.hpp"
#include "core/coupling/coupling_options.hpp"
#include "core/geometry/camber_line.hpp"
#include "core/geometry/lattice.hpp"
#include "core/geometry/wing_sections.hpp"
#include "core/kinematics/motion.hpp"
#include "core/output/view_spec.hpp"
#include "core/structure/structure_options.hpp"

namespace flapsim {

// [flow]: the freestream, V_inf = U (cos a cos b, -sin b, sin a cos b) in {i} (docs/conventions.md).
struct FlowSpec {
  double speed = 0.0;      // U, m/s (required; 0: hover)
  double density = 1.225;  // rho, kg/m^3
  double alpha = 0.0;      // angle of attack, rad
  double beta = 0.0;       // sideslip, rad
  double reference_speed = 0.0;  // U_ref of the coefficients, m/s; 0: U, or in hover the first wing's mean
                                 // tip speed (core/aero/reference_speed.hpp)
  std::string speed_where;       // "<file>:<line>: [flow] speed", for messages found once the wing is built
};

// moth: the combined fore and hind wing of assets/moth; moth_forewing, moth_hindwing: its two parts, split
// along the forewing's anal margin (assets/moth/README.md, Fore and hind wings).
enum class PlanformKind { Rectangle, Ellipse, Moth, MothForewing, MothHindwing };
inline constexpr EnumNames<PlanformKind, 5> kPlanformNames{{{"rectangle", PlanformKind::Rectangle},
                                                            {"ellipse", PlanformKind::Ellipse},
                                                            {"moth", PlanformKind::Moth},
                                                            {"moth_forewing", PlanformKind::MothForewing},
                                                            {"moth_hindwing", PlanformKind::MothHindwing}}};

// One entry of `parts`: a named region of the wing's lattice whose loads are reported apart.
struct WingPartSpec {
  std::string name;                      // in wings.csv and summary.json, in place of the wing's
  PlanformKind planform = PlanformKind::MothForewing;  // an outline of its own: moth_forewing or moth_hindwing
};

// [wing]: a named planform, or sections (taper, sweep, dihedral, twist) that replace it; either with a camber line.
struct WingSpec {
  // A [[wing]] table's own keys (docs/case-format.md, Several wings); the single [wing] is "right" at the origin.
  std::string name = "right";    // `name`: unique among the case's wings
  Vec3 root = Vec3::Zero();      // `root`: the root hinge in body axes, m
  bool left = false;             // `side = "left"`: the mirror image (y -> -y) of the right wing the keys describe
  std::string where;             // "<file>:<line>: [wing[n]] name", for the checks made once the wings are placed
  PlanformKind planform = PlanformKind::Rectangle;
  double span = 0.0;             // m: tip to tip of the pair when symmetric, else root to tip of the one wing
  double chord = 0.0;            // root chord, m (rectangle, ellipse)
  bool symmetric = false;        // a mirrored left wing too (y -> -y of the right wing)
  std::filesystem::path model;   // the wing model's model.toml (moth)

  bool moth_part() const { return planform == PlanformKind::MothForewing || planform == PlanformKind::MothHindwing; }
  std::optional<SectionedWing> sections;  // `sections`, with the camber line; replaces planform, span, chord
  CamberLine camber;             // `camber` (flat by default); a sectioned wing holds its own
  std::vector<WingPartSpec> parts;  // `parts`: the lattice's panels split among them; empty: the wing is one
  std::string parts_where;          // "<file>:<line>: [wing] parts", for the check of the panels

  int wings() const { return symmetric ? 2 : 1; }
  double semispan() const { return symmetric ? 0.5 * span : span; }  // root to tip of one wing (not sections)
};

// [loads]: how the forces are computed (core/aero/aero_config.hpp, docs/aero.md).
struct LoadsSpec {
  LoadsModel model = LoadsModel::pressure;
  std::optional<LeadingEdge> leading_edge;  // empty: the model's own (pressure: none, vortex: attached)
};

enum class MotionKind { Fixed, Heave, Pitch, RootAngles };
inline constexpr EnumNames<MotionKind, 4> kMotionKindNames{{{"fixed", MotionKind::Fixed},
                                                            {"heave", MotionKind::Heave},
                                                            {"pitch", MotionKind::Pitch},
                                                            {"root_angles", MotionKind::RootAngles}}};

// [motion]
//   fixed:       the wing held still; the angle of attack is [flow] alpha.
//   heave:       z_i displacement h(t) = amplitude sin(2 pi f t + phase).
//   pitch:       theta(t) = amplitude sin(2 pi f t + phase) about the spanwise axis at chord fraction
//                pivot_chord of the root chord (0: leading edge).
//   root_angles: psi, theta, phi about the root hinge (the origin of {a}) and the twist, from inline
//                Fourier series, a kinematics file or a CSV table.
struct MotionSpec {
  MotionKind kind = MotionKind::Fixed;
  double frequency_hz = 0.0;  // f (every kind but fixed)
  double amplitude = 0.0;     // heave: m; pitch: rad
  double phase = 0.0;         // rad
  double pivot_chord = 0.0;   // pitch
  RootAngleSignals angles;    // root_angles
  std::filesystem::path source;  // the kinematics file or CSV the angles came from (empty: inline)
  // Twist along the span: tau(y, t) = twist(t) g(y / semispan); g linear unless tabulated here
  // ([motion.twist_profile] eta, fraction; piecewise linear).
  std::vector<double> twist_eta;       // stations y / semispan, strictly increasing in [0, 1]
  std::vector<double> twist_fraction;  // g at twist_eta

  bool periodic() const { return kind != MotionKind::Fixed; }
  double period() const { return 1.0 / frequency_hz; }  // s; periodic kinds only
};

// [wake]
struct WakeSpec {
  WakeModel model = WakeModel::free;  // core/aero/aero_config.hpp
  double core_radius = 0.0;   // vortex core radius of the wake behind the shed row, m; 0: the default
                              // (AeroConfig::wake_core_radius; the bound rings keep their own default)
  double shed_fraction = 0.25;  // newest shed vortex this fraction of U dt behind the trailing edge (Katz & Plotkin)
  // The particle wake and the viscous cores; each defaults to AeroConfig's (core/aero/aero_config.hpp).
  int lattice_rows = 4;            // model = "particles": wake rows kept as a free lattice, >= 1
  double viscosity = 1.5e-5;       // kinematic, m^2/s, >= 0: particle core spreading, the lattice's core growth
  double tree_theta = 0.5;         // model = "particles": opening angle of the tree code, (0, 1]
  double particle_spacing = 0.0;   // model = "particles", m; 0: the median panel's shorter mid-line
  double particle_core = 0.0;      // model = "particles": a new particle's sigma, m; 0: 1.5 spacings
  double removal_distance = 0.0;   // model = "particles": particles this far from every wing go, m; 0: one span
  bool core_growth = false;        // the lattice wake's cores grow with age (Squire)
};

// [time], resolved: dt from `dt` or the period / `steps_per_cycle`, steps from `steps` or `cycles`.
// Step k solves at t = k dt, k = 0 .. steps - 1 (step 0: the impulsive start).
struct TimeSpec {
  double dt = 0.0;  // s
  int steps = 0;    // `cycles` = c gives round(c T / dt) + 1, the last step at t = c T
};
// The most steps a run may have, from the case or the command line: a bound on what a run preallocates
// (the wake grows one row a step).
inline constexpr int kMaxSteps = 10'000'000;

// [render]: how `flapsim render` and `flapsim view` show the case where their options do not say otherwise.
struct RenderSpec {
  std::optional<WingField> field;     // `field`
  std::optional<WakeStyle> wake_style;  // `wake_style`
  std::optional<CameraOrbit> camera;  // `camera` preset (default "iso"), then `azimuth_deg`,
                                      // `elevation_deg` and `distance` over it; unset if none is given
};

// One wing and its motion: [wing] with [motion], or one [[wing]] table with its [wing.motion].
struct CaseWing {
  WingSpec wing;
  MotionSpec motion;
};

struct CaseSpec {
  std::string name;            // `name`, or the file's stem
  std::filesystem::path file;  // the CASE.toml read
  FlowSpec flow;
  WingSpec wing;        // the only wing, or the first [[wing]] table
  LatticeSpec lattice;  // [lattice]: panels per wing, every wing alike
  LoadsSpec loads;
  MotionSpec motion;    // `wing`'s; [time] cycles and steps_per_cycle, hover and wing_beat.csv follow it
  std::vector<CaseWing> more_wings;  // the [[wing]] tables after the first, in file order: each sees every
                                     // other wing and wake; all symmetric or all one-sided
  WakeSpec wake;
  TimeSpec time;
  std::optional<StructureOptions> structure;  // [structure] (core/structure/structure_options.hpp), if given
  CouplingOptions coupling;                   // [coupling]; needs [structure] (core/coupling/coupling_options.hpp)
  RenderSpec render;                          // [render]

  int wing_count() const { return 1 + static_cast<int>(more_wings.size()); }  // not counting mirror images
};

// Reads and validates a case (core/case/input/case_parser.cpp). Throws InputError "<file>:<line>: [section]
// key: <what was expected>" for the first problem found: syntax, unknown key (with the nearest valid one),
// missing key, wrong type, value out of range, conflicting keys, a bad kinematics file.
CaseSpec load_case(const std::filesystem::path& case_toml);
// The same from text, as if read from `file` (relative paths resolve against file's directory).
CaseSpec parse_case(std::string_view text, const std::filesystem::path& file);

}  // namespace flapsim
