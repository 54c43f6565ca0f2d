// The unsteady vortex-lattice solver (Katz & Plotkin 2001, sec. 13.12): vortex rings on each wing's lattice,
// zero normal flow at the control points, the trailing-edge ring shed every step, a none / prescribed /
// free wake, and loads from the unsteady Bernoulli equation or the Kutta-Joukowski theorem with a
// leading-edge treatment (attached, none, Polhamus). docs/aero.md has the method.
//
// A step is two calls. solve() finds the circulation at the step's time for given lattice shapes and
// changes no state, so a coupled (free-wing) iteration can call it repeatedly with new deflections.
// commit() then sheds the trailing-edge row of the last solve, convects the wake and records the loads.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include <Eigen/Dense>

#include "core/aero/aero_config.hpp"
#include "core/aero/biot_savart.hpp"
#include "core/aero/loads.hpp"
#include "core/aero/particles/particle_wake.hpp"
#include "core/aero/snapshot.hpp"
#include "core/kinematics/wing_pose.hpp"

namespace flapsim {

// One wing's lattice shape for a solve, in its own axes {a}.
struct WingShape {
  std::vector<Vec3> corners;          // panel corners, (n_chord+1) x (n_span+1), m
  std::vector<Vec3> corner_velocity;  // their velocity relative to {a} (deformation rate), m/s
};

struct WingSolution {
  WingPose pose;                              // {a} in {i} at the solve's time
  Lattice lattice;                            // in {i}; ring_corners' last row is the shed row
  std::vector<Vec3> corner_velocity;          // (n_chord+1) x (n_span+1), material velocity in {i}, m/s
  std::vector<Vec3> ring_corner_velocity;     // (n_chord+1) x (n_span+1), of points fixed to the wing there
  std::vector<Vec3> control_point_velocity;   // (n_chord x n_span), material velocity in {i}, m/s
  std::vector<Vec3> induced_velocity;         // (n_chord x n_span) at control points, from the wakes and the
                                              // other wings' (and images') bound rings, m/s
  std::vector<double> circulation;            // (n_chord x n_span), m^2/s
  std::vector<double> delta_p;                // (n_chord x n_span), p_lower - p_upper, Pa: the unsteady
                                              // Bernoulli jump, whatever the loads model
  std::vector<double> delta_cp;               // (n_chord x n_span)
  std::vector<Vec3> panel_force;              // (n_chord x n_span), N, in {i}: the loads model's force with
                                              // the leading-edge treatment (pressure: delta_p * area * normal)
  std::vector<Vec3> force_point;              // (n_chord x n_span): where panel_force acts (the midpoint of
                                              // the ring's leading, bound segment), in {i}
  std::vector<Vec3> panel_suction;            // (n_chord x n_span), N, in {i}: the in-plane part of each
                                              // ring's spanwise-segment Kutta-Joukowski force (vortex_loads.hpp)
  std::vector<Vec3> strip_suction;            // (n_span), N, in {i}: each chordwise strip's leading-edge
                                              // suction, attached flow. Both empty when the loads need no
                                              // suction (pressure model, leading edge none)
  std::vector<Vec3> force_point_velocity;     // (n_chord x n_span), m/s, in {i}
  WingLoads loads;
  std::vector<WingLoads> part_loads;          // (n_parts of AeroWing::parts): each part's share of loads
};

struct AeroSolution {
  double time = 0;
  int step = 0;
  std::vector<WingSolution> wings;  // the real wings (images follow by reflection, see snapshot())
  std::vector<WingLoads> image_loads;  // symmetric: the images' loads, in wing order
  std::vector<std::vector<WingLoads>> image_part_loads;  // symmetric: the images' part loads, in wing order
  TotalLoads totals;
  bool refactorized = false;        // whether this solve rebuilt and factorized the influence matrix
};

// One committed step of the history.
struct StepRecord {
  double time = 0;
  int step = 0;
  TotalLoads totals;
};

// The state of a particle wake (wake model particles) after the last commit.
struct ParticleWakeSummary {
  int particles = 0;
  Vec3 total_vorticity = Vec3::Zero();   // sum alpha, m^3/s
  Vec3 vorticity_drift = Vec3::Zero();   // sum alpha minus what creation added and removal took away: the
                                         // change by stretching (and tree error), m^3/s
  Vec3 linear_impulse = Vec3::Zero();    // 1/2 sum x x alpha of the particles, m^4/s
  long long pair_evaluations = 0;        // of the tree sums so far: particle or segment and target
  long long cell_evaluations = 0;        // multipole and target
};

class AeroSolver {
 public:
  // Checks the configuration (InputError naming the key) and preallocates the wake for config.steps.
  explicit AeroSolver(AeroConfig config);

  const AeroConfig& config() const { return config_; }
  int wing_count() const { return static_cast<int>(config_.wings.size()); }
  int step() const { return step_; }      // steps committed; the next solve is this step
  double time() const;                    // time of the next solve: start_time + step() * dt
  double reference_speed() const { return u_ref_; }
  double reference_area() const { return s_ref_; }

  // The motion's own shape (undeformed lattice plus twist) of wing `w` at time t.
  void motion_shape(int w, double t, WingShape& out) const;

  // Solves at time() with the motions' shapes, or with the given shapes (one per wing, in {a}).
  // No state change; throws NumericalError (naming the step) on a singular influence matrix or a
  // non-finite circulation.
  const AeroSolution& solve();
  const AeroSolution& solve(std::span<const WingShape> shapes);
  const AeroSolution& last_solution() const { return solution_; }

  // Commits the last solve of this step: records it (into `snapshot` too, if given: the state the solve
  // saw, before the wake moves), sheds the trailing-edge row and convects the wake. Throws NumericalError
  // on a wake blow-up, leaving the state as it was before the call (results so far kept).
  void commit(AeroSnapshot* snapshot = nullptr);

  // The state of the last solve (wings, circulation, Delta Cp, wake as the solve saw it, loads).
  void snapshot(AeroSnapshot& out) const;

  const std::vector<StepRecord>& history() const { return history_; }
  // Work done by the wings on the air between t0 and t1 (trapezoidal rule over committed steps), J.
  double work(double t0, double t1) const;

  long long factorizations() const { return factorizations_; }
  long long biot_savart_evaluations() const { return biot_savart_.evaluations(); }

  // The Rankine core radius of the wake segments on wake line `line` (0: the shed row, then older) at the
  // time of the next solve, m: the bound core on the shed row, the wake core behind it, grown with the
  // line's age t = line * dt as r_c^2 = r_0^2 + 4 a nu t with core_growth (Squire 1965, after Lamb-Oseen).
  // A streamwise segment between lines l and l + 1 takes the age (l + 1/2) dt.
  double wake_line_core_radius(double line) const;

  // The particle wake's particles (none unless the wake model is particles) and its summary.
  const ParticleField& particles() const;
  ParticleWakeSummary particle_summary() const;

 private:
  // One wing's bound rings and wake as one vortex sheet (biot_savart.hpp): node rows 0..n_chord are the
  // bound ring corners (row n_chord the shed row), then the wake rows from newest to oldest.
  struct Sheet {
    int n_chord = 0, n_span = 0;
    int wake_rows = 0;      // wake rings behind the shed row
    int capacity_rows = 0;  // ring rows the arrays hold: n_chord + steps (wake model none: n_chord)
    std::vector<double> x, y, z;  // nodes, (capacity_rows + 1) x (n_span + 1) + padding, in {i}
    std::vector<double> gamma;    // ring strengths, capacity_rows x n_span: bound rows, then wake rows
    // Segment strengths / (4 pi) of the views the sums use: the bound rings alone; the bound rings and the
    // shed row (wake row 0) together, with the bound core; the shed row alone; the older wake rows, with
    // the wake core. Where two views share a line each carries its own rings' part.
    std::vector<double> span_bound, stream_bound, span_near, stream_near, span_shed, stream_shed, span_far, stream_far;
    std::vector<double> span_core2_far, stream_core2_far;  // core_growth: the far view's cut-offs^2, per segment
  };

  void place_wing(int w, const WingShape& shape, double t);
  void update_strengths(int w);  // the views' segment strengths from the sheet's ring strengths
  void add_far_wake_view(int w);  // to views_: the older wake rows (if any)
  void add_sheet_views(int w);    // to views_: the whole sheet, as the near and the far views
  void add_particle_velocity(std::span<const Vec3> points, std::span<Vec3> out);  // particle wake: its share
  double particle_rates();           // particle wake: rates from particles and lattice; the largest speed
  void make_particles(int w);         // particle wake: the oldest lattice row of wing w becomes particles
  void remove_far_particles();
  bool same_relative_geometry() const;
  void build_influence_matrix();
  void compute_loads();
  bool root_joined(int w) const;
  double potential_jump_rate(int w, int i, int j) const;
  void kutta_joukowski_loads();  // panel forces of the vortex model and the suction
  void fill_snapshot(AeroSnapshot& out) const;
  SheetView view(int w, int first_row, int rows, const std::vector<double>& span, const std::vector<double>& stream,
                 double core_radius) const;

  AeroConfig config_;
  double u_ref_ = 0, s_ref_ = 0;
  Vec3 v_inf_ = Vec3::Zero();
  int step_ = 0;
  int unknowns_ = 0;
  std::vector<int> offset_;            // first unknown of each wing
  std::vector<Sheet> sheets_;
  BiotSavart biot_savart_;

  Eigen::MatrixXd influence_;          // (unknowns x unknowns)
  std::vector<std::vector<double>> segment_scratch_;  // per thread: one wing's bound segments at a target
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  bool factorized_ = false;
  std::vector<Vec3> factorized_geometry_;  // all lattices in wing 0's {a} when last factorized
  std::vector<Vec3> geometry_;             // the same for the current solve
  long long factorizations_ = 0;

  Eigen::VectorXd rhs_, gamma_;
  std::vector<Vec3> targets_, velocities_;  // scratch for Biot-Savart calls
  std::vector<SheetView> views_;            // scratch: the sheets a call sees
  std::vector<WingShape> motion_shapes_;    // scratch for solve() without shapes
  mutable std::vector<PointMotion> shape_scratch_;
  std::vector<double> previous_gamma_;      // committed circulation of the last step, all unknowns
  std::vector<double> older_gamma_;         // and of the step before
  AeroSolution solution_;
  bool solved_ = false;
  std::vector<StepRecord> history_;

  // Wake model particles.
  std::unique_ptr<ParticleWake> particle_wake_;
  std::vector<std::vector<double>> last_converted_;  // per wing: ring strengths of the row last made particles,
                                                     // which the lattice's oldest line still carries (n_span)
  std::vector<double> particle_spacing_, particle_core_;  // per wing, m
  SegmentSet lattice_segments_;                        // scratch: the lattice as the particles see it
};

}  // namespace flapsim
