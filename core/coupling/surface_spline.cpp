#include "core/coupling/surface_spline.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "core/common/errors.hpp"

namespace flapsim {
namespace {

struct Box {
  Vec2 lo, hi;
  double size() const { return std::max(hi.x() - lo.x(), hi.y() - lo.y()); }
};

Box bounding_box(const std::vector<Vec2>& pts) {
  Box b{pts.front(), pts.front()};
  for (const auto& p : pts) {
    b.lo = b.lo.cwiseMin(p);
    b.hi = b.hi.cwiseMax(p);
  }
  return b;
}

void require_spread(const std::vector<Vec2>& s) {
  if (s.size() < 3) throw InputError("[coupling] spline: needs at least 3 structural points, got " + std::to_string(s.size()));
  const Box b = bounding_box(s);
  const double tol = 1e-9 * b.size();
  for (std::size_t k = 2; k < s.size(); ++k)
    for (std::size_t j = 1; j < k; ++j) {
      const Vec2 u = s[j] - s[0], v = s[k] - s[0];
      if (std::abs(u.x() * v.y() - u.y() * v.x()) > tol * b.size()) return;
    }
  throw InputError("[coupling] spline: the structural points are collinear; a surface spline needs a 2-D spread");
}

// ---- Finite surface spline: a free-free Kirchhoff plate of Bogner-Fox-Schmit rectangles (C1 bicubic
// Hermite; dofs w, w_x, w_y, w_xy per node) on a uniform grid, pulled through the structural deflections by
// a penalty (Appa 1989): [K_ps / alpha + Psi_s^T Psi_s] q = Psi_s^T q_s. Coordinates are scaled by the box
// size L so that K_ps (D = 1, nu = 0.3) and the penalty are dimensionless.

// 1-D cubic Hermite basis on [0, 1] for an element of length h: value f0, slope g0 at the start, f1, g1 at
// the end; `d` = derivative order with respect to the physical coordinate (0, 1 or 2).
std::array<double, 4> hermite(double s, double h, int d) {
  if (d == 0) return {1 - 3 * s * s + 2 * s * s * s, h * (s - 2 * s * s + s * s * s), 3 * s * s - 2 * s * s * s, h * (-s * s + s * s * s)};
  if (d == 1) return {(-6 * s + 6 * s * s) / h, 1 - 4 * s + 3 * s * s, (6 * s - 6 * s * s) / h, -2 * s + 3 * s * s};
  return {(-6 + 12 * s) / (h * h), (-4 + 6 * s) / h, (6 - 12 * s) / (h * h), (-2 + 6 * s) / h};
}

class PseudoPlate {
 public:
  PseudoPlate(const Box& box, int grid) : origin_(box.lo), scale_(box.size()) {
    const Vec2 extent = (box.hi - box.lo) / scale_;
    nx_ = std::max(1, static_cast<int>(std::ceil(extent.x() * grid - 1e-9)));
    ny_ = std::max(1, static_cast<int>(std::ceil(extent.y() * grid - 1e-9)));
    a_ = extent.x() / nx_;
    b_ = extent.y() / ny_;
  }

  int dofs() const { return 4 * (nx_ + 1) * (ny_ + 1); }

  bool covers(const Vec2& p) const {
    const Vec2 u = (p - origin_) / scale_;
    const double eps = 1e-9;
    return u.x() >= -eps && u.y() >= -eps && u.x() <= nx_ * a_ + eps && u.y() <= ny_ * b_ + eps;
  }

  // Row of Psi: w at p as a combination of the plate dofs (16 non-zeros).
  void add_interpolation_row(const Vec2& p, int row, std::vector<Eigen::Triplet<double>>& out) const {
    const Vec2 u = (p - origin_) / scale_;
    const int ex = std::clamp(static_cast<int>(std::floor(u.x() / a_)), 0, nx_ - 1);
    const int ey = std::clamp(static_cast<int>(std::floor(u.y() / b_)), 0, ny_ - 1);
    const auto hx = hermite(u.x() / a_ - ex, a_, 0), hy = hermite(u.y() / b_ - ey, b_, 0);
    const auto dof = element_dofs(ex, ey);
    for (int k = 0; k < 16; ++k) out.emplace_back(row, dof[k], shape(k, hx, hy));
  }

  Eigen::SparseMatrix<double> stiffness() const {
    const Eigen::Matrix<double, 16, 16> ke = element_stiffness();
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(256 * nx_ * ny_);
    for (int ex = 0; ex < nx_; ++ex)
      for (int ey = 0; ey < ny_; ++ey) {
        const auto dof = element_dofs(ex, ey);
        for (int r = 0; r < 16; ++r)
          for (int c = 0; c < 16; ++c) t.emplace_back(dof[r], dof[c], ke(r, c));
      }
    Eigen::SparseMatrix<double> k(dofs(), dofs());
    k.setFromTriplets(t.begin(), t.end());
    return k;
  }

 private:
  // Local dof k = 4 * corner + component; corners (0,0), (1,0), (0,1), (1,1); components w, w_x, w_y, w_xy.
  std::array<int, 16> element_dofs(int ex, int ey) const {
    std::array<int, 16> d{};
    for (int corner = 0; corner < 4; ++corner) {
      const int node = (ey + corner / 2) * (nx_ + 1) + ex + corner % 2;
      for (int c = 0; c < 4; ++c) d[4 * corner + c] = 4 * node + c;
    }
    return d;
  }

  // Product of the x and y Hermite functions for local dof k (hx, hy from hermite() at one point).
  static double shape(int k, const std::array<double, 4>& hx, const std::array<double, 4>& hy) {
    const int corner = k / 4, comp = k % 4;
    const int ix = 2 * (corner % 2) + (comp == 1 || comp == 3 ? 1 : 0);
    const int iy = 2 * (corner / 2) + (comp == 2 || comp == 3 ? 1 : 0);
    return hx[ix] * hy[iy];
  }

  // Bending stiffness of one element, D = 1: integral of kappa^T C kappa with kappa = (w_xx, w_yy, 2 w_xy);
  // 4 x 4 Gauss points integrate the bicubic products exactly.
  Eigen::Matrix<double, 16, 16> element_stiffness() const {
    constexpr double nu = 0.3;
    const double g[4] = {0.5 - 0.5 * 0.8611363115940526, 0.5 - 0.5 * 0.3399810435848563,
                         0.5 + 0.5 * 0.3399810435848563, 0.5 + 0.5 * 0.8611363115940526};
    const double wg[4] = {0.5 * 0.3478548451374538, 0.5 * 0.6521451548625461, 0.5 * 0.6521451548625461,
                          0.5 * 0.3478548451374538};
    Eigen::Matrix3d c;
    c << 1, nu, 0, nu, 1, 0, 0, 0, 0.5 * (1 - nu);
    Eigen::Matrix<double, 16, 16> ke = Eigen::Matrix<double, 16, 16>::Zero();
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        const auto h0x = hermite(g[i], a_, 0), h1x = hermite(g[i], a_, 1), h2x = hermite(g[i], a_, 2);
        const auto h0y = hermite(g[j], b_, 0), h1y = hermite(g[j], b_, 1), h2y = hermite(g[j], b_, 2);
        Eigen::Matrix<double, 3, 16> bmat;
        for (int k = 0; k < 16; ++k) {
          bmat(0, k) = shape(k, h2x, h0y);
          bmat(1, k) = shape(k, h0x, h2y);
          bmat(2, k) = 2 * shape(k, h1x, h1y);
        }
        ke += wg[i] * wg[j] * a_ * b_ * bmat.transpose() * c * bmat;
      }
    return ke;
  }

  Vec2 origin_;
  double scale_;
  int nx_ = 1, ny_ = 1;
  double a_ = 1, b_ = 1;  // element sides in scaled coordinates
};

Eigen::MatrixXd finite_surface_spline(const std::vector<Vec2>& s, const std::vector<Vec2>& t, const SplineOptions& o) {
  if (!(o.alpha > 0)) throw InputError("[coupling] alpha: expected a positive penalty constant, got " + std::to_string(o.alpha));
  if (o.grid < 2 || o.grid > kMaxSplineGrid)
    throw InputError("[coupling] spline_grid: expected 2 to " + std::to_string(kMaxSplineGrid) + " elements, got " +
                     std::to_string(o.grid));
  Box box = bounding_box(s);
  const double margin = 0.1 * box.size();  // the pseudo-plate extends a little past the outermost nodes
  box.lo -= Vec2(margin, margin);
  box.hi += Vec2(margin, margin);
  const PseudoPlate plate(box, o.grid);
  for (std::size_t k = 0; k < t.size(); ++k)
    if (!plate.covers(t[k]))
      throw InputError("[coupling] spline: aerodynamic point (" + std::to_string(t[k].x()) + ", " + std::to_string(t[k].y()) +
                       ") m lies outside the pseudo-structure around the structural nodes; the structural model does not "
                       "cover the aerodynamic planform");
  std::vector<Eigen::Triplet<double>> trip;
  for (std::size_t k = 0; k < s.size(); ++k) plate.add_interpolation_row(s[k], static_cast<int>(k), trip);
  Eigen::SparseMatrix<double> psi_s(static_cast<int>(s.size()), plate.dofs());
  psi_s.setFromTriplets(trip.begin(), trip.end());
  trip.clear();
  for (std::size_t k = 0; k < t.size(); ++k) plate.add_interpolation_row(t[k], static_cast<int>(k), trip);
  Eigen::SparseMatrix<double> psi_t(static_cast<int>(t.size()), plate.dofs());
  psi_t.setFromTriplets(trip.begin(), trip.end());

  // Eqs. (13)-(14): T = Psi_t [K_ps / alpha + Psi_s^T Psi_s]^-1 Psi_s^T
  const Eigen::SparseMatrix<double> lhs = (plate.stiffness() / o.alpha + Eigen::SparseMatrix<double>(psi_s.transpose() * psi_s)).pruned();
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(lhs);
  if (solver.info() != Eigen::Success) throw NumericalError("finite surface spline: the pseudo-structure matrix is singular");
  const Eigen::MatrixXd x = solver.solve(Eigen::MatrixXd(psi_s.transpose()));
  return psi_t * x;
}

// ---- Infinite plate spline (Harder & Desmarais 1972): w(p) = a0 + a1 x + a2 y + sum_j F_j phi(|p - s_j|),
// phi(r) = r^2 ln r^2, with sum F_j = sum F_j x_j = sum F_j y_j = 0 (force and moment equilibrium).

double thin_plate_kernel(const Vec2& p, const Vec2& q) {
  const double r2 = (p - q).squaredNorm();
  return r2 > 0 ? r2 * std::log(r2) : 0.0;
}

Eigen::MatrixXd infinite_plate_spline(const std::vector<Vec2>& s, const std::vector<Vec2>& t) {
  const int n = static_cast<int>(s.size()), m = static_cast<int>(t.size());
  const Box box = bounding_box(s);
  const double scale = box.size();  // scaled coordinates keep the system well conditioned
  auto scaled = [&](const Vec2& p) { return Vec2((p - box.lo) / scale); };
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n + 3, n + 3);
  for (int i = 0; i < n; ++i) {
    const Vec2 si = scaled(s[i]);
    c(0, 3 + i) = c(3 + i, 0) = 1;
    c(1, 3 + i) = c(3 + i, 1) = si.x();
    c(2, 3 + i) = c(3 + i, 2) = si.y();
    for (int j = 0; j < n; ++j) c(3 + i, 3 + j) = thin_plate_kernel(si, scaled(s[j]));
  }
  Eigen::MatrixXd g(m, n + 3);
  for (int k = 0; k < m; ++k) {
    const Vec2 tk = scaled(t[k]);
    g(k, 0) = 1;
    g(k, 1) = tk.x();
    g(k, 2) = tk.y();
    for (int j = 0; j < n; ++j) g(k, 3 + j) = thin_plate_kernel(tk, scaled(s[j]));
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(c);
  if (!lu.isInvertible()) throw NumericalError("infinite plate spline: coincident structural points make the spline singular");
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n + 3, n);
  rhs.bottomRows(n).setIdentity();
  return g * lu.solve(rhs);
}

}  // namespace

Eigen::MatrixXd spline_matrix(const std::vector<Vec2>& structural, const std::vector<Vec2>& targets,
                              const SplineOptions& options) {
  require_spread(structural);
  if (options.kind == SplineKind::InfinitePlate) return infinite_plate_spline(structural, targets);
  return finite_surface_spline(structural, targets, options);
}

}  // namespace flapsim
