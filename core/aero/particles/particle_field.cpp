#include "core/aero/particles/particle_field.hpp"

#include "core/aero/particles/gaussian_blob.hpp"

namespace flapsim {

void ParticleField::add(const Vec3& position, const Vec3& alpha, double core) {
  x.push_back(position.x());
  y.push_back(position.y());
  z.push_back(position.z());
  ax.push_back(alpha.x());
  ay.push_back(alpha.y());
  az.push_back(alpha.z());
  sigma.push_back(core);
}

void ParticleField::keep(std::span<const char> keep) {
  for (auto* v : {&x, &y, &z, &ax, &ay, &az, &sigma}) keep_entries(*v, keep);
}

void keep_entries(std::vector<double>& values, std::span<const char> keep) {
  std::size_t n = 0;
  for (std::size_t k = 0; k < values.size(); ++k)
    if (keep[k]) values[n++] = values[k];
  values.resize(n);
}

Vec3 total_vorticity(const ParticleField& f) {
  Vec3 sum = Vec3::Zero();
  for (int p = 0; p < f.size(); ++p) sum += f.strength(p);
  return sum;
}

Vec3 linear_impulse(const ParticleField& f) {
  Vec3 sum = Vec3::Zero();
  for (int p = 0; p < f.size(); ++p) sum += f.position(p).cross(f.strength(p));
  return 0.5 * sum;
}

ParticleField mirror_images(const ParticleField& f) {
  ParticleField m = f;
  for (double& v : m.y) v = -v;
  for (double& v : m.ax) v = -v;
  for (double& v : m.az) v = -v;
  return m;
}

std::vector<double> core_vorticity(const ParticleField& f) {
  std::vector<double> omega(f.size());
  for (int p = 0; p < f.size(); ++p) omega[p] = f.strength(p).norm() * blob_constants(f.sigma[p]).z0;
  return omega;
}

}  // namespace flapsim
