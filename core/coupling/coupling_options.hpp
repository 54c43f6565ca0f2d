// How the aerodynamics and the structure are coupled: what the `[coupling]` section of a case gives
// (read by core/case/input/coupling_section.hpp).
#pragma once

#include "core/common/enum_names.hpp"
#include "core/coupling/surface_spline.hpp"

namespace flapsim {

// Smith (1996): a forced wing follows the prescribed root angles and twist; a free wing is driven at the
// root only and deflects under its inertial and aerodynamic loads (the twist comes from the structure).
enum class WingCondition { Forced, Free };
inline constexpr EnumNames<WingCondition, 2> kWingConditionNames{
    {{"forced", WingCondition::Forced}, {"free", WingCondition::Free}}};

// How a free wing's structure responds to its loads: Smith's quasi-static q = K^-1 f (Eq. 10 with the
// inertia and damping of the deflection dropped), or M q'' + D q' + K q = f stepped by Newmark's rule
// (core/structure/newmark.hpp), the structural dynamics Smith leaves for later work (docs/moth.md).
enum class StructuralResponse { QuasiStatic, Dynamic };
inline constexpr EnumNames<StructuralResponse, 2> kStructuralResponseNames{
    {{"quasi_static", StructuralResponse::QuasiStatic}, {"dynamic", StructuralResponse::Dynamic}}};

inline constexpr int kMaxCouplingIterations = 1000;  // a bound on `max_iterations`

struct CouplingOptions {
  WingCondition condition = WingCondition::Forced;
  SplineOptions spline;
  double tolerance = 0.01;  // on |F_k - F_(k-1)| / |F_k|, the wing's aerodynamic force between iterations
  int max_iterations = 30;
  // q <- q + w (K^-1 load - q): w starts at `relaxation`, in (0, 1], and then follows Aitken's dynamic
  // relaxation (Irons & Tuck 1969; Kuttler & Wall 2008), which keeps the iteration stable when the
  // aerodynamic loads depend strongly on the deflection (a light or soft wing).
  double relaxation = 0.5;
  bool stop_on_nonconvergence = false;  // false: continue, the step counted in the summary's warnings
  // Whether the lattice's boundary condition sees the deflection rate (the air's damping of the
  // deflection). Smith's Eqs. (10)-(11) take the deformation rates as zero; a quasi-static structure has
  // no rate of its own (a backward difference stands in). A dynamic structure has its Newmark rate, and
  // without it the unsteady loads drive the deflection unopposed as dt shrinks (docs/moth.md). The
  // section's default: on for a dynamic structure, off otherwise.
  bool deflection_rate = false;
  StructuralResponse response = StructuralResponse::QuasiStatic;
  double damping_ratio = 0.02;  // dynamic: of the first mode, by stiffness-proportional damping
};

}  // namespace flapsim
