// The vortex particles of the particle wake (AeroConfig::wake = particles) and their dynamics: the tree
// sums of their velocity at any points, their rates (velocity and its gradient, from themselves, the vortex
// lattice and the mirror images), steps of second order, core spreading, creation from wake segments and
// removal far from the wings. docs/aero.md, "Vortex particles".
#pragma once

#include <span>
#include <vector>

#include "core/aero/particles/tree_sum.hpp"
#include "core/common/types.hpp"

namespace flapsim {

struct ParticleWakeSettings {
  double theta = 0.5;      // tree opening angle
  double viscosity = 0;    // m^2/s: core spreading d(sigma^2)/dt = 2 nu
  bool mirror = false;     // the particles' mirror images (y -> -y) are in the flow too
};

// An axis-aligned box, m: a wing's extent in {i}.
struct Box {
  Vec3 lo, hi;
  double distance(const Vec3& p) const;  // 0 inside
};

class ParticleWake {
 public:
  explicit ParticleWake(ParticleWakeSettings settings) : settings_(settings) {}

  const ParticleField& particles() const { return field_; }

  // The segment a -> b of circulation gamma becomes |b - a| / spacing particles (rounded, at least one) of
  // core `core`, at the midpoints of equal pieces, each alpha = gamma (b - a) / pieces (none if gamma or the
  // length is 0).
  void add_segment(const Vec3& a, const Vec3& b, double gamma, double spacing, double core);

  // out[k] += the velocity the particles (and images) induce at points[k].
  void add_velocity(std::span<const Vec3> points, std::span<Vec3> out);

  // The particles' rates as they are now: induced velocity and velocity gradient from themselves and from
  // the lattice segments (each with the images when mirrored). Returns the largest induced speed, NaN if
  // any rate is not finite; advance() needs it first.
  double compute_rates(const SegmentSet& lattice);

  // One step of dt with the rates of compute_rates() and the freestream v_inf. Positions by second-order
  // Adams-Bashforth, x += dt (3/2 u_n - 1/2 u_n-1); strengths by the transpose scheme d alpha/dt = J^T alpha
  // (J = grad u, gaussian_blob.hpp) integrated exactly for the extrapolated J: alpha *= exp(dt (3/2 J_n -
  // 1/2 J_n-1)^T), second order and stable however fast neighbouring cores turn alpha (an explicit step
  // is not once that exceeds 1/dt: two overlapping particles, one next to its own mirror image). A new
  // particle's first step is first order. Cores by core spreading.
  void advance(const Vec3& v_inf, double dt);

  // Removes the particles farther than `distance` from every box.
  void remove_far(std::span<const Box> boxes, double distance);

  // What the particles carried in and out: sum alpha of those added and of those removed.
  Vec3 added_vorticity() const { return added_; }
  Vec3 removed_vorticity() const { return removed_; }
  const TreeSumCounts& counts() const { return counts_; }

 private:
  void ensure_tree();

  ParticleWakeSettings settings_;
  ParticleField field_;
  InducedField rates_;                              // of the last compute_rates(): u, J, (n)
  std::vector<double> previous_[12];                // the step before's rates (u, then J), (n)
  std::vector<char> has_previous_;                  // whether a particle has them, (n)
  BlobTree tree_;
  bool tree_current_ = false;
  TargetGroups groups_;                             // of the particles, with the tree
  Vec3 added_ = Vec3::Zero(), removed_ = Vec3::Zero();
  TreeSumCounts counts_;
};

}  // namespace flapsim
