#include "core/aero/particles/particle_wake.hpp"

#include <algorithm>
#include <cmath>

namespace flapsim {
namespace {

constexpr int kLeafSize = 16;
constexpr int kDirectBelow = 64;  // particles: fewer are summed directly (one leaf), bench_particle_tree

}  // namespace

double Box::distance(const Vec3& p) const {
  const Vec3 outside = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
  return outside.norm();
}

void ParticleWake::add_segment(const Vec3& a, const Vec3& b, double gamma, double spacing, double core) {
  if (gamma == 0) return;  // e.g. the streamwise sides between rings of equal strength
  const Vec3 l = b - a;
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
  const TreeTargets targets{x, y, z, {}, {}, {}, &groups};
  InducedField u;
  u.assign(n, false);
  counts_ += add_induced(tree_, targets, {settings_.theta, false}, u);
  if (settings_.mirror) counts_ += add_induced(tree_, targets, {settings_.theta, true}, u);
  for (int k = 0; k < n; ++k) out[k] += Vec3(u.ux[k], u.uy[k], u.uz[k]);
}

double ParticleWake::compute_rates(const SegmentSet& lattice) {
  const int n = field_.size();
  if (n == 0) return 0;
  ensure_tree();
  const TreeTargets targets{field_.x, field_.y, field_.z, field_.ax, field_.ay, field_.az, &groups_};
  InducedField r;
  r.assign(n, true);
  const SegmentTree segments = build_segment_tree(lattice, kLeafSize);
  for (bool mirror : {false, true}) {
    if (mirror && !settings_.mirror) break;
    counts_ += add_induced(tree_, targets, {settings_.theta, mirror}, r);
    counts_ += add_induced(segments, targets, {settings_.theta, mirror}, r);
  }
  ux_ = std::move(r.ux);
  uy_ = std::move(r.uy);
  uz_ = std::move(r.uz);
  sx_ = std::move(r.sx);
  sy_ = std::move(r.sy);
  sz_ = std::move(r.sz);
  double fastest = 0;
  for (int p = 0; p < n; ++p) {
    const double speed = std::sqrt(ux_[p] * ux_[p] + uy_[p] * uy_[p] + uz_[p] * uz_[p]);
    if (!std::isfinite(speed) || !std::isfinite(sx_[p] + sy_[p] + sz_[p])) return NAN;
    fastest = std::max(fastest, speed);
  }
  return fastest;
}

void ParticleWake::advance(const Vec3& v_inf, double dt) {
  const double spreading = 2 * settings_.viscosity * dt;  // d(sigma^2)/dt = 2 nu
  double* state[6] = {field_.x.data(), field_.y.data(), field_.z.data(),
                      field_.ax.data(), field_.ay.data(), field_.az.data()};
  const double* rate[6] = {ux_.data(), uy_.data(), uz_.data(), sx_.data(), sy_.data(), sz_.data()};
  const double freestream[6] = {v_inf.x(), v_inf.y(), v_inf.z(), 0, 0, 0};
  for (int p = 0; p < field_.size(); ++p) {
    for (int c = 0; c < 6; ++c) {
      const double now = rate[c][p] + freestream[c];
      state[c][p] += dt * (has_previous_[p] ? 1.5 * now - 0.5 * previous_[c][p] : now);
      previous_[c][p] = now;
    }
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
