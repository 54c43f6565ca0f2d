#include "core/aero/particles/tree_sum.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "core/common/target_clones.hpp"

namespace flapsim {
namespace {

constexpr int G = kGroupSize;
constexpr double kParallelWork = 2e5;  // source-target pairs below which a sum runs on one thread
constexpr double kVorticityReach = 8;  // cores: zeta(8 sigma) / zeta(0) = e^-32

// One group's targets in the lanes (padding lanes repeat the first target) and its sums.
struct Lanes {
  int n = 0;
  alignas(64) double x[G], y[G], z[G], core2[G];
  alignas(64) double ux[G], uy[G], uz[G];
  alignas(64) double J[9][G];  // du_i/dx_j at [3 i + j]
};

// A group's walk of the tree: cells summed by their multipoles, leaves summed source by source.
struct Lists {
  std::vector<int> far, near, stack;
};

// far: accepted when the cell is small against its distance (theta) and at least `reach` of its largest
// core beyond the group; `theta` 0 drops such cells instead of listing them.
void walk(const SourceTree& t, double cx, double cy, double cz, double radius, double theta, double reach,
          Lists& l) {
  l.far.clear();
  l.near.clear();
  l.stack.assign(1, 0);
  while (!l.stack.empty()) {
    const int c = l.stack.back();
    l.stack.pop_back();
    const OctreeCell& cell = t.octree.cells[c];
    const double dx = cell.cx - cx, dy = cell.cy - cy, dz = cell.cz - cz;
    const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (d - radius - cell.radius >= reach * t.max_core[c] && (theta == 0 || cell.radius <= theta * (d - radius))) {
      if (theta > 0) l.far.push_back(c);
    } else if (cell.children == 0) {
      l.near.push_back(c);
    } else {
      for (int k = cell.children - 1; k >= 0; --k) l.stack.push_back(cell.first_child + k);
    }
  }
}

template <bool kGradient>
[[gnu::always_inline]] inline void far_cells(const SourceTree& t, const Lists& l, Lanes& L) {
  for (int c : l.far) {
    const OctreeCell& cell = t.octree.cells[c];
    const Multipole& m = t.moments[c];
#pragma omp simd
    for (int i = 0; i < G; ++i) {
      const PointField f = multipole_field<kGradient>(m, L.x[i] - cell.cx, L.y[i] - cell.cy, L.z[i] - cell.cz);
      L.ux[i] += f.u[0];
      L.uy[i] += f.u[1];
      L.uz[i] += f.u[2];
      if (kGradient)
#pragma GCC unroll 9
        for (int e = 0; e < 9; ++e) L.J[e][i] += f.J[e];
    }
  }
}

enum class BlobRange { near, core, far };  // series and closed forms; closed forms; point vortex

// Particles: u += F alpha x r, du_i/dx_j += F (alpha x e_j)_i - G (alpha x r)_i r_j (gaussian_blob.hpp),
// from the blob at (px, py, pz) of strength a and constants kc.
template <bool kGradient, BlobRange kRange>
[[gnu::always_inline]] inline void blob_lanes(double px, double py, double pz, double ax, double ay, double az,
                                              const BlobConstants& kc, Lanes& L) {
#pragma omp simd
  for (int i = 0; i < G; ++i) {
    const double dx = L.x[i] - px, dy = L.y[i] - py, dz = L.z[i] - pz;
    const double r2 = dx * dx + dy * dy + dz * dz;
    double F, Gr;
    if (kRange == BlobRange::far)
      point_factors(r2, F, Gr);
    else
      blob_factors<kRange == BlobRange::near>(r2, kc, F, Gr);
    const double cx = ay * dz - az * dy, cy = az * dx - ax * dz, cz = ax * dy - ay * dx;  // alpha x r
    L.ux[i] += F * cx;
    L.uy[i] += F * cy;
    L.uz[i] += F * cz;
    if (kGradient) {
      const double gx = Gr * cx, gy = Gr * cy, gz = Gr * cz, fx = F * ax, fy = F * ay, fz = F * az;
      L.J[0][i] -= gx * dx;
      L.J[1][i] -= fz + gx * dy;
      L.J[2][i] += fy - gx * dz;
      L.J[3][i] += fz - gy * dx;
      L.J[4][i] -= gy * dy;
      L.J[5][i] -= fx + gy * dz;
      L.J[6][i] -= fy + gz * dx;
      L.J[7][i] += fx - gz * dy;
      L.J[8][i] -= gz * dz;
    }
  }
}

// The least of a group's lane values, by halving: the vectorised reduction of `omp simd` ends in a chain
// of scalar minima over the lanes, which was a tenth of the blob kernel's time.
[[gnu::always_inline]] inline double lane_min(double* v) {
#pragma GCC unroll 4
  for (int w = G / 2; w > 0; w /= 2)
#pragma omp simd
    for (int i = 0; i < w; ++i) v[i] = v[i + w] < v[i] ? v[i + w] : v[i];
  return v[0];
}

// How near the group's nearest target comes to each blob picks the work: the series near its centre only
// for a blob some target is that close to (itself, a near neighbour), the closed forms serving every other
// lane with the same bits; the point vortex when every target is beyond rho = 7.
template <bool kGradient>
[[gnu::always_inline]] inline void blob_group(const BlobTree& t, const Lists& l, Lanes& L) {
  far_cells<kGradient>(t, l, L);
  for (int c : l.near)
    for (int k = t.octree.cells[c].begin; k < t.octree.cells[c].end; ++k) {
      const double px = t.x[k], py = t.y[k], pz = t.z[k], ax = t.ax[k], ay = t.ay[k], az = t.az[k];
      const BlobConstants kc = t.k[k];
      alignas(64) double s[G];  // rho^2 / 2 of each lane
#pragma omp simd
      for (int i = 0; i < G; ++i) {
        const double dx = L.x[i] - px, dy = L.y[i] - py, dz = L.z[i] - pz;
        s[i] = (dx * dx + dy * dy + dz * dz) * kc.h;
      }
      const double nearest = lane_min(s);
      if (nearest < blob_detail::kSeriesEnd)
        blob_lanes<kGradient, BlobRange::near>(px, py, pz, ax, ay, az, kc, L);
      else if (nearest < kPointFrom)
        blob_lanes<kGradient, BlobRange::core>(px, py, pz, ax, ay, az, kc, L);
      else
        blob_lanes<kGradient, BlobRange::far>(px, py, pz, ax, ay, az, kc, L);
    }
}

// Segments: biot_savart.hpp's u = g K c, c = r0 x r1, K = (r0 . r1 / n1 - r0 . r2 / n2) / D,
// D = max(|c|^2, rc^2 |r0|^2), rc the larger of the segment's and the target's core; du_i/dx_j =
// g [K (r0 x e_j)_i + c_i dK/dx_j].
template <bool kGradient>
[[gnu::always_inline]] inline void segment_group(const SegmentTree& t, const Lists& l, Lanes& L) {
  far_cells<kGradient>(t, l, L);
  for (int c : l.near)
    for (int k = t.octree.cells[c].begin; k < t.octree.cells[c].end; ++k) {
      const double x0 = t.x0[k], y0 = t.y0[k], z0 = t.z0[k], x1 = t.x1[k], y1 = t.y1[k], z1 = t.z1[k];
      const double ox = x1 - x0, oy = y1 - y0, oz = z1 - z0, g = t.strength[k];
      const double r02 = ox * ox + oy * oy + oz * oz, segment_core2 = t.core2[k];
#pragma omp simd
      for (int i = 0; i < G; ++i) {
        const double core = (L.core2[i] > segment_core2 ? L.core2[i] : segment_core2) * r02;
        const double r1x = L.x[i] - x0, r1y = L.y[i] - y0, r1z = L.z[i] - z0;
        const double r2x = L.x[i] - x1, r2y = L.y[i] - y1, r2z = L.z[i] - z1;
        const double cx = oy * r1z - oz * r1y, cy = oz * r1x - ox * r1z, cz = ox * r1y - oy * r1x;
        const double cc = cx * cx + cy * cy + cz * cz;
        const double n1r = std::sqrt(r1x * r1x + r1y * r1y + r1z * r1z), n2r = std::sqrt(r2x * r2x + r2y * r2y + r2z * r2z);
        const double n1 = n1r > 1e-100 ? n1r : 1e-100, n2 = n2r > 1e-100 ? n2r : 1e-100;  // a target on an end
        const bool outside = cc > core;
        const double D = outside ? cc : core;
        const double d1 = ox * r1x + oy * r1y + oz * r1z, d2 = ox * r2x + oy * r2y + oz * r2z;
        const double inv = 1.0 / (n1 * n2 * D);
        const double K = (d1 * n2 - d2 * n1) * inv;
        L.ux[i] += g * K * cx;
        L.uy[i] += g * K * cy;
        L.uz[i] += g * K * cz;
        if (kGradient) {
          const double i1 = n2 * D * inv, i2 = n1 * D * inv, iD = n1 * n2 * inv;
          const double e1 = d1 * i1 * i1 * i1, e2 = d2 * i2 * i2 * i2, N = d1 * i1 - d2 * i2;
          // grad D = 2 c x r0 outside the core, 0 inside.
          const double f = outside ? 2 * N * iD * iD : 0.0;
          const double kx = (ox * (i1 - i2) - e1 * r1x + e2 * r2x) * iD - f * (cy * oz - cz * oy);
          const double ky = (oy * (i1 - i2) - e1 * r1y + e2 * r2y) * iD - f * (cz * ox - cx * oz);
          const double kz = (oz * (i1 - i2) - e1 * r1z + e2 * r2z) * iD - f * (cx * oy - cy * ox);
          const double gK = g * K, gx = g * cx, gy = g * cy, gz = g * cz;
          L.J[0][i] += gx * kx;
          L.J[1][i] += -gK * oz + gx * ky;
          L.J[2][i] += gK * oy + gx * kz;
          L.J[3][i] += gK * oz + gy * kx;
          L.J[4][i] += gy * ky;
          L.J[5][i] += -gK * ox + gy * kz;
          L.J[6][i] += -gK * oy + gz * kx;
          L.J[7][i] += gK * ox + gz * ky;
          L.J[8][i] += gz * kz;
        }
      }
    }
}

// The vorticity sum alpha zeta (ux.. hold it; the strengths are stored divided by 4 pi).
[[gnu::always_inline]] inline void vorticity_group(const BlobTree& t, const Lists& l, Lanes& L) {
  for (int c : l.near)
    for (int k = t.octree.cells[c].begin; k < t.octree.cells[c].end; ++k) {
      const double px = t.x[k], py = t.y[k], pz = t.z[k], ax = t.ax[k], ay = t.ay[k], az = t.az[k];
      const BlobConstants kc = t.k[k];
#pragma omp simd
      for (int i = 0; i < G; ++i) {
        const double dx = L.x[i] - px, dy = L.y[i] - py, dz = L.z[i] - pz;
        const double zeta = 4 * M_PI * blob_smoothing(dx * dx + dy * dy + dz * dz, kc);
        L.ux[i] += zeta * ax;
        L.uy[i] += zeta * ay;
        L.uz[i] += zeta * az;
      }
    }
}

FLAPSIM_TARGET_CLONES void blob_velocity(const BlobTree& t, const Lists& l, Lanes& L) { blob_group<false>(t, l, L); }
FLAPSIM_TARGET_CLONES void blob_gradient(const BlobTree& t, const Lists& l, Lanes& L) { blob_group<true>(t, l, L); }
FLAPSIM_TARGET_CLONES void segment_velocity(const SegmentTree& t, const Lists& l, Lanes& L) {
  segment_group<false>(t, l, L);
}
FLAPSIM_TARGET_CLONES void segment_gradient(const SegmentTree& t, const Lists& l, Lanes& L) {
  segment_group<true>(t, l, L);
}
FLAPSIM_TARGET_CLONES void blob_vorticity(const BlobTree& t, const Lists& l, Lanes& L) { vorticity_group(t, l, L); }

// Walks and sums every group (threads over groups), `evaluate(lists, lanes)` summing one group; the mirror
// reflects the targets before and the sums after: u_image = M u(M P), grad u_image = M grad u(M P) M.
template <class Evaluate>
TreeSumCounts sum_groups(const SourceTree& t, const TreeTargets& tg, double theta, double reach, bool mirror,
                         Evaluate evaluate, InducedField& out) {
  TreeSumCounts total;
  if (t.size() == 0 || tg.x.empty()) return total;
  const TargetGroups& g = *tg.groups;
  const double m = mirror ? -1.0 : 1.0;
  const double flip[9] = {1, m, 1, m, 1, m, 1, m, 1};  // M J M: entries with one y index change sign
  const bool parallel = g.groups() > 1 && static_cast<double>(tg.x.size()) * t.size() > kParallelWork;
#pragma omp parallel if (parallel)
  {
    Lists lists;
    Lanes L;
    TreeSumCounts counts;
#pragma omp for schedule(dynamic, 1)
    for (int gi = 0; gi < g.groups(); ++gi) {
      const int first = g.first[gi];
      L.n = g.first[gi + 1] - first;
      for (int i = 0; i < G; ++i) {
        const int p = g.order[first + (i < L.n ? i : 0)];
        L.x[i] = tg.x[p];
        L.y[i] = m * tg.y[p];
        L.z[i] = tg.z[p];
        L.core2[i] = tg.core.empty() ? 0.0 : tg.core[p] * tg.core[p];
        L.ux[i] = L.uy[i] = L.uz[i] = 0;
        for (auto& row : L.J) row[i] = 0;
      }
      walk(t, g.cx[gi], m * g.cy[gi], g.cz[gi], g.radius[gi], theta, reach, lists);
      evaluate(lists, L);
      for (int c : lists.near) counts.pairs += static_cast<long long>(t.octree.cells[c].end - t.octree.cells[c].begin) * L.n;
      counts.cells += static_cast<long long>(lists.far.size()) * L.n;
      for (int i = 0; i < L.n; ++i) {
        const int p = g.order[first + i];
        out.ux[p] += L.ux[i];
        out.uy[p] += m * L.uy[i];
        out.uz[p] += L.uz[i];
        if (tg.gradient)
          for (int e = 0; e < 9; ++e) out.grad[e][p] += flip[e] * L.J[e][i];
      }
    }
#pragma omp critical
    total += counts;
  }
  return total;
}

}  // namespace

TargetGroups group_targets(std::span<const double> x, std::span<const double> y, std::span<const double> z) {
  TargetGroups g;
  g.order = morton_order(x, y, z);
  const int n = static_cast<int>(g.order.size());
  for (int first = 0; first < n; first += G) {
    const int last = std::min(first + G, n);
    double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (int k = first; k < last; ++k) {
      const double p[3] = {x[g.order[k]], y[g.order[k]], z[g.order[k]]};
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], p[a]);
        hi[a] = std::max(hi[a], p[a]);
      }
    }
    const double c[3] = {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])};
    double r = 0;
    for (int k = first; k < last; ++k) {
      const double dx = x[g.order[k]] - c[0], dy = y[g.order[k]] - c[1], dz = z[g.order[k]] - c[2];
      r = std::max(r, std::sqrt(dx * dx + dy * dy + dz * dz));
    }
    g.first.push_back(first);
    g.cx.push_back(c[0]);
    g.cy.push_back(c[1]);
    g.cz.push_back(c[2]);
    g.radius.push_back(r);
  }
  g.first.push_back(n);
  return g;
}

void InducedField::assign(int n, bool gradient) {
  for (auto* v : {&ux, &uy, &uz}) v->assign(n, 0.0);
  for (auto& v : grad) v.assign(gradient ? n : 0, 0.0);
}

TreeSumCounts add_induced(const BlobTree& t, const TreeTargets& tg, const TreeSumSettings& s, InducedField& out) {
  return sum_groups(t, tg, s.theta, kPointVortexRadius, s.mirror, [&](const Lists& l, Lanes& L) {
    tg.gradient ? blob_gradient(t, l, L) : blob_velocity(t, l, L);
  }, out);
}

TreeSumCounts add_induced(const SegmentTree& t, const TreeTargets& tg, const TreeSumSettings& s, InducedField& out) {
  return sum_groups(t, tg, s.theta, 1.0, s.mirror, [&](const Lists& l, Lanes& L) {
    tg.gradient ? segment_gradient(t, l, L) : segment_velocity(t, l, L);
  }, out);
}

void add_vorticity(const BlobTree& t, const TreeTargets& tg, std::span<double> wx, std::span<double> wy,
                   std::span<double> wz) {
  InducedField w;
  w.assign(static_cast<int>(tg.x.size()), false);
  const TreeTargets points{tg.x, tg.y, tg.z, tg.groups};
  sum_groups(t, points, 0.0, kVorticityReach, false, [&](const Lists& l, Lanes& L) { blob_vorticity(t, l, L); }, w);
  for (std::size_t k = 0; k < wx.size(); ++k) {
    wx[k] += w.ux[k];
    wy[k] += w.uy[k];
    wz[k] += w.uz[k];
  }
}

}  // namespace flapsim
