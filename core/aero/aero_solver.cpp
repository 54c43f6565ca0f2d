#include "core/aero/aero_solver.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/aero/vortex_loads.hpp"
#include "core/common/errors.hpp"
#include "core/common/format.hpp"
#include "core/kinematics/frames.hpp"

namespace flapsim {
namespace {

const Mat3 kMirror = mirror_y();
constexpr double kInv4Pi = 0.25 / M_PI;
// A new particle's core over its spacing. Overlapping cores make a smooth sheet; 1.5 also keeps the cores'
// turnover slow against the step: a particle of strength Gamma h turns its neighbours at about
// Gamma h / ((2 pi)^(3/2) sigma^3) per second, 0.2 / dt for the moth and the peer case, where cores of one
// spacing (0.6 / dt) let the wake blow up within five wing beats (docs/aero.md).
constexpr double kParticleOverlap = 1.5;

// Bilinear blend of a quantity given at the corners of panel (i, j) at chordwise fraction u, mid-span.
template <class T>
T panel_blend(const std::vector<T>& f, const Lattice& l, int i, int j, double u) {
  return 0.5 * ((1 - u) * (f[l.node(i, j)] + f[l.node(i, j + 1)]) + u * (f[l.node(i + 1, j)] + f[l.node(i + 1, j + 1)]));
}

}  // namespace

std::string wing_label(const AeroWing& w, int index) {
  return "wing " + std::to_string(index + 1) + (w.name.empty() ? "" : " '" + w.name + "'");
}

Vec3 Freestream::velocity() const {
  return speed * Vec3(std::cos(alpha) * std::cos(beta), -std::sin(beta), std::sin(alpha) * std::cos(beta));
}

namespace {
// The shorter of each panel's two mid-lines (chordwise, spanwise), (n_chord x n_span).
std::vector<double> shorter_midlines(const Lattice& l) {
  std::vector<double> out;
  out.reserve(l.panels());
  for (int i = 0; i < l.n_chord; ++i)
    for (int j = 0; j < l.n_span; ++j) {
      const Vec3 chordwise = l.corners[l.node(i + 1, j)] + l.corners[l.node(i + 1, j + 1)] - l.corners[l.node(i, j)] -
                             l.corners[l.node(i, j + 1)];
      const Vec3 spanwise = l.corners[l.node(i, j + 1)] + l.corners[l.node(i + 1, j + 1)] - l.corners[l.node(i, j)] -
                            l.corners[l.node(i + 1, j)];
      out.push_back(0.5 * std::min(chordwise.norm(), spanwise.norm()));
    }
  return out;
}
}  // namespace

double default_core_radius(const Lattice& l) {
  const std::vector<double> m = shorter_midlines(l);
  return 0.25 * *std::min_element(m.begin(), m.end());
}

double default_particle_spacing(const Lattice& l) {
  std::vector<double> m = shorter_midlines(l);
  std::nth_element(m.begin(), m.begin() + m.size() / 2, m.end());
  return m[m.size() / 2];
}

double default_wake_core_radius(const Lattice& l) { return 0.25 * default_particle_spacing(l); }

double default_particle_removal_distance(const std::vector<AeroWing>& wings) {
  double reach = 0;
  for (const AeroWing& w : wings)
    for (const Vec3& c : w.lattice.corners) reach = std::max(reach, c.norm());
  return 2 * reach;
}

namespace {
// Whether the loads need the Kutta-Joukowski forces of the bound segments (and so the suction).
bool needs_segment_forces(const AeroConfig& c) {
  return c.loads == LoadsModel::vortex || c.leading_edge.value_or(LeadingEdge::none) != LeadingEdge::none;
}

// The configuration with its wings checked and its defaults filled in: core radius 0 means the smallest
// default of the wings.
AeroConfig with_defaults(AeroConfig c) {
  if (c.wings.empty()) throw InputError("[aero] wings", 0, "expected at least one wing");
  for (std::size_t w = 0; w < c.wings.size(); ++w) {
    const AeroWing& wing = c.wings[w];
    const Lattice& l = wing.lattice;
    if (!wing.motion) throw InputError("[aero] " + wing_label(wing, static_cast<int>(w)), 0, "has no motion");
    if (l.n_chord < 1 || l.n_span < 1 || static_cast<int>(l.corners.size()) != (l.n_chord + 1) * (l.n_span + 1))
      throw InputError("[aero] " + wing_label(wing, static_cast<int>(w)), 0, "lattice is empty or inconsistent");
  }
  if (c.core_radius == 0) {
    c.core_radius = std::numeric_limits<double>::infinity();
    for (const AeroWing& w : c.wings) c.core_radius = std::min(c.core_radius, default_core_radius(w.lattice));
  }
  if (c.wake_core_radius == 0) {
    c.wake_core_radius = std::numeric_limits<double>::infinity();
    for (const AeroWing& w : c.wings) c.wake_core_radius = std::min(c.wake_core_radius, default_wake_core_radius(w.lattice));
    c.wake_core_radius = std::max(c.wake_core_radius, c.core_radius);
  }
  if (!c.leading_edge) c.leading_edge = c.loads == LoadsModel::vortex ? LeadingEdge::attached : LeadingEdge::none;
  if (c.particle_removal_distance == 0) c.particle_removal_distance = default_particle_removal_distance(c.wings);
  return c;
}
}  // namespace

AeroSolver::AeroSolver(AeroConfig config)
    : config_(with_defaults(std::move(config))) {
  const AeroConfig& c = config_;
  if (!(c.dt > 0)) throw InputError("[aero] dt", 0, "expected a positive time step");
  if (c.steps < 1) throw InputError("[aero] steps", 0, "expected at least one step");
  if (!(c.density > 0)) throw InputError("[aero] density", 0, "expected a positive air density");
  if (!(c.core_radius > 0 && std::isfinite(c.core_radius)))
    throw InputError("[aero] core_radius", 0, "expected a positive vortex core radius (0: the default)");
  if (!(c.wake_core_radius > 0 && std::isfinite(c.wake_core_radius)))
    throw InputError("[aero] wake_core_radius", 0, "expected a positive vortex core radius (0: the default)");
  if (!(c.shed_fraction > 0 && c.shed_fraction <= 1))
    throw InputError("[aero] shed_fraction", 0, "expected a fraction in (0, 1]");
  if (c.lattice_rows < 1) throw InputError("[aero] lattice_rows", 0, "expected at least 1 lattice row");
  if (!(c.viscosity >= 0 && std::isfinite(c.viscosity)))
    throw InputError("[aero] viscosity", 0, "expected a kinematic viscosity >= 0 (m^2/s)");
  if (!(c.tree_theta > 0 && c.tree_theta <= 1))
    throw InputError("[aero] tree_theta", 0, "expected an opening angle in (0, 1]");
  for (const auto& [value, key] : {std::pair{c.particle_spacing, "particle_spacing"}, std::pair{c.particle_core, "particle_core"}})
    if (!(value >= 0 && std::isfinite(value)))
      throw InputError(std::string("[aero] ") + key, 0, "expected a length >= 0 (0: the default)");
  if (!(c.particle_removal_distance > 0))
    throw InputError("[aero] particle_removal_distance", 0, "expected a positive distance (0: the default; infinity: keep all)");
  if (!(c.core_growth_factor > 0 && std::isfinite(c.core_growth_factor)))
    throw InputError("[aero] core_growth_factor", 0, "expected a positive factor");
  v_inf_ = c.freestream.velocity();
  u_ref_ = c.reference_speed > 0 ? c.reference_speed : v_inf_.norm();
  if (!(u_ref_ > 0))
    throw InputError("[aero] reference_speed", 0, "expected a positive reference speed (needed without freestream)");
  if (c.symmetric && std::abs(v_inf_.y()) > 1e-12 * u_ref_)
    throw InputError("[aero] symmetric", 0, "a mirror-symmetric run needs zero sideslip");

  const int n_wings = wing_count();
  double area = 0;
  int max_nodes = 0, max_cols = 0, wake_nodes = 0, bound_segments = 0, max_bound_segments = 0;
  offset_.resize(n_wings);
  sheets_.resize(n_wings);
  solution_.wings.resize(n_wings);
  motion_shapes_.resize(n_wings);
  for (int w = 0; w < n_wings; ++w) {
    const Lattice& l = c.wings[w].lattice;
    const WingParts& parts = c.wings[w].parts;
    const auto part_count = static_cast<int>(parts.names.size());
    if (!parts.empty() && (parts.of_panel.size() != l.areas.size() ||
                           std::any_of(parts.of_panel.begin(), parts.of_panel.end(),
                                       [&](int k) { return k < 0 || k >= part_count; })))
      throw InputError("[aero] wings", 0, wing_label(c.wings[w], w) + ": expected a part of 0 to " +
                                              std::to_string(part_count - 1) + " for each of its " +
                                              std::to_string(l.panels()) + " panels");
    for (double a : l.areas) area += a;
    offset_[w] = unknowns_;
    unknowns_ += l.panels();

    Sheet& s = sheets_[w];
    s.n_chord = l.n_chord;
    s.n_span = l.n_span;
    s.capacity_rows = l.n_chord + (c.wake == WakeModel::none        ? 0
                                   : c.wake == WakeModel::particles ? std::min(c.lattice_rows + 1, c.steps)
                                                                    : c.steps);
    const int nodes = (s.capacity_rows + 1) * (l.n_span + 1), padded = nodes + kernel_padding(l.n_span);
    for (auto* v : {&s.x, &s.y, &s.z, &s.span_bound, &s.stream_bound, &s.span_near, &s.stream_near, &s.span_shed,
                    &s.stream_shed, &s.span_far, &s.stream_far})
      v->assign(padded, 0.0);
    if (c.core_growth)
      for (auto* v : {&s.span_core2_far, &s.stream_core2_far}) v->assign(padded, 0.0);
    s.gamma.assign(s.capacity_rows * l.n_span, 0.0);
    max_nodes = std::max(max_nodes, nodes);
    max_cols = std::max(max_cols, l.n_span);
    wake_nodes += (s.capacity_rows - l.n_chord + 1) * (l.n_span + 1);
    const int segments = (l.n_chord + 1) * l.n_span + l.n_chord * (l.n_span + 1);
    bound_segments += segments;
    max_bound_segments = std::max(max_bound_segments, segments);

    WingSolution& ws = solution_.wings[w];
    ws.lattice = l;
    const int np = l.panels();
    for (auto* v : {&ws.control_point_velocity, &ws.induced_velocity, &ws.panel_force, &ws.force_point,
                    &ws.force_point_velocity})
      v->assign(np, Vec3::Zero());
    for (auto* v : {&ws.circulation, &ws.delta_p, &ws.delta_cp}) v->assign(np, 0.0);
    if (needs_segment_forces(c)) {
      ws.panel_suction.assign(np, Vec3::Zero());
      ws.strip_suction.assign(l.n_span, Vec3::Zero());
    }
    ws.corner_velocity.assign(l.corners.size(), Vec3::Zero());
    ws.ring_corner_velocity.assign(l.corners.size(), Vec3::Zero());
  }
  s_ref_ = c.reference_area > 0 ? c.reference_area : area * (c.symmetric ? 2 : 1);
  if (c.symmetric) {
    solution_.image_loads.resize(n_wings);
    solution_.image_part_loads.resize(n_wings);
  }

  influence_.resize(unknowns_, unknowns_);
  rhs_.resize(unknowns_);
  gamma_.resize(unknowns_);
  previous_gamma_.assign(unknowns_, 0.0);
  older_gamma_.assign(unknowns_, 0.0);
  const int max_targets = std::max({unknowns_, wake_nodes, needs_segment_forces(c) ? bound_segments : 0});
  targets_.reserve(max_targets);
  velocities_.reserve(max_targets);
  views_.reserve(2 * n_wings);  // up to two views a wing
  history_.reserve(c.steps);
  biot_savart_.reserve(max_nodes, max_cols);
  segment_scratch_.assign(omp_get_max_threads(), std::vector<double>(max_bound_segments));
  if (c.wake == WakeModel::particles) {
    particle_wake_ = std::make_unique<ParticleWake>(ParticleWakeSettings{c.tree_theta, c.viscosity, c.symmetric});
    for (int w = 0; w < n_wings; ++w) {
      last_converted_.emplace_back(c.wings[w].lattice.n_span, 0.0);
      particle_spacing_.push_back(c.particle_spacing > 0 ? c.particle_spacing : default_particle_spacing(c.wings[w].lattice));
      particle_core_.push_back(c.particle_core > 0 ? c.particle_core : kParticleOverlap * particle_spacing_.back());
    }
  }
}

double AeroSolver::time() const { return config_.start_time + step_ * config_.dt; }

void AeroSolver::motion_shape(int w, double t, WingShape& out) const {
  const Lattice& l = config_.wings[w].lattice;
  shape_scratch_.resize(l.corners.size());
  config_.wings[w].motion->shape(l.corners, t, shape_scratch_);
  out.corners.resize(l.corners.size());
  out.corner_velocity.resize(l.corners.size());
  for (std::size_t k = 0; k < l.corners.size(); ++k) {
    out.corners[k] = shape_scratch_[k].position;
    out.corner_velocity[k] = shape_scratch_[k].velocity;
  }
}

const AeroSolution& AeroSolver::solve() {
  for (int w = 0; w < wing_count(); ++w) motion_shape(w, time(), motion_shapes_[w]);
  return solve(motion_shapes_);
}

// Puts wing w at time t with the given shape: lattice and velocities in {i}, bound nodes of its sheet.
void AeroSolver::place_wing(int w, const WingShape& shape, double t) {
  const AeroWing& wing = config_.wings[w];
  WingSolution& ws = solution_.wings[w];
  Lattice& l = ws.lattice;
  if (shape.corners.size() != l.corners.size() || shape.corner_velocity.size() != l.corners.size())
    throw InputError("[aero] " + wing_label(wing, w), 0,
                     "shape has " + std::to_string(shape.corners.size()) + " corners, expected " +
                         std::to_string(l.corners.size()));
  ws.pose = wing.motion->pose(t);
  const WingPose& p = ws.pose;
  for (std::size_t k = 0; k < l.corners.size(); ++k) {
    const Vec3 r = p.T_ia * shape.corners[k];
    l.corners[k] = p.origin + r;
    ws.corner_velocity[k] = p.velocity + p.omega.cross(r) + p.T_ia * shape.corner_velocity[k];
  }
  update_lattice_geometry(l);
  // The shed row: shed_fraction * U_ref * dt behind the trailing edge (Katz & Plotkin 13.12), along the
  // last panel's chord seen in the section plane (its component along y_a removed, so a curved or swept
  // trailing edge sheds downstream, a twisted one along its section), as points fixed to the wing.
  const int nc = l.n_chord, ns = l.n_span;
  const double shed = config_.shed_fraction * u_ref_ * config_.dt;
  const Vec3 y_a = p.T_ia * Vec3::UnitY();
  for (int j = 0; j <= ns; ++j) {
    const int te = l.node(nc, j), before = l.node(nc - 1, j);
    const Vec3 last = l.corners[te] - l.corners[before];
    const Vec3 along = last - last.dot(y_a) * y_a;
    const double length = along.norm();
    if (length > 1e-9 * last.norm() && length > 0) {
      const Vec3 offset = (shed / length) * along;
      l.ring_corners[te] = l.corners[te] + offset;
      // Moving with the wing (omega x offset) and, to first order, with the last panel's deformation rate.
      const Vec3 deformation = ws.corner_velocity[te] - ws.corner_velocity[before] - p.omega.cross(last);
      ws.ring_corner_velocity[te] = ws.corner_velocity[te] + p.omega.cross(offset) +
                                    (shed / length) * (deformation - deformation.dot(y_a) * y_a);
    } else {  // a pointed tip (no chord): shed along the wing's x axis
      const Vec3 offset = shed * (p.T_ia * Vec3::UnitX());
      l.ring_corners[te] = l.corners[te] + offset;
      ws.ring_corner_velocity[te] = ws.corner_velocity[te] + p.omega.cross(offset);
    }
    for (int i = 0; i < nc; ++i)
      ws.ring_corner_velocity[l.node(i, j)] =
          0.75 * ws.corner_velocity[l.node(i, j)] + 0.25 * ws.corner_velocity[l.node(i + 1, j)];
  }
  for (int i = 0; i < nc; ++i)
    for (int j = 0; j < ns; ++j) {
      const int q = l.panel(i, j);
      ws.control_point_velocity[q] = panel_blend(ws.corner_velocity, l, i, j, 0.75);
      ws.force_point[q] = 0.5 * (l.ring_corners[l.node(i, j)] + l.ring_corners[l.node(i, j + 1)]);
      ws.force_point_velocity[q] = 0.5 * (ws.ring_corner_velocity[l.node(i, j)] + ws.ring_corner_velocity[l.node(i, j + 1)]);
    }
  Sheet& s = sheets_[w];
  for (std::size_t k = 0; k < l.ring_corners.size(); ++k) {
    s.x[k] = l.ring_corners[k].x();
    s.y[k] = l.ring_corners[k].y();
    s.z[k] = l.ring_corners[k].z();
  }
}

// Whether the lattices (and images) sit as they did at the last factorization, seen from wing 0's axes.
bool AeroSolver::same_relative_geometry() const {
  if (!factorized_ || geometry_.size() != factorized_geometry_.size()) return false;
  double scale = 0, diff = 0;
  for (std::size_t k = 0; k < geometry_.size(); ++k) {
    scale = std::max(scale, geometry_[k].cwiseAbs().maxCoeff());
    diff = std::max(diff, (geometry_[k] - factorized_geometry_[k]).cwiseAbs().maxCoeff());
  }
  return diff <= 1e-12 * scale;
}

SheetView AeroSolver::view(int w, int first_row, int rows, const std::vector<double>& span,
                           const std::vector<double>& stream, double core_radius) const {
  const Sheet& s = sheets_[w];
  const int offset = first_row * (s.n_span + 1);
  return {rows,        s.n_span,      s.x.data() + offset, s.y.data() + offset, s.z.data() + offset,
          span.data(), stream.data(), core_radius};
}

double AeroSolver::wake_line_core_radius(double line) const {
  const AeroConfig& c = config_;
  if (line <= 0) return c.core_radius;
  if (!c.core_growth) return c.wake_core_radius;
  return std::sqrt(c.wake_core_radius * c.wake_core_radius + 4 * c.core_growth_factor * c.viscosity * line * c.dt);
}

void AeroSolver::update_strengths(int w) {
  Sheet& s = sheets_[w];
  const std::span<const double> g(s.gamma);
  const int bound = s.n_chord * s.n_span, ns = s.n_span, shed = std::min(s.wake_rows, 1);
  sheet_segment_strengths(g.first(bound), s.n_chord, ns, s.span_bound, s.stream_bound);
  sheet_segment_strengths(g.first(bound + shed * ns), s.n_chord + shed, ns, s.span_near, s.stream_near);
  sheet_segment_strengths(g.subspan(bound, shed * ns), shed, ns, s.span_shed, s.stream_shed);
  const int far = std::max(s.wake_rows - 1, 0);
  sheet_segment_strengths(g.subspan(bound + shed * ns, far * ns), far, ns, s.span_far, s.stream_far);
  if (config_.core_growth)  // far view line l is wake line l + 1
    for (int r = 0; r <= far; ++r)
      for (int j = 0; j <= ns; ++j) {
        const int k = r * (ns + 1) + j;
        s.span_core2_far[k] = std::pow(wake_line_core_radius(r + 1), 2);
        if (r < far) s.stream_core2_far[k] = std::pow(wake_line_core_radius(r + 1.5), 2);
      }
  if (particle_wake_ && s.wake_rows > 0) {
    // The lattice's oldest line is also the leading side of the row made particles last (make_particles).
    const int cols1 = ns + 1;
    for (int j = 0; j < ns; ++j) {
      const double behind = kInv4Pi * last_converted_[w][j];
      if (s.wake_rows >= 2) {
        s.span_far[far * cols1 + j] += behind;
      } else {
        s.span_near[(s.n_chord + 1) * cols1 + j] += behind;
        s.span_shed[cols1 + j] += behind;
      }
    }
  }
}

void AeroSolver::add_far_wake_view(int w) {
  const Sheet& s = sheets_[w];
  if (s.wake_rows <= 1) return;
  views_.push_back(view(w, s.n_chord + 1, s.wake_rows - 1, s.span_far, s.stream_far, config_.wake_core_radius));
  if (config_.core_growth) {
    views_.back().span_core2 = s.span_core2_far.data();
    views_.back().stream_core2 = s.stream_core2_far.data();
  }
}

void AeroSolver::add_sheet_views(int w) {
  const Sheet& s = sheets_[w];
  views_.push_back(view(w, 0, s.n_chord + std::min(s.wake_rows, 1), s.span_near, s.stream_near, config_.core_radius));
  add_far_wake_view(w);
}

// Influence matrix: normal velocity at every control point induced by every bound ring of unit strength
// (images included), then its LU factorization. Each segment is evaluated once per control point and
// shared by the (up to) two rings on either side of it.
void AeroSolver::build_influence_matrix() {
  const int n_wings = wing_count();
  const double rc = config_.core_radius;
  const bool images = config_.symmetric;
  targets_.clear();
  for (int w = 0; w < n_wings; ++w)
    for (const Vec3& cp : solution_.wings[w].lattice.control_points) targets_.push_back(cp);
  if (static_cast<int>(segment_scratch_.size()) < omp_get_max_threads())  // threads added since construction
    segment_scratch_.resize(omp_get_max_threads(), segment_scratch_.front());
#pragma omp parallel if (unknowns_ > 200)
  {
    double* un = segment_scratch_[omp_get_thread_num()].data();
#pragma omp for schedule(static)
    for (int row = 0; row < unknowns_; ++row) {
      int tw = n_wings - 1;
      while (offset_[tw] > row) --tw;
      const Vec3& n = solution_.wings[tw].lattice.normals[row - offset_[tw]];
      const Vec3& p = targets_[row];
      for (int w = 0; w < n_wings; ++w) {
        const Lattice& l = solution_.wings[w].lattice;
        const int nc = l.n_chord, ns = l.n_span;
        // Normal velocity of the unit segment a -> b at the target, plus the image's M u(M P).
        auto normal_velocity = [&](int a, int b) {
          const Vec3& A = l.ring_corners[a];
          const Vec3& B = l.ring_corners[b];
          Vec3 u = segment_velocity(A, B, 1.0, p, rc);
          if (images) u += kMirror * segment_velocity(A, B, 1.0, kMirror * p, rc);
          return n.dot(u);
        };
        double* span = un;                       // (nc + 1) x ns: node (i, j) -> (i, j + 1)
        double* stream = un + (nc + 1) * ns;     // nc x (ns + 1): node (i, j) -> (i + 1, j)
        for (int i = 0; i <= nc; ++i)
          for (int j = 0; j < ns; ++j) span[i * ns + j] = normal_velocity(l.node(i, j), l.node(i, j + 1));
        for (int i = 0; i < nc; ++i)
          for (int j = 0; j <= ns; ++j) stream[i * (ns + 1) + j] = normal_velocity(l.node(i, j), l.node(i + 1, j));
        // Ring (i, j): leading segment toward +j, outboard side aft, trailing toward -j, inboard forward.
        for (int i = 0; i < nc; ++i)
          for (int j = 0; j < ns; ++j)
            influence_(row, offset_[w] + l.panel(i, j)) = span[i * ns + j] - span[(i + 1) * ns + j] +
                                                          stream[i * (ns + 1) + j + 1] - stream[i * (ns + 1) + j];
      }
    }
  }
  factorized_ = false;  // until the new factorization is known good
  lu_.compute(influence_);
  const double rcond = lu_.rcond();
  if (!(rcond > 1e-13))
    throw NumericalError(step_label(step_, time()) + ": the influence matrix is singular (reciprocal condition " +
                         std::to_string(rcond) + ")");
  factorized_ = true;
  factorized_geometry_ = geometry_;
  ++factorizations_;
}

const AeroSolution& AeroSolver::solve(std::span<const WingShape> shapes) {
  const int n_wings = wing_count();
  if (static_cast<int>(shapes.size()) != n_wings)
    throw InputError("[aero] shapes", 0, "expected one shape per wing (" + std::to_string(n_wings) + ")");
  const double t = time();
  solved_ = false;  // until this solve succeeds: a failed one must not be committed
  for (int w = 0; w < n_wings; ++w) place_wing(w, shapes[w], t);

  // Geometry seen from wing 0's axes: unchanged means the factorization still holds.
  const WingPose& p0 = solution_.wings[0].pose;
  geometry_.clear();
  for (int mirror = 0; mirror <= (config_.symmetric ? 1 : 0); ++mirror)
    for (int w = 0; w < n_wings; ++w) {
      const Lattice& l = solution_.wings[w].lattice;
      for (const auto* pts : {&l.corners, &l.ring_corners})
        for (const Vec3& x : *pts) geometry_.push_back(p0.T_ia.transpose() * ((mirror ? kMirror * x : x) - p0.origin));
    }
  solution_.refactorized = !same_relative_geometry();
  if (solution_.refactorized) build_influence_matrix();

  // Right-hand side: zero normal flow, -(V_inf - v_cp + v_wake) . n (Katz & Plotkin 13.12).
  targets_.clear();
  for (int w = 0; w < n_wings; ++w)
    for (const Vec3& cp : solution_.wings[w].lattice.control_points) targets_.push_back(cp);
  velocities_.assign(unknowns_, Vec3::Zero());
  views_.clear();
  for (int w = 0; w < n_wings; ++w) {
    update_strengths(w);
    const Sheet& s = sheets_[w];
    if (s.wake_rows > 0) views_.push_back(view(w, s.n_chord, 1, s.span_shed, s.stream_shed, config_.core_radius));
    add_far_wake_view(w);
  }
  if (!views_.empty())
    biot_savart_.add(views_, targets_, config_.symmetric ? Images::both : Images::none, velocities_);
  add_particle_velocity(targets_, velocities_);
  for (int w = 0; w < n_wings; ++w) {
    WingSolution& ws = solution_.wings[w];
    for (int q = 0; q < ws.lattice.panels(); ++q) {
      const int row = offset_[w] + q;
      ws.induced_velocity[q] = velocities_[row];
      rhs_[row] = -(v_inf_ - ws.control_point_velocity[q] + velocities_[row]).dot(ws.lattice.normals[q]);
    }
  }
  gamma_ = lu_.solve(rhs_);
  for (int w = 0; w < n_wings; ++w) {
    WingSolution& ws = solution_.wings[w];
    for (int q = 0; q < ws.lattice.panels(); ++q) {
      const double g = gamma_[offset_[w] + q];
      if (!std::isfinite(g))
        throw NumericalError(step_label(step_, t) + ": non-finite circulation on " +
                             wing_label(config_.wings[w], w) + ", panel " + std::to_string(q + 1));
      ws.circulation[q] = g;
      sheets_[w].gamma[q] = g;
    }
  }
  compute_loads();
  solution_.time = t;
  solution_.step = step_;
  solved_ = true;
  return solution_;
}

// d(Delta phi)/dt averaged over panel (i, j). The potential jump is the ring strength between bound
// segments, so the panel (leading edge to trailing edge) sees ring i-1 over its first quarter and ring i
// over the rest: Delta phi = (Gamma_{i-1} + 3 Gamma_i) / 4. Second-order backward difference in time,
// (3 f_n - 4 f_{n-1} + f_{n-2}) / (2 dt): the first-order one lags by omega dt / 2, which at 40 steps a
// cycle is 4.5 deg of the apparent-mass lift. The first two steps, across the start from rest (zero
// circulation before), take the first-order difference.
double AeroSolver::potential_jump_rate(int w, int i, int j) const {
  const Lattice& l = solution_.wings[w].lattice;
  const double* g[3] = {solution_.wings[w].circulation.data(), previous_gamma_.data() + offset_[w],
                        older_gamma_.data() + offset_[w]};
  double f[3];
  for (int n = 0; n < 3; ++n) f[n] = 0.75 * g[n][l.panel(i, j)] + (i > 0 ? 0.25 * g[n][l.panel(i - 1, j)] : 0.0);
  return step_ >= 2 ? (3 * f[0] - 4 * f[1] + f[2]) / (2 * config_.dt) : (f[0] - f[1]) / config_.dt;
}

// Whether wing w's root chord is shared with its mirror image: a symmetric run, root_joined, and the hinge
// on the mirror plane (a wing further out has a free root edge).
bool AeroSolver::root_joined(int w) const {
  const WingSolution& ws = solution_.wings[w];
  return config_.symmetric && config_.root_joined &&
         std::abs(ws.pose.origin.y()) <= 1e-9 * (ws.lattice.corners.back() - ws.pose.origin).norm();
}

void AeroSolver::compute_loads() {
  const int n_wings = wing_count();
  const AeroConfig& c = config_;
  // Velocity at the control points induced by the other wings' bound rings and all images' bound rings
  // (the wing's own bound rings enter through the circulation gradients).
  for (int w = 0; w < n_wings; ++w) update_strengths(w);
  for (int w = 0; w < n_wings; ++w) {
    WingSolution& ws = solution_.wings[w];
    const int np = ws.lattice.panels();
    const std::span<const Vec3> cps(targets_.data() + offset_[w], np);
    const std::span<Vec3> out(ws.induced_velocity);
    views_.clear();
    for (int v = 0; v < n_wings; ++v)
      if (v != w) views_.push_back(view(v, 0, sheets_[v].n_chord, sheets_[v].span_bound, sheets_[v].stream_bound, c.core_radius));
    if (!views_.empty()) biot_savart_.add(views_, cps, Images::none, out);
    if (c.symmetric) {
      views_.clear();
      for (int v = 0; v < n_wings; ++v)
        views_.push_back(view(v, 0, sheets_[v].n_chord, sheets_[v].span_bound, sheets_[v].stream_bound, c.core_radius));
      biot_savart_.add(views_, cps, Images::only, out);
    }
  }

  const double q_ref = 0.5 * c.density * u_ref_ * u_ref_;
  for (int w = 0; w < n_wings; ++w) {
    WingSolution& ws = solution_.wings[w];
    const Lattice& l = ws.lattice;
    const int nc = l.n_chord, ns = l.n_span;
    const auto& g = ws.circulation;
    const bool joined = root_joined(w);
    for (int i = 0; i < nc; ++i)
      for (int j = 0; j < ns; ++j) {
        const int q = l.panel(i, j);
        // Katz & Plotkin (13.3 form, sec. 13.12): dP = rho [ V . grad(Delta phi) + d(Delta phi)/dt ], with
        // V = kinematic + induced (not the wing's own bound rings) and the surface gradient known along the
        // panel's mid-lines tau_i, tau_j: dG/dc and dG/db. K&P take V . tau_i dG/dc + V . tau_j dG/db,
        // right for orthogonal mid-lines; the gradient in the skewed basis is used here, which reduces to it.
        const Vec3 tau_i = 0.5 * (l.corners[l.node(i + 1, j)] + l.corners[l.node(i + 1, j + 1)] -
                                  l.corners[l.node(i, j)] - l.corners[l.node(i, j + 1)]);
        const Vec3 tau_j = 0.5 * (l.corners[l.node(i, j + 1)] + l.corners[l.node(i + 1, j + 1)] -
                                  l.corners[l.node(i, j)] - l.corners[l.node(i + 1, j)]);
        const double g_ahead = i > 0 ? g[l.panel(i - 1, j)] : 0.0;
        const double g_inboard = j > 0 ? g[l.panel(i, j - 1)] : (joined ? g[q] : 0.0);
        const double dc = tau_i.norm(), db = tau_j.norm();
        const Vec3 ti = tau_i / dc, tj = tau_j / db;
        const double d_i = (g[q] - g_ahead) / dc, d_j = (g[q] - g_inboard) / db, skew = ti.dot(tj);
        const Vec3 gradient = ((d_i - skew * d_j) * ti + (d_j - skew * d_i) * tj) / (1 - skew * skew);
        const Vec3 v = v_inf_ - ws.control_point_velocity[q] + ws.induced_velocity[q];
        const double dp = c.density * (v.dot(gradient) + potential_jump_rate(w, i, j));
        ws.delta_p[q] = dp;
        ws.delta_cp[q] = dp / q_ref;
        ws.panel_force[q] = dp * l.areas[q] * l.normals[q];
      }
  }
  if (needs_segment_forces(c)) kutta_joukowski_loads();

  const WindAxes axes = wind_axes(v_inf_);
  TotalLoads& tot = solution_.totals;
  tot = TotalLoads{};
  for (int w = 0; w < n_wings; ++w) {
    WingSolution& ws = solution_.wings[w];
    WingLoads& wl = ws.loads;
    wl = wing_loads(ws.panel_force, ws.force_point, ws.force_point_velocity, ws.pose, axes);
    for (const Vec3& s : ws.strip_suction) wl.suction_i += s;
    const WingParts& parts = c.wings[w].parts;
    if (!parts.empty())
      ws.part_loads = part_loads(parts, ws.panel_force, ws.force_point, ws.force_point_velocity, ws.strip_suction,
                                 ws.pose, axes);
    const Vec3 moment_about_i = ws.pose.origin.cross(wl.force_i) + wl.moment_i;
    tot.force_i += wl.force_i;
    tot.moment_i += moment_about_i;
    tot.power += wl.power;
    tot.suction_i += wl.suction_i;
    if (c.symmetric) {
      const WingLoads& im = solution_.image_loads[w] = mirror_image_loads(wl, ws.pose, axes);
      tot.force_i += im.force_i;
      tot.moment_i += -(kMirror * moment_about_i);
      tot.power += im.power;
      tot.suction_i += im.suction_i;
      std::vector<WingLoads>& image_parts = solution_.image_part_loads[w];
      image_parts.clear();
      for (const WingLoads& part : ws.part_loads) image_parts.push_back(mirror_image_loads(part, ws.pose, axes));
    }
  }
  // The tethered body's axes: those of wing 0's pose.
  const Mat3& T_ib = solution_.wings[0].pose.T_ib;
  tot.force_b = T_ib.transpose() * tot.force_i;
  tot.moment_b = T_ib.transpose() * tot.moment_i;
  tot.lift = tot.force_i.dot(axes.lift);
  tot.drag = tot.force_i.dot(axes.drag);
  tot.side = tot.force_i.dot(axes.side);
  tot.CL = tot.lift / (q_ref * s_ref_);
  tot.CD = tot.drag / (q_ref * s_ref_);
  tot.CY = tot.side / (q_ref * s_ref_);
}

// The Kutta-Joukowski forces of the bound segments (vortex_loads.hpp), with the full local velocity at
// each segment's midpoint: kinematic plus everything induced by every wing, wake and image (a segment
// induces nothing on itself). Each spanwise segment's in-plane part is the suction; the vortex model's
// panel force is the rest plus the chordwise segments' forces and the unsteady term rho dDelta phi/dt A n;
// then the leading-edge treatment adds back what it makes of the suction.
void AeroSolver::kutta_joukowski_loads() {
  const int n_wings = wing_count();
  const AeroConfig& c = config_;
  const bool vortex = c.loads == LoadsModel::vortex;
  targets_.clear();
  for (int w = 0; w < n_wings; ++w) append_bound_segment_midpoints(solution_.wings[w].lattice, vortex, targets_);
  velocities_.assign(targets_.size(), Vec3::Zero());
  views_.clear();
  for (int w = 0; w < n_wings; ++w) add_sheet_views(w);
  biot_savart_.add(views_, targets_, c.symmetric ? Images::both : Images::none, velocities_);
  add_particle_velocity(targets_, velocities_);

  std::size_t k = 0;
  for (int w = 0; w < n_wings; ++w) {
    WingSolution& ws = solution_.wings[w];
    const Lattice& l = ws.lattice;
    const int np = l.panels(), chordwise = vortex ? l.n_chord * (l.n_span + 1) : 0;
    const BoundFlow flow{l, ws.circulation, ws.ring_corner_velocity, v_inf_, c.density};
    const std::span<const Vec3> induced(velocities_.data() + k, np + chordwise);
    k += np + chordwise;
    if (vortex)
      for (int i = 0; i < l.n_chord; ++i)
        for (int j = 0; j < l.n_span; ++j) {
          const int q = l.panel(i, j);
          ws.panel_force[q] = c.density * potential_jump_rate(w, i, j) * l.areas[q] * l.normals[q];
        }
    spanwise_segment_forces(flow, induced.first(np), ws.panel_suction);
    split_suction(l, ws.panel_suction, vortex ? std::span<Vec3>(ws.panel_force) : std::span<Vec3>());
    strip_suction(l, ws.panel_suction, ws.strip_suction);
    if (vortex) add_chordwise_segment_forces(flow, induced.subspan(np), root_joined(w), ws.panel_force);
    apply_leading_edge(*c.leading_edge, l, ws.circulation, ws.panel_suction, ws.strip_suction, ws.panel_force);
  }
}

namespace {
// The segments of a sheet view (biot_savart.hpp) with a strength and a length (a pointed tip's chord has
// none), with their cores.
void append_segments(const SheetView& v, SegmentSet& out) {
  const int cols1 = v.cols + 1;
  auto node = [&](int k) { return Vec3(v.x[k], v.y[k], v.z[k]); };
  auto add = [&](int a, int b, double strength, const double* core2) {
    if (strength != 0 && node(a) != node(b)) out.add(node(a), node(b), strength, core2 ? std::sqrt(core2[a]) : v.core_radius);
  };
  for (int k = 0; k + 1 < v.nodes(); ++k) add(k, k + 1, v.span_strength[k], v.span_core2);
  for (int k = 0; k < v.rows * cols1; ++k) add(k, k + cols1, v.stream_strength[k], v.stream_core2);
}
}  // namespace

void AeroSolver::add_particle_velocity(std::span<const Vec3> points, std::span<Vec3> out) {
  if (particle_wake_) particle_wake_->add_velocity(points, out);
}

// The particles' rates from themselves and from the whole lattice: views_ holds every sheet (commit()).
double AeroSolver::particle_rates() {
  lattice_segments_.clear();
  for (const SheetView& v : views_) append_segments(v, lattice_segments_);
  return particle_wake_->compute_rates(lattice_segments_);
}

// The oldest ring row of wing w's lattice wake becomes particles (docs/aero.md, "Vortex particles"). Every
// wake line goes once, with its net strength: the row's trailing line (shared with the row made particles
// before it) and its streamwise sides (each shared with the spanwise neighbour); its leading line stays the
// lattice's oldest line and carries this row's share until the next row goes (update_strengths). A segment of
// length l becomes l / spacing particles (rounded, at least one) of core sigma, sigma^2 = sigma_0^2 +
// 2 nu t_age (the spreading since it was shed).
void AeroSolver::make_particles(int w) {
  Sheet& s = sheets_[w];
  const int ns = s.n_span, cols1 = ns + 1, k = s.wake_rows - 1;  // ring row k, lines k (leading), k + 1
  auto node = [&](int line, int j) {
    const int n = (s.n_chord + line) * cols1 + j;
    return Vec3(s.x[n], s.y[n], s.z[n]);
  };
  const double* g = s.gamma.data() + (s.n_chord + k) * ns;
  const double spacing = particle_spacing_[w], sigma2 = particle_core_[w] * particle_core_[w];
  auto core = [&](double age) { return std::sqrt(sigma2 + 2 * config_.viscosity * age); };
  std::vector<double>& behind = last_converted_[w];
  for (int j = 0; j < ns; ++j)
    particle_wake_->add_segment(node(k + 1, j), node(k + 1, j + 1), behind[j] - g[j], spacing,
                                core((k + 1) * config_.dt));
  // A joined root's streamwise sides cancel with their images (as the lattice's do): no particles, which
  // would sit on the symmetry plane as null pairs with their images.
  const int first = config_.symmetric && config_.root_joined ? 1 : 0;
  for (int j = first; j <= ns; ++j)
    particle_wake_->add_segment(node(k, j), node(k + 1, j), (j > 0 ? g[j - 1] : 0.0) - (j < ns ? g[j] : 0.0), spacing,
                                core((k + 0.5) * config_.dt));
  behind.assign(g, g + ns);
  --s.wake_rows;
}

void AeroSolver::remove_far_particles() {
  std::vector<Box> boxes;
  for (const WingSolution& ws : solution_.wings) {
    Box b{Vec3::Constant(HUGE_VAL), Vec3::Constant(-HUGE_VAL)};
    for (const auto* points : {&ws.lattice.corners, &ws.lattice.ring_corners})
      for (const Vec3& p : *points) {
        b.lo = b.lo.cwiseMin(p);
        b.hi = b.hi.cwiseMax(p);
      }
    boxes.push_back(b);
    if (config_.symmetric) boxes.push_back({Vec3(b.lo.x(), -b.hi.y(), b.lo.z()), Vec3(b.hi.x(), -b.lo.y(), b.hi.z())});
  }
  particle_wake_->remove_far(boxes, config_.particle_removal_distance);
}

const ParticleField& AeroSolver::particles() const {
  static const ParticleField kNone;
  return particle_wake_ ? particle_wake_->particles() : kNone;
}

ParticleWakeSummary AeroSolver::particle_summary() const {
  ParticleWakeSummary out;
  if (!particle_wake_) return out;
  const ParticleField& f = particle_wake_->particles();
  out.particles = f.size();
  out.total_vorticity = total_vorticity(f);
  out.vorticity_drift = out.total_vorticity - (particle_wake_->added_vorticity() - particle_wake_->removed_vorticity());
  out.linear_impulse = linear_impulse(f);
  out.pair_evaluations = particle_wake_->counts().pairs;
  out.cell_evaluations = particle_wake_->counts().cells;
  return out;
}

void AeroSolver::commit(AeroSnapshot* snapshot) {
  if (!solved_ || solution_.step != step_) throw std::logic_error("AeroSolver::commit() without a solve of this step");
  const AeroConfig& c = config_;
  const int n_wings = wing_count();
  if (c.wake != WakeModel::none) {
    // Velocity of the shed row and every wake node: the freestream, plus (free wake) everything induced.
    targets_.clear();
    for (int w = 0; w < n_wings; ++w) {
      const Sheet& s = sheets_[w];
      if (s.n_chord + s.wake_rows + 1 > s.capacity_rows)
        throw InputError("[aero] steps", 0, "the run is longer than the " + std::to_string(c.steps) + " steps preallocated");
      const int first = s.n_chord * (s.n_span + 1), last = (s.n_chord + s.wake_rows + 1) * (s.n_span + 1);
      for (int k = first; k < last; ++k) targets_.emplace_back(s.x[k], s.y[k], s.z[k]);
    }
    velocities_.assign(targets_.size(), Vec3::Zero());
    if (c.wake == WakeModel::free || c.wake == WakeModel::particles) {
      views_.clear();
      for (int w = 0; w < n_wings; ++w) {
        update_strengths(w);
        add_sheet_views(w);
      }
      biot_savart_.add(views_, targets_, c.symmetric ? Images::both : Images::none, velocities_);
      add_particle_velocity(targets_, velocities_);
      const double limit = c.blowup_speed_ratio * u_ref_;
      for (std::size_t k = 0; k < velocities_.size(); ++k) {
        const double speed = velocities_[k].norm();
        if (!(speed <= limit))
          throw NumericalError(step_label(step_, time()) + ": wake blow-up, induced speed " + std::to_string(speed) +
                               " m/s at a wake node exceeds " + std::to_string(c.blowup_speed_ratio) + " x U_ref");
      }
      if (particle_wake_) {
        const double speed = particle_rates();
        if (!(speed <= limit))
          throw NumericalError(step_label(step_, time()) + ": particle wake blow-up, induced speed " +
                               std::to_string(speed) + " m/s at a particle exceeds " +
                               std::to_string(c.blowup_speed_ratio) + " x U_ref");
      }
    }
  }
  if (snapshot) fill_snapshot(*snapshot);
  history_.push_back({solution_.time, step_, solution_.totals});
  older_gamma_.swap(previous_gamma_);
  for (int w = 0; w < n_wings; ++w)
    std::copy(solution_.wings[w].circulation.begin(), solution_.wings[w].circulation.end(),
              previous_gamma_.begin() + offset_[w]);
  if (c.wake != WakeModel::none) {
    std::size_t k = 0;
    for (int w = 0; w < n_wings; ++w) {
      Sheet& s = sheets_[w];
      const int cols1 = s.n_span + 1, first = s.n_chord * cols1, last = (s.n_chord + s.wake_rows + 1) * cols1;
      for (int n = first; n < last; ++n, ++k) {  // explicit Euler
        const Vec3 u = v_inf_ + velocities_[k];
        s.x[n] += u.x() * c.dt;
        s.y[n] += u.y() * c.dt;
        s.z[n] += u.z() * c.dt;
      }
      // Shed: the moved rows become wake rows 0.. (one row down); the new row 0 ring carries the
      // trailing-edge ring's circulation of this step. Wake rings keep their strength for ever.
      for (auto* v : {&s.x, &s.y, &s.z}) std::copy_backward(v->begin() + first, v->begin() + last, v->begin() + last + cols1);
      const int bound = s.n_chord * s.n_span;
      std::copy_backward(s.gamma.begin() + bound, s.gamma.begin() + bound + s.wake_rows * s.n_span,
                         s.gamma.begin() + bound + (s.wake_rows + 1) * s.n_span);
      std::copy(s.gamma.begin() + bound - s.n_span, s.gamma.begin() + bound, s.gamma.begin() + bound);
      ++s.wake_rows;
    }
  }
  if (particle_wake_) {
    particle_wake_->advance(v_inf_, c.dt);
    for (int w = 0; w < n_wings; ++w)
      while (sheets_[w].wake_rows > c.lattice_rows) make_particles(w);
    if (std::isfinite(c.particle_removal_distance)) remove_far_particles();
  }
  ++step_;
  solved_ = false;
}

void AeroSolver::snapshot(AeroSnapshot& out) const {
  if (!solved_) throw std::logic_error("AeroSolver::snapshot() needs a solve of the current step");
  fill_snapshot(out);
}

void AeroSolver::fill_snapshot(AeroSnapshot& out) const {
  const int n_wings = wing_count();
  out.time = solution_.time;
  out.step = solution_.step;
  out.totals = solution_.totals;
  out.wings.resize(config_.symmetric ? 2 * n_wings : n_wings);
  for (std::size_t k = 0; k < out.wings.size(); ++k) {
    const int w = static_cast<int>(k) % n_wings;
    const bool image = static_cast<int>(k) >= n_wings;
    const WingSolution& ws = solution_.wings[w];
    const Sheet& s = sheets_[w];
    WingSnapshot& o = out.wings[k];
    o.name = config_.wings[w].name + (image ? " (mirror)" : "");
    o.image = image;
    o.source = w;
    o.n_chord = s.n_chord;
    o.n_span = s.n_span;
    o.wake_rows = s.wake_rows;
    const Mat3 M = image ? kMirror : Mat3::Identity();
    o.placement = {M * ws.pose.T_ia, M * ws.pose.origin};
    o.corners.resize(ws.lattice.corners.size());
    for (std::size_t n = 0; n < o.corners.size(); ++n) o.corners[n] = M * ws.lattice.corners[n];
    o.circulation = ws.circulation;
    o.delta_cp = ws.delta_cp;
    const bool mirrored = config_.wings[w].mirrored;  // a left wing's rings wind the other way
    if (mirrored) {
      for (double& g : o.circulation) g = -g;
      for (double& p : o.delta_cp) p = -p;
    }
    const int cols1 = s.n_span + 1, first = s.n_chord * cols1;
    o.wake_nodes.resize((s.wake_rows + 1) * cols1);
    for (std::size_t n = 0; n < o.wake_nodes.size(); ++n)
      o.wake_nodes[n] = M * Vec3(s.x[first + n], s.y[first + n], s.z[first + n]);
    const auto wake = s.gamma.begin() + s.n_chord * s.n_span;
    o.wake_circulation.assign(wake, wake + s.wake_rows * s.n_span);
    if (mirrored)
      for (double& g : o.wake_circulation) g = -g;
    o.strip_suction.resize(ws.strip_suction.size());
    for (std::size_t j = 0; j < ws.strip_suction.size(); ++j) o.strip_suction[j] = M * ws.strip_suction[j];
    o.loads = image ? solution_.image_loads[w] : ws.loads;
    o.part_names = config_.wings[w].parts.names;
    if (image)
      for (std::string& n : o.part_names) n += " (mirror)";
    o.part_loads = image ? solution_.image_part_loads[w] : ws.part_loads;
  }
  out.particles = particles();
}

double AeroSolver::work(double t0, double t1) const {
  double w = 0;
  for (std::size_t k = 1; k < history_.size(); ++k) {
    const StepRecord &a = history_[k - 1], &b = history_[k];
    if (a.time >= t0 - 1e-12 * config_.dt && b.time <= t1 + 1e-12 * config_.dt)
      w += 0.5 * (a.totals.power + b.totals.power) * (b.time - a.time);
  }
  return w;
}

}  // namespace flapsim
