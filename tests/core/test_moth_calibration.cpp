// Calibrating the shipped moth (assets/moth) to the four modes of Smith (1996), Fig. 3: 144 / 474 / 731 /
// 961 Hz, the first two a 1st bending and a 1st torsion (docs/structure.md, "Calibrating the moth"). The
// issue's check: the first four frequencies within 10 %, every factor inside its bounds, modes 1-2 of the
// paper's kinds by their MAC-tracked labels.
#include <gtest/gtest.h>

#include "core/case/input/wing_model_file.hpp"
#include "core/io/shipped_data.hpp"
#include "core/structure/moth_calibration.hpp"

using namespace flapsim;

namespace {

const WingModel& moth() {
  static const WingModel model = load_wing_model(asset_path("moth/model.toml"));
  return model;
}

CalibrationResult fit(MothCalibration which) {
  const CalibrationSetup setup = moth_calibration_setup(moth(), which);
  return calibrate_stiffness(StiffnessParametrisation(setup.wing, setup.options, setup.parameters), smith_1996_targets());
}

void expect_paper_kinds_and_bounds(const CalibrationResult& r, MothCalibration which) {
  EXPECT_TRUE(r.tracked_modes_are_lowest());  // the first four modes are the targets' (the fit keeps them so)
  EXPECT_EQ(r.modes[r.tracked[0]].label(), "1st bending");
  EXPECT_EQ(r.modes[r.tracked[1]].label(), "1st torsion");
  const CalibrationSetup setup = moth_calibration_setup(moth(), which);
  for (std::size_t i = 0; i < setup.parameters.size(); ++i) {
    EXPECT_GE(r.parameters[static_cast<Eigen::Index>(i)], setup.parameters[i].lower) << setup.parameters[i].name;
    EXPECT_LE(r.parameters[static_cast<Eigen::Index>(i)], setup.parameters[i].upper) << setup.parameters[i].name;
  }
}

}  // namespace

// Plate skin, one factor for each third of the span: three factors for four targets, a least-squares fit;
// within 10 % (it reaches 3.1 %), and modes 3-4 come out as the paper's kinds too (2nd bending, 2nd torsion).
TEST(MothCalibration, SpanThirdsWithPlateSkin) {
  const CalibrationResult r = fit(MothCalibration::SpanPlate);
  EXPECT_EQ(r.status, CalibrationStatus::Converged) << r.message;
  EXPECT_LT(r.max_relative_error(smith_1996_targets()), 0.10);
  expect_paper_kinds_and_bounds(r, MothCalibration::SpanPlate);
  EXPECT_EQ(r.modes[r.tracked[2]].label(), "2nd bending");
  EXPECT_EQ(r.modes[r.tracked[3]].label(), "2nd torsion");
}

// Plate skin, four venation parameters for four targets: met exactly (to the solver's 1e-6).
TEST(MothCalibration, VenationZonesWithPlateSkin) {
  const CalibrationResult r = fit(MothCalibration::VenationPlate);
  EXPECT_EQ(r.status, CalibrationStatus::Converged) << r.message;
  EXPECT_LT(r.max_relative_error(smith_1996_targets()), 1e-6);
  expect_paper_kinds_and_bounds(r, MothCalibration::VenationPlate);
}

// The paper's membrane skin reaches 10 % only with root springs (and the hindwing's veins and the anal vein
// at the upper bound): a bounded least-squares minimum, not an exact fit.
TEST(MothCalibration, VeinZonesWithMembraneSkinAndRootSprings) {
  const CalibrationResult r = fit(MothCalibration::VenationMembraneRootSprings);
  EXPECT_EQ(r.status, CalibrationStatus::Converged) << r.message;
  EXPECT_LT(r.max_relative_error(smith_1996_targets()), 0.10);
  expect_paper_kinds_and_bounds(r, MothCalibration::VenationMembraneRootSprings);
}
