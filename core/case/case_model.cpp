#include "core/case/case_model.hpp"

#include <stdexcept>

#include "core/case/input/wing_model_file.hpp"
#include "core/common/errors.hpp"
#include "core/io/shipped_data.hpp"
#include "core/kinematics/placed_motion.hpp"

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
    case PlanformKind::MothForewing: return read_outline(asset_path("moth/forewing_outline.csv"));
    case PlanformKind::MothHindwing: return read_outline(asset_path("moth/hindwing_outline.csv"));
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

// One wing's planform, lattice and motion in its own axes, as the single [wing] form has them.
struct WingGeometry {
  Planform planform;
  Lattice lattice;
  std::shared_ptr<const Motion> motion;
  WingParts parts;
};

// The wing's `parts` on its lattice (lattice_parts).
WingParts wing_parts(const WingSpec& wing, const Lattice& lattice) {
  if (wing.parts.empty()) return {};
  std::vector<std::string> names;
  std::vector<Planform> outlines;
  for (const WingPartSpec& p : wing.parts) {
    names.push_back(p.name);
    WingSpec part;
    part.planform = p.planform;
    outlines.push_back(make_planform(part));
  }
  return lattice_parts(lattice, std::move(names), outlines, wing.parts_where);
}

WingGeometry wing_geometry(const CaseSpec& spec, const WingSpec& wing, const MotionSpec& motion_spec) {
  const std::optional<SectionedWing>& sections = wing.sections;
  Planform planform = sections ? sections->planform() : make_planform(wing);
  Lattice lattice = [&] {
    try {
      return sections ? make_lattice(*sections, spec.lattice) : make_lattice(planform, spec.lattice, wing.camber);
    } catch (const InputError& e) {  // the lattice knows its section, not the file
      throw InputError(spec.file.string(), 0, e.what());
    }
  }();
  auto motion = make_motion(motion_spec, planform, spec.coupling.condition == WingCondition::Forced);
  WingParts parts = wing_parts(wing, lattice);
  return WingGeometry{std::move(planform), std::move(lattice), std::move(motion), std::move(parts)};
}

// A wing at its place in the case: its motion placed at its root, a left wing's lattice mirrored (a wing
// at the origin, on the right, as the single [wing] form has it, stays as it is).
AeroWing placed_wing(const WingSpec& w, WingGeometry g) {
  if (w.root == Vec3::Zero() && !w.left)
    return AeroWing{w.name, std::move(g.lattice), std::move(g.motion), false, std::move(g.parts)};
  auto motion = std::make_shared<PlacedMotion>(std::move(g.motion), w.root, w.left);
  return AeroWing{w.name, w.left ? mirror_lattice(g.lattice) : std::move(g.lattice), std::move(motion), w.left,
                  std::move(g.parts)};
}

}  // namespace

CaseModel build_case_model(const CaseSpec& spec) {
  WingGeometry first = wing_geometry(spec, spec.wing, spec.motion);
  Planform planform = first.planform;
  AeroWing placed = placed_wing(spec.wing, std::move(first));
  CaseModel model{std::move(placed.name), std::move(planform), std::move(placed.lattice), std::move(placed.motion),
                  spec.wing.wings(), placed.mirrored, std::move(placed.parts), {}, 0.0};
  for (const CaseWing& w : spec.more_wings) {
    WingGeometry g = wing_geometry(spec, w.wing, w.motion);
    model.more_area += w.wing.wings() * g.planform.area();
    model.more_wings.push_back(placed_wing(w.wing, std::move(g)));
  }
  return model;
}

std::vector<AeroWing> CaseModel::aero_wings() const {
  std::vector<AeroWing> all{AeroWing{name, lattice, motion, first_mirrored, first_parts}};
  all.insert(all.end(), more_wings.begin(), more_wings.end());
  return all;
}

}  // namespace flapsim
