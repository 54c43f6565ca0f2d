// A set of vortex particles (gaussian_blob.hpp) as plain arrays, and the invariants of the field they
// carry: its total vorticity and linear impulse (Saffman 1992, sec. 3.2), which an inviscid flow without
// boundaries conserves.
#pragma once

#include <span>
#include <vector>

#include "core/common/types.hpp"

namespace flapsim {

struct ParticleField {
  std::vector<double> x, y, z;     // positions in {i}, m, (n)
  std::vector<double> ax, ay, az;  // vector strengths alpha (the integral of a blob's vorticity), m^3/s, (n)
  std::vector<double> sigma;       // core radii, m, (n)

  int size() const { return static_cast<int>(x.size()); }
  void add(const Vec3& position, const Vec3& alpha, double core);
  Vec3 position(int p) const { return {x[p], y[p], z[p]}; }
  Vec3 strength(int p) const { return {ax[p], ay[p], az[p]}; }
  // Keeps the particles whose `keep` entry is nonzero, in their order.
  void keep(std::span<const char> keep);
};

Vec3 total_vorticity(const ParticleField& field);  // sum alpha, m^3/s
Vec3 linear_impulse(const ParticleField& field);   // 1/2 sum x x alpha, m^4/s

// The field's mirror images (y -> -y) as the flow sees them (tree_sum.hpp: u_image(P) = M u(M P)): a
// reflection reverses the sense of rotation, so alpha_image = -M alpha = (-ax, ay, -az).
ParticleField mirror_images(const ParticleField& field);
// Each particle's own vorticity at its centre, |alpha_p| zeta_p(0) = |alpha_p| / ((2 pi)^(3/2) sigma_p^3)
// (gaussian_blob.hpp), 1/s, (n): what a picture colours a particle by.
std::vector<double> core_vorticity(const ParticleField& field);

// Keeps the entries of `values` whose `keep` entry is nonzero, in their order.
void keep_entries(std::vector<double>& values, std::span<const char> keep);

}  // namespace flapsim
