// What an unsteady vortex-lattice run needs: the wings (lattice in {a} and motion), the freestream, the air,
// the time step and the wake model. docs/aero.md describes the method; docs/conventions.md the frames.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/common/enum_names.hpp"
#include "core/common/types.hpp"
#include "core/geometry/lattice.hpp"
#include "core/geometry/lattice_parts.hpp"
#include "core/kinematics/motion.hpp"

namespace flapsim {

enum class WakeModel {
  none,        // no wake rings at all: each step sees only the bound rings (their trailing-edge segments
               // included), so the loads are the quasi-steady bound circulation plus the dGamma/dt term
  prescribed,  // wake nodes move with the freestream
  free,        // wake nodes move with the local velocity: freestream + bound and wake vorticity (roll-up)
  particles,   // the newest lattice_rows wake rows a free lattice, older rows vortex particles (docs/aero.md)
};
inline constexpr EnumNames<WakeModel, 4> kWakeModelNames{{{"none", WakeModel::none},
                                                          {"prescribed", WakeModel::prescribed},
                                                          {"free", WakeModel::free},
                                                          {"particles", WakeModel::particles}}};
inline const char* wake_model_name(WakeModel model) { return name_of(kWakeModelNames, model); }

// How the wings' forces are computed (docs/aero.md, Loads).
enum class LoadsModel {
  pressure,  // the paper's: unsteady Bernoulli pressure jump times area along each panel's normal (no suction)
  vortex,    // Kutta-Joukowski force on every bound segment plus the unsteady term: carries the leading-edge
             // suction and the induced drag
};
inline constexpr EnumNames<LoadsModel, 2> kLoadsModelNames{
    {{"pressure", LoadsModel::pressure}, {"vortex", LoadsModel::vortex}}};
inline const char* loads_model_name(LoadsModel model) { return name_of(kLoadsModelNames, model); }

// What the leading edge does with its suction, the in-plane Kutta-Joukowski force of each chordwise strip.
enum class LeadingEdge {
  attached,  // full suction (attached flow around the edge)
  none,      // no suction: the force stays normal to the panels
  polhamus,  // the suction turned normal to the surface: the vortex lift of a separated leading edge
             // (Polhamus 1966, NASA TN D-3767)
};
inline constexpr EnumNames<LeadingEdge, 3> kLeadingEdgeNames{
    {{"attached", LeadingEdge::attached}, {"none", LeadingEdge::none}, {"polhamus", LeadingEdge::polhamus}}};
inline const char* leading_edge_name(LeadingEdge edge) { return name_of(kLeadingEdgeNames, edge); }

// Air velocity far from the wings in {i} (docs/conventions.md): U (cos a cos b, -sin b, sin a cos b).
struct Freestream {
  double speed = 0;  // U, m/s
  double alpha = 0;  // angle of attack, rad
  double beta = 0;   // sideslip, rad
  Vec3 velocity() const;
};

struct AeroWing {
  std::string name;
  Lattice lattice;                       // undeformed, in wing axes {a}
  std::shared_ptr<const Motion> motion;  // pose of {a} in {i} and the shape change (twist) in {a}
  bool mirrored = false;                 // the lattice is a right wing's mirror image (a left wing): its rings
                                         // wind the other way, so its ring strengths and Delta Cp have the
                                         // opposite sign; snapshots give them in the right wing's sense
  WingParts parts;                       // regions whose loads are reported apart; empty: the wing is one
};
std::string wing_label(const AeroWing& wing, int index);  // for messages: "wing 2 'hind'" (index from 0)

struct AeroConfig {
  std::vector<AeroWing> wings;  // the right wings; interacting in one flow
  bool symmetric = false;       // each wing has a mirror image (y -> -y) in the flow; needs beta = 0
  bool root_joined = true;      // symmetric: the root chord (j = 0 edge) of each wing hinged on the mirror
                                // plane (y = 0) is shared with its image, so the spanwise pressure term sees
                                // the image's circulation there (not a free edge)
  Freestream freestream;
  double density = 1.225;       // kg/m^3
  double dt = 0;                // time step, s
  int steps = 0;                // steps the run will commit (the wake is preallocated for them)
  double start_time = 0;        // time of step 0, s
  WakeModel wake = WakeModel::free;
  double shed_fraction = 0.25;  // newest shed vortex at shed_fraction * U_ref * dt behind the trailing edge,
                                // along the last panel's chord (Katz & Plotkin 13.12: 0.2-0.3)
  double core_radius = 0;       // Rankine cut-off radius of the bound rings and the shed row, m; 0: the
                                // smallest default_core_radius() of the wings
  double wake_core_radius = 0;  // of the older wake rows, m; 0: the smallest default_wake_core_radius() of
                                // the wings, never below core_radius
  double reference_speed = 0;   // U_ref for Delta Cp, coefficients, the shedding distance and the blow-up
                                // check; 0: |V_inf|. Needed in hover (no freestream): mean_tip_speed()
  double reference_area = 0;    // S for coefficients, m^2; 0: planform area of all wings and images
  double blowup_speed_ratio = 100;  // induced speed above this times U_ref at a wake node: NumericalError
  LoadsModel loads = LoadsModel::pressure;
  std::optional<LeadingEdge> leading_edge;  // empty: the model's own (pressure: none, vortex: attached)

  // The vortex-particle wake (wake = particles) and the viscous cores; docs/aero.md, "Vortex particles".
  int lattice_rows = 4;         // wake ring rows (the newest, shed row included) kept as a free lattice, >= 1;
                                // each older row becomes particles
  double viscosity = 1.5e-5;    // kinematic, m^2/s (air; 0: inviscid): the particles' core spreading and
                                // the lattice wake's core growth
  double tree_theta = 0.5;      // opening angle of the tree code, (0, 1]: a cell of radius b at distance d is
                                // summed by its multipoles when b < theta d (velocity error 6e-4 at 0.5)
  double particle_spacing = 0;  // distance between the particles a wake segment becomes (its length over the
                                // spacing, rounded, at least one), m; 0: the wing's median panel's shorter
                                // mid-line, each wing its own
  double particle_core = 0;     // core radius sigma of a new particle, m; 0: 1.5 times its particle spacing
  double particle_removal_distance = 0;  // particles farther than this from every wing and image are
                                         // removed, m; 0: one span (twice the largest distance of a lattice
                                         // corner from its wing's root hinge); infinity: none are
  bool core_growth = false;     // lattice wake cores grow with age (Squire): r_c^2 = r_0^2 + 4 a nu t_age
  double core_growth_factor = 1.25643;  // a: Lamb-Oseen's, whose swirl peaks at r = 1.12091 sqrt(4 nu t)
};

// The default core radius for a lattice: a quarter of its shortest panel mid-line (chordwise or spanwise),
// so every control point lies outside every core of its own undeformed lattice (docs/aero.md).
double default_core_radius(const Lattice& wing);
// The default for the wake: a quarter of the median panel's shorter mid-line. On lattices whose panels
// shrink towards a pointed tip (the moth) the smallest panel is much smaller than the typical one, and a
// wake vortex passing a control point needs a core of the typical panel's size (docs/aero.md).
double default_wake_core_radius(const Lattice& wing);
// The default particle spacing: the median panel's shorter mid-line.
double default_particle_spacing(const Lattice& wing);
// The default removal distance of the particle wake: one span, twice the largest distance of a corner of
// a wing's lattice from its root hinge (the origin of its {a}).
double default_particle_removal_distance(const std::vector<AeroWing>& wings);

}  // namespace flapsim
