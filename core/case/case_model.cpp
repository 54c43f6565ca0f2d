#include "core/case/case_model.hpp"

#include <stdexcept>

#include "core/case/input/wing_model_file.hpp"
#include "core/common/errors.hpp"

namespace flapsim {
namespace {

// A model's outline, the aerodynamic surface of a case's wing (a bare structure has none).
Planform wing_model_outline(const std::filesystem::path& model_toml) {
  WingModel model = load_wing_model(model_toml);
  if (!model.planform)
    throw InputError(model_toml.string(), 0,
                     "outline: missing; a case's wing needs the model's planform outline (a CSV file of x_m,y_m)");
  return std::move(*model.planform);
}

Planform make_planform(const WingSpec& w) {
  switch (w.planform) {
    case PlanformKind::Rectangle: return Planform::rectangle(w.semispan(), w.chord);
    case PlanformKind::Ellipse: return Planform::ellipse(w.semispan(), w.chord);
    case PlanformKind::Moth: return wing_model_outline(w.model);
  }
  throw std::logic_error("unknown planform kind");
}

// A free wing ([coupling] wing = "free") is driven at the root only: the structure twists it.
std::shared_ptr<const Motion> make_motion(const MotionSpec& m, const Planform& planform, bool prescribed_twist) {
  switch (m.kind) {
    case MotionKind::Fixed: return std::make_shared<FixedMotion>();
    case MotionKind::Heave: return heave_motion(m.amplitude, m.frequency_hz, m.phase);
    case MotionKind::Pitch: {
      const double pivot_x = planform.leading_edge_x(0.0) + m.pivot_chord * planform.chord(0.0);
      return pitch_motion(m.amplitude, m.frequency_hz, m.phase, pivot_x);
    }
    case MotionKind::RootAngles: {
      std::optional<SpanwiseTwist> twist;
      if (prescribed_twist && m.angles.twist && m.twist_eta.empty()) twist.emplace(m.angles.twist, planform.span());
      if (prescribed_twist && m.angles.twist && !m.twist_eta.empty())
        twist.emplace(m.angles.twist, planform.span(), m.twist_eta, m.twist_fraction, "[motion.twist_profile]");
      return std::make_shared<RootAngleMotion>(
          RootAngleMotion::Angles{m.angles.psi, m.angles.theta, m.angles.phi}, Vec3::Zero(), std::move(twist));
    }
  }
  throw std::logic_error("unknown motion kind");
}

}  // namespace

CaseModel build_case_model(const CaseSpec& spec) {
  const std::optional<SectionedWing>& sections = spec.wing.sections;
  Planform planform = sections ? sections->planform() : make_planform(spec.wing);
  Lattice lattice = [&] {
    try {
      return sections ? make_lattice(*sections, spec.lattice) : make_lattice(planform, spec.lattice, spec.wing.camber);
    } catch (const InputError& e) {  // the lattice knows its section, not the file
      throw InputError(spec.file.string(), 0, e.what());
    }
  }();
  auto motion = make_motion(spec.motion, planform, spec.coupling.condition == WingCondition::Forced);
  return CaseModel{std::move(planform), std::move(lattice), std::move(motion), spec.wing.wings()};
}

}  // namespace flapsim
