// The tree code: velocities (and their gradients) induced at many targets by a source tree of vortex
// particles or lattice segments (source_tree.hpp). Targets are grouped in Morton order, 16 to a group; for
// each group the tree is walked once: a cell far enough away, radius b < theta (distance - group radius) and
// every source at least kPointVortexRadius cores (segments: one core) beyond the group, is summed by its
// multipole (multipole.hpp), any other leaf source by source. The direct sum is the tree of one leaf.
//
// Threads take whole groups (OpenMP, dynamic). Each target is summed by one thread, source after source
// in the fixed order of its group's walk, with the targets of a group in the lanes of the vector
// instructions: the result is the same bits for any thread count, schedule or vector width.
#pragma once

#include <span>
#include <vector>

#include "core/aero/particles/source_tree.hpp"

namespace flapsim {

constexpr int kGroupSize = 16;  // targets evaluated together

// Targets in Morton order, cut into groups of kGroupSize, with each group's bounding sphere.
struct TargetGroups {
  std::vector<int> order;          // target indices, Morton order
  std::vector<int> first;          // group g: order[first[g] .. first[g + 1])
  std::vector<double> cx, cy, cz;  // group centres, m
  std::vector<double> radius;      // group radii, m
  int groups() const { return static_cast<int>(cx.size()); }
};
TargetGroups group_targets(std::span<const double> x, std::span<const double> y, std::span<const double> z);

// Points to evaluate at, and whether the velocity gradient is wanted there too (particles: stretching).
struct TreeTargets {
  std::span<const double> x, y, z;
  const TargetGroups* groups = nullptr;
  bool gradient = false;
  std::span<const double> core = {};  // empty: none. A target's own core radius, m: a segment's Rankine core
                                      // seen from it is at least this (a particle feels the lattice's field
                                      // smoothed over its core)
};

// Sums at the targets, in the targets' order.
struct InducedField {
  std::vector<double> ux, uy, uz;  // velocity, m/s
  std::vector<double> grad[9];     // with gradient: du_i/dx_j at [3 i + j], 1/s
  void assign(int n, bool gradient);
};

struct TreeSumSettings {
  double theta = 0.5;   // opening angle, (0, 1]
  bool mirror = false;  // the sources' mirror images (y -> -y): u_image(P) = M u(M P)
};

struct TreeSumCounts {
  long long pairs = 0;  // source-target evaluations
  long long cells = 0;  // multipole-target evaluations
  TreeSumCounts& operator+=(const TreeSumCounts& o) {
    pairs += o.pairs;
    cells += o.cells;
    return *this;
  }
};

// out += what the tree's sources (or, mirror, their images) induce at the targets.
TreeSumCounts add_induced(const BlobTree& tree, const TreeTargets& targets, const TreeSumSettings& settings,
                          InducedField& out);
TreeSumCounts add_induced(const SegmentTree& tree, const TreeTargets& targets, const TreeSumSettings& settings,
                          InducedField& out);

// The particles' vorticity sum alpha zeta at the targets (sources farther than 8 cores left out: below
// 1e-13 of a core's peak), added to wx, wy, wz.
void add_vorticity(const BlobTree& tree, const TreeTargets& targets, std::span<double> wx, std::span<double> wy,
                   std::span<double> wz);

}  // namespace flapsim
