// The far field of a cell of the tree code: its vorticity as vector charges of the Laplace kernel,
// expanded to quadrupole order about the cell's centre c (Barnes & Hut 1986; Greengard & Rokhlin 1987 for
// the expansion). A particle is a point charge alpha; a segment A -> B of circulation Gamma a line charge
// of total Gamma (B - A). With d = y - c the offset of a charge and X = x - c that of the target,
//
//   Phi_a(x) = sum alpha_a / |x - y| = m0_a / R - m1_ai D_i + 1/2 Q_aij D_ij + O((b / R)^3),
//   u = 1/(4 pi) curl Phi,     (grad u)^T a from the Hessians of Phi_a,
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

namespace multipole_detail {

// One component a of Phi: its gradient g and, when `stretch`, the Hessian times w (accumulated into hw).
[[gnu::always_inline]] inline void component(const double m, const double* p, const double* Q, double X, double Y,
                                             double Z, double iR3, double iR5, double iR7, double iR9, double* g,
                                             bool stretch, const double* w, double* hw) {
  const double pX = p[0] * X + p[1] * Y + p[2] * Z;
  const double QX0 = Q[0] * X + Q[1] * Y + Q[2] * Z, QX1 = Q[1] * X + Q[3] * Y + Q[4] * Z,
               QX2 = Q[2] * X + Q[4] * Y + Q[5] * Z;
  const double XQX = X * QX0 + Y * QX1 + Z * QX2;
  const double A = -m * iR3 - 3 * pX * iR5 - 7.5 * XQX * iR7;
  g[0] = A * X + iR3 * p[0] + 3 * iR5 * QX0;
  g[1] = A * Y + iR3 * p[1] + 3 * iR5 * QX1;
  g[2] = A * Z + iR3 * p[2] + 3 * iR5 * QX2;
  if (!stretch) return;
  // Hessian: B X X^T + A I - 3/R^5 (p X^T + X p^T) - 15/R^7 (QX X^T + X QX^T) + 3/R^5 Q.
  const double B = 3 * m * iR5 + 15 * pX * iR7 + 52.5 * XQX * iR9;
  const double Xw = X * w[0] + Y * w[1] + Z * w[2], pw = p[0] * w[0] + p[1] * w[1] + p[2] * w[2];
  const double QXw = QX0 * w[0] + QX1 * w[1] + QX2 * w[2];
  const double Qw0 = Q[0] * w[0] + Q[1] * w[1] + Q[2] * w[2], Qw1 = Q[1] * w[0] + Q[3] * w[1] + Q[4] * w[2],
               Qw2 = Q[2] * w[0] + Q[4] * w[1] + Q[5] * w[2];
  const double cX = B * Xw - 3 * iR5 * pw - 15 * iR7 * QXw, cp = -3 * iR5 * Xw, cQX = -15 * iR7 * Xw, cQ = 3 * iR5;
  hw[0] += cX * X + A * w[0] + cp * p[0] + cQX * QX0 + cQ * Qw0;
  hw[1] += cX * Y + A * w[1] + cp * p[1] + cQX * QX1 + cQ * Qw1;
  hw[2] += cX * Z + A * w[2] + cp * p[2] + cQX * QX2 + cQ * Qw2;
}

}  // namespace multipole_detail

// Adds the velocity at offset (X, Y, Z) from the cell's centre (charges stored divided by 4 pi) and, with
// kStretch, the stretching (grad u)^T a of a target of strength a.
template <bool kStretch>
[[gnu::always_inline]] inline void add_multipole_field(const Multipole& m, double X, double Y, double Z, double ax, double ay,
                                            double az, double& ux, double& uy, double& uz, double& sx, double& sy,
                                            double& sz) {
  const double R2 = X * X + Y * Y + Z * Z;
  const double iR = 1.0 / std::sqrt(R2), iR2 = iR * iR, iR3 = iR * iR2, iR5 = iR3 * iR2, iR7 = iR5 * iR2,
               iR9 = iR7 * iR2;
  // w for component a is row a of the cross-product matrix of the target strength: (a x .)_a.
  const double w[3][3] = {{0, -az, ay}, {az, 0, -ax}, {-ay, ax, 0}};
  double g[3][3], hw[3] = {0, 0, 0};
#pragma GCC unroll 3
  for (int a = 0; a < 3; ++a)
    multipole_detail::component(m.m0[a], m.m1[a], m.q[a], X, Y, Z, iR3, iR5, iR7, iR9, g[a], kStretch, w[a], hw);
  // u = curl Phi / (4 pi); the charges are stored divided by 4 pi.
  ux += g[2][1] - g[1][2];
  uy += g[0][2] - g[2][0];
  uz += g[1][0] - g[0][1];
  if (kStretch) {
    sx += hw[0];
    sy += hw[1];
    sz += hw[2];
  }
}

}  // namespace flapsim
