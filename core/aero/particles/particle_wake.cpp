#include "core/aero/particles/particle_wake.hpp"

#include <algorithm>
#include <cmath>

#include "core/aero/particles/matrix_exponential.hpp"

namespace flapsim {
namespace {

constexpr int kLeafSize = 16;
constexpr int kDirectBelow = 64;  // particles: fewer are summed directly (one leaf), bench_particle_tree
// The opening angle at points off the particle field (control points, lattice nodes) over the particles'
// own: the loads feel the tree's error directly (at theta 0.5, 6e-4 of the induced velocity gave 3e-4 of
// the lift amplitude in ValidationWake.ParticlesAndPrescribedAgreeForSmallAmplitudes, more than the 1e-4
// the free wake keeps); the quadrupole's error falls as theta^3, and these targets are few.
constexpr double kPointThetaFactor = 0.25;

}  // namespace

double Box::distance(const Vec3& p) const {
  const Vec3 outside = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
  return outside.norm();
}

void ParticleWake::add_segment(const Vec3& a, const Vec3& b, double gamma, double spacing, double core) {
  const Vec3 l = b - a;
  if (gamma == 0 || l == Vec3::Zero()) return;  // e.g. between rings of equal strength; a pointed tip
  const int pieces = std::max(1, static_cast<int>(std::lround(l.norm() / spacing)));
  const Vec3 alpha = gamma / pieces * l;
  for (int k = 0; k < pieces; ++k) {
    field_.add(a + (k + 0.5) / pieces * l, alpha, core);
    added_ += alpha;
  }
  for (auto& v : previous_) v.resize(field_.size(), 0.0);
  has_previous_.resize(field_.size(), 0);
  tree_current_ = false;
}

void ParticleWake::ensure_tree() {
  if (tree_current_) return;
  const int n = field_.size();
  tree_ = build_blob_tree(field_, n < kDirectBelow ? std::max(n, 1) : kLeafSize);
  groups_ = group_targets(field_.x, field_.y, field_.z);
  tree_current_ = true;
}

void ParticleWake::add_velocity(std::span<const Vec3> points, std::span<Vec3> out) {
  if (field_.size() == 0 || points.empty()) return;
  ensure_tree();
  const int n = static_cast<int>(points.size());
  std::vector<double> x(n), y(n), z(n);
  for (int k = 0; k < n; ++k) {
    x[k] = points[k].x();
    y[k] = points[k].y();
    z[k] = points[k].z();
  }
  const TargetGroups groups = group_targets(x, y, z);
  const TreeTargets targets{x, y, z, &groups};
  InducedField u;
  u.assign(n, false);
  const double theta = kPointThetaFactor * settings_.theta;
  counts_ += add_induced(tree_, targets, {theta, false}, u);
  if (settings_.mirror) counts_ += add_induced(tree_, targets, {theta, true}, u);
  for (int k = 0; k < n; ++k) out[k] += Vec3(u.ux[k], u.uy[k], u.uz[k]);
}

double ParticleWake::compute_rates(const SegmentSet& lattice) {
  const int n = field_.size();
  if (n == 0) return 0;
  ensure_tree();
  const TreeTargets targets{field_.x, field_.y, field_.z, &groups_, true};
  // The lattice's Rankine cores as a particle sees them: at least sqrt(2) sigma, the Rankine core of the
  // same peak vorticity as the particle's Gaussian one (a particle passing a bound vortex of the wing's
  // tiny default core would otherwise be stretched without bound).
  std::vector<double> core(n);
  for (int p = 0; p < n; ++p) core[p] = std::sqrt(2.0) * field_.sigma[p];
  TreeTargets seen_by_lattice = targets;
  seen_by_lattice.core = core;
  rates_.assign(n, true);
  const SegmentTree segments = build_segment_tree(lattice, kLeafSize);
  for (bool mirror : {false, true}) {
    if (mirror && !settings_.mirror) break;
    counts_ += add_induced(tree_, targets, {settings_.theta, mirror}, rates_);
    counts_ += add_induced(segments, seen_by_lattice, {settings_.theta, mirror}, rates_);
  }
  double fastest = 0;
  for (int p = 0; p < n; ++p) {
    const double speed = std::sqrt(rates_.ux[p] * rates_.ux[p] + rates_.uy[p] * rates_.uy[p] + rates_.uz[p] * rates_.uz[p]);
    double gradient = 0;
    for (const auto& g : rates_.grad) gradient += g[p];
    if (!std::isfinite(speed) || !std::isfinite(gradient)) return NAN;
    fastest = std::max(fastest, speed);
  }
  return fastest;
}

void ParticleWake::advance(const Vec3& v_inf, double dt) {
  const double spreading = 2 * settings_.viscosity * dt;  // d(sigma^2)/dt = 2 nu
  double* position[3] = {field_.x.data(), field_.y.data(), field_.z.data()};
  const double* velocity[3] = {rates_.ux.data(), rates_.uy.data(), rates_.uz.data()};
  for (int p = 0; p < field_.size(); ++p) {
    const bool second = has_previous_[p];
    for (int c = 0; c < 3; ++c) {
      const double now = velocity[c][p] + v_inf[c];
      position[c][p] += dt * (second ? 1.5 * now - 0.5 * previous_[c][p] : now);
      previous_[c][p] = now;
    }
    Mat3 J;
    for (int e = 0; e < 9; ++e) {
      const double now = rates_.grad[e][p];
      J(e / 3, e % 3) = second ? 1.5 * now - 0.5 * previous_[3 + e][p] : now;
      previous_[3 + e][p] = now;
    }
    const Vec3 alpha = matrix_exponential(dt * J.transpose()) * field_.strength(p);
    field_.ax[p] = alpha.x();
    field_.ay[p] = alpha.y();
    field_.az[p] = alpha.z();
    has_previous_[p] = 1;
    field_.sigma[p] = std::sqrt(field_.sigma[p] * field_.sigma[p] + spreading);
  }
  tree_current_ = false;
}

void ParticleWake::remove_far(std::span<const Box> boxes, double distance) {
  std::vector<char> keep(field_.size());
  bool all = true;
  for (int p = 0; p < field_.size(); ++p) {
    const Vec3 x = field_.position(p);
    keep[p] = std::any_of(boxes.begin(), boxes.end(), [&](const Box& b) { return b.distance(x) <= distance; });
    if (!keep[p]) {
      removed_ += field_.strength(p);
      all = false;
    }
  }
  if (all) return;
  field_.keep(keep);
  for (auto& v : previous_) keep_entries(v, keep);
  std::size_t m = 0;
  for (std::size_t p = 0; p < keep.size(); ++p)
    if (keep[p]) has_previous_[m++] = has_previous_[p];
  has_previous_.resize(m);
  tree_current_ = false;
}

}  // namespace flapsim
