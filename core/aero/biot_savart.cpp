#include "core/aero/biot_savart.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "core/common/target_clones.hpp"

namespace flapsim {
namespace {

constexpr int kLanes = 8;                       // block width of the kernel's fixed-lane sums
constexpr double kInv4Pi = 0.25 / M_PI;
constexpr double kTiny = 1e-300;                // floor of the denominator: a target on a node gets 0, not NaN
constexpr double kParallelWork = 1e6;           // segment-target pairs below which add() runs on one thread

int round_up(int n) { return (n + kLanes - 1) / kLanes * kLanes; }

// One segment's contribution (strength already divided by 4 pi): the formula of biot_savart.hpp with
// n1 = |r1|, n2 = |r2| given, using d1/n1 - d2/n2 = (d1 n2 - d2 n1) / (n1 n2) to need one division.
inline void segment_kernel(double r1x, double r1y, double r1z, double n1, double r2x, double r2y, double r2z,
                           double n2, double core2, double strength, double& ux, double& uy, double& uz) {
  const double cx = r1y * r2z - r1z * r2y, cy = r1z * r2x - r1x * r2z, cz = r1x * r2y - r1y * r2x;
  const double c2 = cx * cx + cy * cy + cz * cz;
  const double r0x = r1x - r2x, r0y = r1y - r2y, r0z = r1z - r2z;
  const double r02 = r0x * r0x + r0y * r0y + r0z * r0z;
  const double d1 = r0x * r1x + r0y * r1y + r0z * r1z, d2 = r0x * r2x + r0y * r2y + r0z * r2z;
  const double den = std::max(n1 * n2 * std::max(c2, core2 * r02), kTiny);
  const double k = strength * (d1 * n2 - d2 * n1) / den;
  ux = k * cx;
  uy = k * cy;
  uz = k * cz;
}

// Sum over segments k = 0 .. count-1 running from scratch node k to node k + offset, in blocks of kLanes
// with one accumulator per lane, then the lanes in order: independent of the vector width. The cut-off
// radius^2 is core2, or core2s[k] with kPerSegment.
template <bool kPerSegment>
inline __attribute__((always_inline)) void add_segments(const double* __restrict rx, const double* __restrict ry, const double* __restrict rz,
                  const double* __restrict rn, const double* __restrict strength, int count, int offset,
                  double core2, const double* __restrict core2s, double* __restrict u) {
  double ax[kLanes] = {}, ay[kLanes] = {}, az[kLanes] = {};
  for (int k0 = 0; k0 < count; k0 += kLanes) {
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {
      const int a = k0 + l, b = a + offset;
      double ux, uy, uz;
      segment_kernel(rx[a], ry[a], rz[a], rn[a], rx[b], ry[b], rz[b], rn[b], kPerSegment ? core2s[a] : core2,
                     strength[a], ux, uy, uz);
      ax[l] += ux;
      ay[l] += uy;
      az[l] += uz;
    }
  }
  for (int l = 0; l < kLanes; ++l) {
    u[0] += ax[l];
    u[1] += ay[l];
    u[2] += az[l];
  }
}

// Velocity at (px, py, pz) induced by one sheet; `r` is the thread's scratch (4 arrays of `stride`).
// The fixed lanes make all three target clones give the same bits.
FLAPSIM_TARGET_CLONES void add_sheet(const SheetView& s, double px, double py, double pz, double* r, int stride, double* u) {
  const double core2 = s.core_radius * s.core_radius;
  double* rx = r;
  double* ry = r + stride;
  double* rz = r + 2 * stride;
  double* rn = r + 3 * stride;
  const int nodes = s.nodes(), cols1 = s.cols + 1;
  const int span_count = round_up(nodes - 1), stream_count = round_up(s.rows * cols1);
  const int used = std::max(span_count + 1, stream_count + cols1);  // every node a block may touch
#pragma omp simd
  for (int k = 0; k < used; ++k) {
    rx[k] = px - s.x[k];
    ry[k] = py - s.y[k];
    rz[k] = pz - s.z[k];
    rn[k] = std::sqrt(rx[k] * rx[k] + ry[k] * ry[k] + rz[k] * rz[k]);
  }
  if (s.span_core2) {
    add_segments<true>(rx, ry, rz, rn, s.span_strength, span_count, 1, 0, s.span_core2, u);
    add_segments<true>(rx, ry, rz, rn, s.stream_strength, stream_count, cols1, 0, s.stream_core2, u);
  } else {
    add_segments<false>(rx, ry, rz, rn, s.span_strength, span_count, 1, core2, nullptr, u);
    add_segments<false>(rx, ry, rz, rn, s.stream_strength, stream_count, cols1, core2, nullptr, u);
  }
}

}  // namespace

Vec3 segment_velocity(const Vec3& a, const Vec3& b, double gamma, const Vec3& p, double core_radius) {
  const Vec3 r1 = p - a, r2 = p - b;
  double ux, uy, uz;
  segment_kernel(r1.x(), r1.y(), r1.z(), r1.norm(), r2.x(), r2.y(), r2.z(), r2.norm(), core_radius * core_radius,
                 gamma * kInv4Pi, ux, uy, uz);
  return {ux, uy, uz};
}

long long SheetView::segments() const {
  return static_cast<long long>(rows + 1) * cols + static_cast<long long>(rows) * (cols + 1);
}

int kernel_padding(int cols) { return 2 * kLanes + cols + 1; }

void sheet_segment_strengths(std::span<const double> gamma, int rows, int cols, std::span<double> span,
                             std::span<double> stream) {
  std::fill(span.begin(), span.end(), 0.0);
  std::fill(stream.begin(), stream.end(), 0.0);
  auto g = [&](int r, int c) { return (r < 0 || r >= rows || c < 0 || c >= cols) ? 0.0 : gamma[r * cols + c]; };
  const int cols1 = cols + 1;
  for (int r = 0; r <= rows; ++r)
    for (int c = 0; c < cols; ++c) span[r * cols1 + c] = kInv4Pi * (g(r, c) - g(r - 1, c));
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c <= cols; ++c) stream[r * cols1 + c] = kInv4Pi * (g(r, c - 1) - g(r, c));
}

void BiotSavart::reserve(int max_nodes, int max_cols) {
  const int need = round_up(max_nodes + kernel_padding(max_cols));
  const int threads = omp_get_max_threads();
  if (need <= scratch_nodes_ && static_cast<int>(scratch_.size()) >= threads) return;
  scratch_nodes_ = std::max(need, scratch_nodes_);
  scratch_.assign(std::max(threads, static_cast<int>(scratch_.size())), std::vector<double>(4 * scratch_nodes_, 0.0));
}

void BiotSavart::add(std::span<const SheetView> sheets, std::span<const Vec3> targets, Images images,
                     std::span<Vec3> out) {
  int max_nodes = 0, max_cols = 0;
  long long segments = 0;
  for (const SheetView& s : sheets) {
    max_nodes = std::max(max_nodes, s.nodes());
    max_cols = std::max(max_cols, s.cols);
    segments += s.segments();
  }
  reserve(max_nodes, max_cols);
  const bool direct = images != Images::only, mirrored = images != Images::none;
  const int n = static_cast<int>(targets.size());
  const int stride = scratch_nodes_;
  // Threads only when the work pays for waking them (small calls stay serial: same result either way).
  const bool parallel = static_cast<double>(n) * static_cast<double>(segments) > kParallelWork;
#pragma omp parallel if (parallel)
  {
    double* r = scratch_[omp_get_thread_num()].data();
    // Dynamic chunks: on a busy machine a thread that is switched out holds up only its chunk. Each
    // target is still summed by one thread in a fixed order, so the schedule cannot change the result.
#pragma omp for schedule(dynamic, 8)
    for (int k = 0; k < n; ++k) {
      const Vec3& p = targets[k];
      if (direct) {
        double u[3] = {0, 0, 0};
        for (const SheetView& s : sheets) add_sheet(s, p.x(), p.y(), p.z(), r, stride, u);
        out[k] += Vec3(u[0], u[1], u[2]);
      }
      if (mirrored) {
        double u[3] = {0, 0, 0};
        for (const SheetView& s : sheets) add_sheet(s, p.x(), -p.y(), p.z(), r, stride, u);
        out[k] += Vec3(u[0], -u[1], u[2]);
      }
    }
  }
  evaluations_ += segments * n * ((direct ? 1 : 0) + (mirrored ? 1 : 0));
}

}  // namespace flapsim
