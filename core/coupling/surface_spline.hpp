// Displacement and load transfer between the structural nodes and the aerodynamic lattice (Eqs. 12-15).
// Both splines interpolate the out-of-plane deflection w(x, y) over the wing plane from its values at the
// structural points; the transfer matrix T maps those values to the target points (q_target = T q_s), and
// its transpose carries forces at the targets back to the structural points by virtual work (A_s = T^T A_a).
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "core/common/enum_names.hpp"
#include "core/common/types.hpp"

namespace flapsim {

enum class SplineKind {
  FiniteSurface,  // Appa (1989): a penalty-constrained pseudo-structure of plate elements
  InfinitePlate,  // Harder & Desmarais (1972): the thin-plate spline r^2 ln r^2 on an infinite plate
};
inline constexpr EnumNames<SplineKind, 2> kSplineKindNames{
    {{"finite", SplineKind::FiniteSurface}, {"infinite", SplineKind::InfinitePlate}}};

// FSS pseudo-plate elements along the longer side, at most: 4 x 201^2 plate dofs.
inline constexpr int kMaxSplineGrid = 200;

struct SplineOptions {
  SplineKind kind = SplineKind::FiniteSurface;
  double alpha = 1e5;  // FSS penalty alpha_ps (> 0), against a pseudo-plate of D = 1 on the unit-scaled box
  int grid = 24;       // FSS pseudo-plate elements along the longer side of the points' bounding box
};

// T (n_targets x n_structural). Throws InputError naming `key` ("[coupling] ...") for alpha <= 0, a grid outside
// [2, kMaxSplineGrid], fewer than 3 non-collinear structural points, or a target outside the pseudo-structure.
Eigen::MatrixXd spline_matrix(const std::vector<Vec2>& structural, const std::vector<Vec2>& targets,
                              const SplineOptions& options);

}  // namespace flapsim
