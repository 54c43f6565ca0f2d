// The moth calibrations of docs/structure.md ("Calibrating the moth") from the shipped zoned models
// (assets/moth/span_thirds.toml, venation_zones.toml): Smith's four modes as targets, and three set-ups of
// zones, skin and parameters, as `flapsim calibrate` takes them (factor bounds [10, 3000], root springs
// [1e-5, 1] N m/rad). For the tests and the calibration benchmark.
#pragma once

#include <string>
#include <vector>

#include "core/case/input/wing_model_file.hpp"
#include "core/io/shipped_data.hpp"
#include "core/io/staged_output.hpp"
#include "core/structure/parameter_names.hpp"
#include "core/structure/stiffness_calibration.hpp"

namespace flapsim::test_support {

// Smith (1996), Fig. 3: 144 Hz 1st bending, 474 Hz 1st torsion, 731 Hz and 961 Hz (2nd bending and 2nd
// torsion there; left unlabelled, so they follow the lowest modes left).
inline std::vector<FrequencyTarget> smith_1996_targets() {
  return {{144.0, ModeKind::Bending, 1}, {474.0, ModeKind::Torsion, 1}, {731.0, std::nullopt, 1}, {961.0, std::nullopt, 1}};
}

enum class MothCalibration {
  SpanPlate,      // plate skin; the span thirds, one factor each: 3 parameters
  VenationPlate,  // plate skin; the forewing (leading-edge veins, forewing veins and field), the anal vein,
                  // the hindwing veins and the hindwing field: 4 parameters
  VenationMembraneRootSprings,  // membrane skin (the paper's); the four vein zones and the root springs,
                                // which start at 0.01 N m/rad: 5 parameters
};

struct MothCalibrationSetup {
  WingModel wing;  // the zoned moth (with root springs)
  StructureOptions options;
  std::vector<StiffnessParameter> parameters;
};

inline MothCalibrationSetup moth_calibration_setup(MothCalibration which) {
  MothCalibrationSetup s;
  std::vector<std::string> names;
  switch (which) {
    case MothCalibration::SpanPlate:
      s.wing = load_wing_model(asset_path("moth/span_thirds.toml"));
      s.options.skin = SkinModel::Plate;
      names = {"inner_third", "middle_third", "outer_third"};
      break;
    case MothCalibration::VenationPlate:
      s.wing = load_wing_model(asset_path("moth/venation_zones.toml"));
      s.options.skin = SkinModel::Plate;
      names = {"leading_edge_veins+forewing_veins+forewing_field", "anal_vein", "hindwing_veins", "hindwing_field"};
      break;
    case MothCalibration::VenationMembraneRootSprings:
      s.wing = load_wing_model(asset_path("moth/venation_zones.toml"));
      for (auto& node : s.wing.nodes)
        if (node.clamped) node.root_spring = 0.01;
      names = {"leading_edge_veins", "forewing_veins", "anal_vein", "hindwing_veins", "root_springs"};
      break;
  }
  s.parameters = parameters_named(s.wing, s.options.skin_for(s.wing), names, {}, "--parameters");
  return s;
}

}  // namespace flapsim::test_support
