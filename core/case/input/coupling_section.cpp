#include "core/case/input/coupling_section.hpp"

namespace flapsim {
namespace {

constexpr EnumNames<bool, 2> kStopOnNonconvergence{{{"continue", false}, {"stop", true}}};

}  // namespace

CouplingOptions parse_coupling_section(const TomlSection& s) {
  CouplingOptions o;
  o.condition = s.choice_or("wing", kWingConditionNames, o.condition);
  o.spline.kind = s.choice_or("spline", kSplineKindNames, o.spline.kind);
  o.spline.alpha = s.optional_in_range("alpha", "a penalty constant", 1e-12, 1e12).value_or(o.spline.alpha);
  o.spline.grid = s.optional_count("spline_grid", 2, kMaxSplineGrid).value_or(o.spline.grid);
  o.tolerance = s.optional_in_range("tolerance", "a relative force increment", 1e-15, 1.0).value_or(o.tolerance);
  o.max_iterations = s.optional_count("max_iterations", 1, kMaxCouplingIterations).value_or(o.max_iterations);
  if (const auto r = s.optional_positive("relaxation", "a factor in (0, 1]")) {
    if (*r > 1) s.fail("relaxation", "expected a factor in (0, 1], got " + format_number(*r));
    o.relaxation = *r;
  }
  o.stop_on_nonconvergence = s.choice_or("on_nonconvergence", kStopOnNonconvergence, false);
  o.response = s.choice_or("structure", kStructuralResponseNames, o.response);
  if (const auto d = s.optional_number("damping_ratio")) {
    if (!(*d >= 0 && *d < 1)) s.fail("damping_ratio", "expected a ratio in [0, 1), got " + format_number(*d));
    o.damping_ratio = *d;
  }
  o.deflection_rate = s.boolean_or("deflection_rate", o.response == StructuralResponse::Dynamic);
  s.reject_unknown_keys();
  return o;
}

}  // namespace flapsim
