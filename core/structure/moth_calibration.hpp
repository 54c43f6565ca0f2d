// The calibrations of the shipped moth in docs/structure.md ("Calibrating the moth"), until `flapsim
// calibrate` takes its parameters from files: Smith's four modes as targets, and three set-ups of zones,
// skin and parameters (factor bounds [10, 3000], root springs [1e-5, 1] N m/rad).
#pragma once

#include <vector>

#include "core/structure/stiffness_calibration.hpp"

namespace flapsim {

// Smith (1996), Fig. 3: 144 Hz 1st bending, 474 Hz 1st torsion, 731 Hz and 961 Hz (2nd bending and 2nd
// torsion there; left unlabelled, so they follow the lowest modes left).
std::vector<FrequencyTarget> smith_1996_targets();

enum class MothCalibration {
  SpanPlate,      // plate skin; the span thirds, one factor each: 3 parameters
  VenationPlate,  // plate skin; the forewing (leading-edge veins, forewing veins and field), the anal vein,
                  // the hindwing veins and the hindwing field: 4 parameters
  VenationMembraneRootSprings,  // membrane skin (the paper's); the four vein zones and the root springs,
                                // which start at 0.01 N m/rad: 5 parameters
};

struct CalibrationSetup {
  WingModel wing;  // the moth with its zones (and root springs)
  StructureOptions options;
  std::vector<StiffnessParameter> parameters;
};

CalibrationSetup moth_calibration_setup(const WingModel& moth, MothCalibration which);

}  // namespace flapsim
