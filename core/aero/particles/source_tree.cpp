#include "core/aero/particles/source_tree.hpp"

#include <algorithm>

namespace flapsim {
namespace {

constexpr double kInv4Pi = 0.25 / M_PI;

// Every cell's multipole about its centre and its largest core, from the sources' charges (divided by
// 4 pi), half-lengths and cores in tree order: each source adds to the cells above it, O(N depth).
template <class Charge>
void fill_cells(SourceTree& t, Charge charge) {
  const auto& cells = t.octree.cells;
  t.moments.assign(cells.size(), Multipole{});
  t.max_core.assign(cells.size(), 0.0);
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const OctreeCell& cell = cells[c];
    for (int k = cell.begin; k < cell.end; ++k) {
      double centre[3], alpha[3], half[3], core;
      charge(k, centre, alpha, half, core);
      const double d[3] = {centre[0] - cell.cx, centre[1] - cell.cy, centre[2] - cell.cz};
      add_charge(t.moments[c], d, alpha, half);
      t.max_core[c] = std::max(t.max_core[c], core);
    }
    remove_trace(t.moments[c]);
  }
}

}  // namespace

BlobTree build_blob_tree(const ParticleField& f, int leaf_size) {
  BlobTree t;
  t.octree = build_octree(f.x, f.y, f.z, {}, leaf_size);
  const int n = f.size();
  for (auto* v : {&t.x, &t.y, &t.z, &t.ax, &t.ay, &t.az}) v->resize(n);
  t.k.resize(n);
  for (int k = 0; k < n; ++k) {
    const int p = t.octree.order[k];
    t.x[k] = f.x[p];
    t.y[k] = f.y[p];
    t.z[k] = f.z[p];
    t.ax[k] = kInv4Pi * f.ax[p];
    t.ay[k] = kInv4Pi * f.ay[p];
    t.az[k] = kInv4Pi * f.az[p];
    t.k[k] = blob_constants(f.sigma[p]);
  }
  fill_cells(t, [&](int k, double* centre, double* alpha, double* half, double& core) {
    centre[0] = t.x[k], centre[1] = t.y[k], centre[2] = t.z[k];
    alpha[0] = t.ax[k], alpha[1] = t.ay[k], alpha[2] = t.az[k];
    half[0] = half[1] = half[2] = 0;
    core = f.sigma[t.octree.order[k]];
  });
  return t;
}

void SegmentSet::add(const Vec3& a, const Vec3& b, double gamma_over_4pi, double core_radius) {
  x0.push_back(a.x());
  y0.push_back(a.y());
  z0.push_back(a.z());
  x1.push_back(b.x());
  y1.push_back(b.y());
  z1.push_back(b.z());
  strength.push_back(gamma_over_4pi);
  core.push_back(core_radius);
}

void SegmentSet::clear() {
  for (auto* v : {&x0, &y0, &z0, &x1, &y1, &z1, &strength, &core}) v->clear();
}

SegmentTree build_segment_tree(const SegmentSet& s, int leaf_size) {
  const int n = s.size();
  std::vector<double> mx(n), my(n), mz(n), extent(n);
  for (int e = 0; e < n; ++e) {
    mx[e] = 0.5 * (s.x0[e] + s.x1[e]);
    my[e] = 0.5 * (s.y0[e] + s.y1[e]);
    mz[e] = 0.5 * (s.z0[e] + s.z1[e]);
    const double hx = s.x1[e] - mx[e], hy = s.y1[e] - my[e], hz = s.z1[e] - mz[e];
    extent[e] = std::sqrt(hx * hx + hy * hy + hz * hz);
  }
  SegmentTree t;
  t.octree = build_octree(mx, my, mz, extent, leaf_size);
  for (auto* v : {&t.x0, &t.y0, &t.z0, &t.x1, &t.y1, &t.z1, &t.strength, &t.core2}) v->resize(n);
  for (int k = 0; k < n; ++k) {
    const int e = t.octree.order[k];
    t.x0[k] = s.x0[e];
    t.y0[k] = s.y0[e];
    t.z0[k] = s.z0[e];
    t.x1[k] = s.x1[e];
    t.y1[k] = s.y1[e];
    t.z1[k] = s.z1[e];
    t.strength[k] = s.strength[e];
    t.core2[k] = s.core[e] * s.core[e];
  }
  // A segment's charge is Gamma (b - a); its strength is already Gamma / (4 pi).
  fill_cells(t, [&](int k, double* centre, double* alpha, double* half, double& core) {
    const double l[3] = {t.x1[k] - t.x0[k], t.y1[k] - t.y0[k], t.z1[k] - t.z0[k]};
    for (int a = 0; a < 3; ++a) {
      half[a] = 0.5 * l[a];
      alpha[a] = t.strength[k] * l[a];
    }
    centre[0] = t.x0[k] + half[0], centre[1] = t.y0[k] + half[1], centre[2] = t.z0[k] + half[2];
    core = std::sqrt(t.core2[k]);
  });
  return t;
}

}  // namespace flapsim
