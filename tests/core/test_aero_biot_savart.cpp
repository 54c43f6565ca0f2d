// Biot-Savart segments and the structured-sheet kernel: closed forms (Katz & Plotkin 2001, sec. 2.11 and
// eq. 10.115), the Rankine cut-off, the sheet kernel against a plain ring-by-ring sum, mirror images and
// thread-count independence.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <vector>

#include "core/aero/biot_savart.hpp"
#include "core/kinematics/frames.hpp"

using namespace flapsim;

namespace {

// A small curved sheet with uneven ring strengths: nodes (rows+1) x (cols+1), padded for the kernel.
struct TestSheet {
  int rows = 3, cols = 4;
  std::vector<double> x, y, z, gamma, span, stream;
  TestSheet() {
    const int nodes = (rows + 1) * (cols + 1), padded = nodes + kernel_padding(cols);
    x.assign(padded, 0.0);
    y.assign(padded, 0.0);
    z.assign(padded, 0.0);
    for (int r = 0; r <= rows; ++r)
      for (int c = 0; c <= cols; ++c) {
        const int k = r * (cols + 1) + c;
        x[k] = 0.3 * r + 0.05 * c * c;
        y[k] = 0.2 + 0.25 * c;
        z[k] = 0.04 * r * r - 0.03 * c;
      }
    for (int k = 0; k < rows * cols; ++k) gamma.push_back(std::sin(1.0 + k) + 0.3 * k);
    span.assign(padded, 0.0);
    stream.assign(padded, 0.0);
    sheet_segment_strengths(gamma, rows, cols, span, stream);
  }
  SheetView view(double core_radius) const {
    return {rows, cols, x.data(), y.data(), z.data(), span.data(), stream.data(), core_radius};
  }
  Vec3 node(int r, int c) const {
    const int k = r * (cols + 1) + c;
    return {x[k], y[k], z[k]};
  }
  // Plain sum: every ring's four segments (shared edges twice), with the ring orientation of biot_savart.hpp.
  Vec3 ring_sum(const Vec3& p, double rc, const Mat3& reflect = Mat3::Identity(), double sign = 1.0) const {
    Vec3 u = Vec3::Zero();
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) {
        const double g = sign * gamma[r * cols + c];
        const Vec3 a = reflect * node(r, c), b = reflect * node(r, c + 1), d = reflect * node(r + 1, c + 1),
                   e = reflect * node(r + 1, c);
        u += segment_velocity(a, b, g, p, rc) + segment_velocity(b, d, g, p, rc) + segment_velocity(d, e, g, p, rc) +
             segment_velocity(e, a, g, p, rc);
      }
    return u;
  }
};

std::vector<Vec3> some_targets() {
  std::vector<Vec3> t;
  for (int k = 0; k < 37; ++k) t.emplace_back(-0.5 + 0.07 * k, 0.1 + 0.031 * k, 0.2 * std::sin(0.7 * k));
  t.emplace_back(0.3, 0.45, 0.04);  // on a node of the sheet
  return t;
}

}  // namespace

TEST(BiotSavart, FiniteSegmentMatchesClosedForm) {
  // Katz & Plotkin (2.68): |u| = G / (4 pi h) (cos b1 - cos b2); for a segment along +y seen from +x the
  // velocity points along y x x = -z.
  const double G = 2.5, L = 0.7, h = 0.3;
  const Vec3 u = segment_velocity({0, -L, 0}, {0, L, 0}, G, {h, 0, 0}, 0.0);
  const double expected = G / (4 * M_PI * h) * 2 * L / std::hypot(L, h);
  EXPECT_NEAR(u.z(), -expected, 1e-14);
  EXPECT_NEAR(u.x(), 0.0, 1e-15);
  EXPECT_NEAR(u.y(), 0.0, 1e-15);
  // A very long segment is the infinite line, G / (2 pi h).
  const Vec3 line = segment_velocity({0, -1e6, 0}, {0, 1e6, 0}, G, {0, 0, h}, 0.0);
  EXPECT_NEAR(line.x(), G / (2 * M_PI * h), 1e-9);
}

TEST(BiotSavart, RankineCoreIsSolidBodyInsideAndExactOutside) {
  const double G = 1.0, rc = 0.1;
  const Vec3 a(0, -50, 0), b(0, 50, 0);
  // Outside the core the cut-off changes nothing.
  EXPECT_EQ(segment_velocity(a, b, G, {0, 0, 0.25}, rc), segment_velocity(a, b, G, {0, 0, 0.25}, 0.0));
  // Inside, the speed grows linearly from zero: half the radius, half the edge speed G / (2 pi rc).
  const double edge = G / (2 * M_PI * rc);
  EXPECT_NEAR(segment_velocity(a, b, G, {0, 0, rc / 2}, rc).norm(), edge / 2, 1e-5 * edge);  // a finite segment: 1e-6 short
  EXPECT_NEAR(segment_velocity(a, b, G, {0, 0, rc}, rc).norm(), edge, 1e-5 * edge);
  // On the segment's line, and on its end points: nothing, and finite.
  EXPECT_EQ(segment_velocity(a, b, G, {0, 0, 0}, rc).norm(), 0.0);
  EXPECT_EQ(segment_velocity(a, b, G, b, 0.0).norm(), 0.0);
  EXPECT_EQ(segment_velocity(a, b, G, {0, 80, 0}, 0.0).norm(), 0.0);
}

TEST(BiotSavart, SheetKernelMatchesRingByRingSum) {
  const TestSheet s;
  const auto targets = some_targets();
  for (double rc : {0.0, 0.05}) {
    const SheetView v = s.view(rc);
    BiotSavart bs;
    std::vector<Vec3> u(targets.size(), Vec3::Zero());
    bs.add(std::span<const SheetView>(&v, 1), targets, Images::none, u);
    for (std::size_t k = 0; k < targets.size(); ++k) {
      const Vec3 expected = s.ring_sum(targets[k], rc);
      EXPECT_LT((u[k] - expected).norm(), 1e-12 * (1 + expected.norm())) << "target " << k << ", core " << rc;
      EXPECT_TRUE(u[k].allFinite());
    }
    // Distinct segments: (rows+1) cols spanwise + rows (cols+1) streamwise, per target.
    EXPECT_EQ(bs.evaluations(), static_cast<long long>(targets.size()) * (4 * 4 + 3 * 5));
  }
}

TEST(BiotSavart, ImagesAreTheReflectedSheetWithOppositeOrientation) {
  const TestSheet s;
  const SheetView v = s.view(0.02);
  const auto targets = some_targets();
  BiotSavart bs;
  std::vector<Vec3> only(targets.size(), Vec3::Zero()), both(targets.size(), Vec3::Zero()),
      none(targets.size(), Vec3::Zero());
  bs.add(std::span<const SheetView>(&v, 1), targets, Images::only, only);
  bs.add(std::span<const SheetView>(&v, 1), targets, Images::both, both);
  bs.add(std::span<const SheetView>(&v, 1), targets, Images::none, none);
  for (std::size_t k = 0; k < targets.size(); ++k) {
    // The mirror wing: nodes reflected in y, ring strengths negated (its rings run the other way round).
    const Vec3 expected = s.ring_sum(targets[k], 0.02, mirror_y(), -1.0);
    EXPECT_LT((only[k] - expected).norm(), 1e-12 * (1 + expected.norm()));
    EXPECT_LT((both[k] - none[k] - only[k]).norm(), 1e-14 * (1 + both[k].norm()));
  }
}

TEST(BiotSavart, SameResultForAnyThreadCount) {
  const TestSheet s;
  const SheetView v = s.view(0.01);
  const auto targets = some_targets();
  std::vector<std::vector<Vec3>> results;
  const int saved = omp_get_max_threads();
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    BiotSavart bs;
    std::vector<Vec3> u(targets.size(), Vec3::Zero());
    bs.add(std::span<const SheetView>(&v, 1), targets, Images::both, u);
    results.push_back(u);
  }
  omp_set_num_threads(saved);
  for (std::size_t k = 0; k < targets.size(); ++k) {
    EXPECT_EQ(results[0][k], results[1][k]);  // bitwise
    EXPECT_EQ(results[0][k], results[2][k]);
  }
}

TEST(BiotSavart, UniformRingsLeaveOnlyTheSheetEdge) {
  // Equal neighbouring rings cancel on their shared edges: only the perimeter carries vorticity.
  const std::vector<double> gamma(6, 2.0);  // 2 x 3 rings
  std::vector<double> span(40, 0.0), stream(40, 0.0);
  sheet_segment_strengths(gamma, 2, 3, span, stream);
  const double g = 2.0 / (4 * M_PI);
  for (int c = 0; c < 3; ++c) {
    EXPECT_DOUBLE_EQ(span[0 * 4 + c], g);   // leading edge
    EXPECT_DOUBLE_EQ(span[1 * 4 + c], 0.0);  // interior
    EXPECT_DOUBLE_EQ(span[2 * 4 + c], -g);  // trailing edge
  }
  for (int r = 0; r < 2; ++r) {
    EXPECT_DOUBLE_EQ(stream[r * 4 + 0], -g);  // inboard side runs forward
    EXPECT_DOUBLE_EQ(stream[r * 4 + 1], 0.0);
    EXPECT_DOUBLE_EQ(stream[r * 4 + 3], g);   // outboard side runs aft
  }
  EXPECT_DOUBLE_EQ(span[3], 0.0);  // row-end filler
}
