// The sources of a tree sum sorted into an octree, with every cell's multipole expansion: vortex particles
// (Gaussian blobs) or straight, Rankine-cored vortex segments (the vortex lattice's rings).
#pragma once

#include <vector>

#include "core/aero/particles/gaussian_blob.hpp"
#include "core/aero/particles/multipole.hpp"
#include "core/aero/particles/octree.hpp"
#include "core/aero/particles/particle_field.hpp"

namespace flapsim {

struct SourceTree {
  Octree octree;
  std::vector<Multipole> moments;  // per cell; charges divided by 4 pi
  std::vector<double> max_core;    // per cell: the largest core radius of its sources, m

  int size() const { return static_cast<int>(octree.order.size()); }
};

struct BlobTree : SourceTree {
  std::vector<double> x, y, z;     // tree order, m
  std::vector<double> ax, ay, az;  // tree order, strengths divided by 4 pi
  std::vector<BlobConstants> k;    // tree order
};
BlobTree build_blob_tree(const ParticleField& field, int leaf_size);

// Straight vortex segments a -> b with the Rankine core of biot_savart.hpp.
struct SegmentSet {
  std::vector<double> x0, y0, z0, x1, y1, z1;  // ends a and b, m, (n)
  std::vector<double> strength;                // Gamma / (4 pi), m^2/s, (n)
  std::vector<double> core;                    // Rankine cut-off radius, m, (n)

  int size() const { return static_cast<int>(x0.size()); }
  void add(const Vec3& a, const Vec3& b, double gamma_over_4pi, double core_radius);
  void clear();
};

struct SegmentTree : SourceTree {
  std::vector<double> x0, y0, z0, x1, y1, z1, strength, core2;  // tree order; core2 = core^2
};
SegmentTree build_segment_tree(const SegmentSet& segments, int leaf_size);

}  // namespace flapsim
