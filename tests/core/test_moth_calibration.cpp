// Calibrating the shipped moth (assets/moth) to the four modes of Smith (1996), Fig. 3: 144 / 474 / 731 /
// 961 Hz, the first two a 1st bending and a 1st torsion (docs/structure.md, "Calibrating the moth"). The
// issue's check: the first four frequencies within 10 %, every factor inside its bounds, modes 1-2 of the
// paper's kinds by their MAC-tracked labels.
#include <gtest/gtest.h>

#include "core/io/shipped_data.hpp"
#include "core/structure/fe_model.hpp"
#include "core/structure/modal_analysis.hpp"
#include "tests/support/moth_calibrations.hpp"

using namespace flapsim;
using namespace flapsim::test_support;

namespace {

CalibrationResult fit(MothCalibration which) {
  const MothCalibrationSetup setup = moth_calibration_setup(which);
  return calibrate_stiffness(StiffnessParametrisation(setup.wing, setup.options, setup.parameters), smith_1996_targets());
}

void expect_paper_kinds_and_bounds(const CalibrationResult& r, MothCalibration which) {
  EXPECT_TRUE(r.tracked_modes_are_lowest());  // the first four modes are the targets' (the fit keeps them so)
  EXPECT_EQ(r.modes[r.tracked[0]].label(), "1st bending");
  EXPECT_EQ(r.modes[r.tracked[1]].label(), "1st torsion");
  const MothCalibrationSetup setup = moth_calibration_setup(which);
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

// The shipped calibrated moth (assets/moth/calibrated/, made by `flapsim calibrate` from the span thirds
// with the plate skin; its README): read as a case reads it, with the model's own skin, its first four
// modes are within 10 % of Smith's, modes 1-2 a 1st bending and a 1st torsion, every zone factor inside
// [10, 3000]; and its factors are the ones the fit finds today (to 1e-9), so the files are not stale.
TEST(MothCalibration, ShippedCalibratedMoth) {
  const WingModel wing = load_wing_model(asset_path("moth/calibrated/model.toml"));
  EXPECT_EQ(wing.skin, SkinModel::Plate);
  const auto modes = modal_analysis(assemble_fe_model(wing, {}), {.modes = 4});
  const auto targets = smith_1996_targets();
  for (std::size_t k = 0; k < 4; ++k)
    EXPECT_NEAR(modes[k].frequency_hz, targets[k].frequency_hz, 0.10 * targets[k].frequency_hz) << "mode " << k + 1;
  EXPECT_EQ(modes[0].label(), "1st bending");
  EXPECT_EQ(modes[1].label(), "1st torsion");
  const CalibrationResult r = fit(MothCalibration::SpanPlate);
  ASSERT_EQ(wing.stiffness_zones.size(), 3u);
  for (std::size_t z = 0; z < 3; ++z) {
    const StiffnessZone& zone = wing.stiffness_zones[z];
    for (StiffnessTerm term : {StiffnessTerm::BeamBending, StiffnessTerm::BeamTorsion, StiffnessTerm::PlateBending}) {
      ASSERT_TRUE(zone.factor(term).has_value()) << zone.name;
      EXPECT_GE(*zone.factor(term), 10.0) << zone.name;
      EXPECT_LE(*zone.factor(term), 3000.0) << zone.name;
      const double fitted = r.parameters[static_cast<Eigen::Index>(z)];
      EXPECT_NEAR(*zone.factor(term), fitted, 1e-9 * fitted) << zone.name;
    }
  }
}
