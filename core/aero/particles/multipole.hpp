// The far field of a cell of the tree code: its vorticity as vector charges of the Laplace kernel,
// expanded to quadrupole order about the cell's centre c (Barnes & Hut 1986; Greengard & Rokhlin 1987 for
// the expansion). A particle is a point charge alpha; a segment A -> B of circulation Gamma a line charge
// of total Gamma (B - A). With d = y - c the offset of a charge and X = x - c that of the target,
//
//   Phi_a(x) = sum alpha_a / |x - y| = m0_a / R - m1_ai D_i + 1/2 Q_aij D_ij + O((b / R)^3),
//   u = 1/(4 pi) curl Phi,     grad u from the Hessians of Phi_a,
//
// m0_a = sum alpha_a, m1_ai = sum alpha_a d_i, Q_aij the traceless part of sum alpha_a (d_i d_j + h_i h_j / 3)
// (h = (B - A) / 2 for a segment; the trace multiplies the Laplacian of 1/R and drops out), D_i.. the
// derivatives of 1/R. Beyond a few cores a particle's and a segment's fields are those of their charges
// (gaussian_blob.hpp, biot_savart.hpp), so these expansions are the far field of both.
#pragma once

#include <cmath>

namespace flapsim {

struct Multipole {
  double m0[3] = {};     // sum alpha_a, m^3/s
  double m1[3][3] = {};  // [a][i]: sum alpha_a d_i
  double q[3][6] = {};   // [a][xx, xy, xz, yy, yz, zz]: traceless second moments
};

// Adds a charge alpha at offset d from the centre, spread uniformly along d +- h (h = 0 for a point).
void add_charge(Multipole& m, const double d[3], const double alpha[3], const double h[3]);
// Makes the second moments traceless; call once after the last add_charge().
void remove_trace(Multipole& m);

// The velocity and its gradient at a point, J_ij = du_i/dx_j at [3 i + j]. No initialisers: a returned
// aggregate that is zeroed first is a block copy, which keeps the tree's lane loop from vectorising.
struct PointField {
  double u[3];
  double J[9];  // set by multipole_field<true> only
};

namespace multipole_detail {

// One component a of Phi: its gradient g and, with `hessian`, its Hessian H (xx xy xz yy yz zz).
[[gnu::always_inline]] inline void component(const double m, const double* p, const double* Q, double X, double Y,
                                             double Z, double iR3, double iR5, double iR7, double iR9, double* g,
                                             bool hessian, double* H) {
  const double pX = p[0] * X + p[1] * Y + p[2] * Z;
  const double QX0 = Q[0] * X + Q[1] * Y + Q[2] * Z, QX1 = Q[1] * X + Q[3] * Y + Q[4] * Z,
               QX2 = Q[2] * X + Q[4] * Y + Q[5] * Z;
  const double XQX = X * QX0 + Y * QX1 + Z * QX2;
  const double A = -m * iR3 - 3 * pX * iR5 - 7.5 * XQX * iR7;
  g[0] = A * X + iR3 * p[0] + 3 * iR5 * QX0;
  g[1] = A * Y + iR3 * p[1] + 3 * iR5 * QX1;
  g[2] = A * Z + iR3 * p[2] + 3 * iR5 * QX2;
  if (!hessian) return;
  // B X X^T + A I - 3/R^5 (p X^T + X p^T) - 15/R^7 (QX X^T + X QX^T) + 3/R^5 Q.
  const double B = 3 * m * iR5 + 15 * pX * iR7 + 52.5 * XQX * iR9, cp = -3 * iR5, cq = -15 * iR7, cQ = 3 * iR5;
  const double x[3] = {X, Y, Z}, qx[3] = {QX0, QX1, QX2};
  constexpr int kI[6] = {0, 0, 0, 1, 1, 2}, kJ[6] = {0, 1, 2, 1, 2, 2};
#pragma GCC unroll 6
  for (int e = 0; e < 6; ++e) {
    const int k = kI[e], l = kJ[e];
    H[e] = B * x[k] * x[l] + (k == l ? A : 0.0) + cp * (p[k] * x[l] + p[l] * x[k]) + cq * (qx[k] * x[l] + qx[l] * x[k]) +
           cQ * Q[e];
  }
}

// Entry (b, j) of a symmetric 3 x 3 matrix stored xx xy xz yy yz zz.
constexpr int sym(int b, int j) {
  const int lo = b < j ? b : j, hi = b < j ? j : b;
  return lo == 0 ? hi : lo == 1 ? 2 + hi : 5;
}

}  // namespace multipole_detail

// The velocity (and, with kGradient, its gradient) at offset (X, Y, Z) from the cell's centre: u = curl Phi /
// (4 pi), du_i/dx_j = eps_ibk d_b d_j Phi_k / (4 pi); the charges are stored divided by 4 pi.
template <bool kGradient>
[[gnu::always_inline]] inline PointField multipole_field(const Multipole& m, double X, double Y, double Z) {
  using multipole_detail::sym;
  const double R2 = X * X + Y * Y + Z * Z;
  const double iR = 1.0 / std::sqrt(R2), iR2 = iR * iR, iR3 = iR * iR2, iR5 = iR3 * iR2, iR7 = iR5 * iR2,
               iR9 = iR7 * iR2;
  double g[3][3], H[3][6];
#pragma GCC unroll 3
  for (int a = 0; a < 3; ++a)
    multipole_detail::component(m.m0[a], m.m1[a], m.q[a], X, Y, Z, iR3, iR5, iR7, iR9, g[a], kGradient, H[a]);
  PointField f;
  f.u[0] = g[2][1] - g[1][2];
  f.u[1] = g[0][2] - g[2][0];
  f.u[2] = g[1][0] - g[0][1];
  if (kGradient)
#pragma GCC unroll 3
    for (int j = 0; j < 3; ++j) {
      f.J[j] = H[2][sym(1, j)] - H[1][sym(2, j)];
      f.J[3 + j] = H[0][sym(2, j)] - H[2][sym(0, j)];
      f.J[6 + j] = H[1][sym(0, j)] - H[0][sym(1, j)];
    }
  return f;
}

}  // namespace flapsim
