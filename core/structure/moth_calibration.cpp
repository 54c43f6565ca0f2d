#include "core/structure/moth_calibration.hpp"

#include "core/model/moth_zones.hpp"

namespace flapsim {
namespace {

constexpr double kLowerFactor = 10.0, kUpperFactor = 3000.0;  // 1/30 to 10 times Rees' 300
constexpr double kLowerSpring = 1e-5, kUpperSpring = 1.0;      // N m/rad; a vein root is ~1e-2 (4 f EI / L)
constexpr double kStartSpring = 0.01;

// Venation zone indices (moth_venation_zones' order).
enum Zone { LeadingEdgeVeins, ForewingVeins, AnalVein, HindwingVeins, ForewingField, HindwingField };

StiffnessParameter factor(const CalibrationSetup& s, const char* name, const std::vector<int>& zones) {
  return tied_zone_factor(s.wing, s.options.skin, name, zones, kLowerFactor, kUpperFactor);
}

}  // namespace

std::vector<FrequencyTarget> smith_1996_targets() {
  return {{144.0, ModeKind::Bending, 1}, {474.0, ModeKind::Torsion, 1}, {731.0, std::nullopt, 1}, {961.0, std::nullopt, 1}};
}

CalibrationSetup moth_calibration_setup(const WingModel& moth, MothCalibration which) {
  CalibrationSetup s{moth, {}, {}};
  switch (which) {
    case MothCalibration::SpanPlate:
      s.wing = with_stiffness_zones(moth, moth_span_zones(moth));
      s.options.skin = SkinModel::Plate;
      s.parameters = {factor(s, "inner third", {0}), factor(s, "middle third", {1}), factor(s, "outer third", {2})};
      break;
    case MothCalibration::VenationPlate:
      s.wing = with_stiffness_zones(moth, moth_venation_zones());
      s.options.skin = SkinModel::Plate;
      s.parameters = {factor(s, "forewing", {LeadingEdgeVeins, ForewingVeins, ForewingField}),
                      factor(s, "anal vein", {AnalVein}), factor(s, "hindwing veins", {HindwingVeins}),
                      factor(s, "hindwing field", {HindwingField})};
      break;
    case MothCalibration::VenationMembraneRootSprings:
      s.wing = with_stiffness_zones(moth, moth_venation_zones());
      for (auto& node : s.wing.nodes)
        if (node.clamped) node.root_spring = kStartSpring;
      s.parameters = {factor(s, "leading-edge veins", {LeadingEdgeVeins}), factor(s, "forewing veins", {ForewingVeins}),
                      factor(s, "anal vein", {AnalVein}), factor(s, "hindwing veins", {HindwingVeins}),
                      root_spring_parameter(s.wing, kLowerSpring, kUpperSpring)};
      break;
  }
  return s;
}

}  // namespace flapsim
