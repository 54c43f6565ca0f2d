// The finite-element model of the shipped Manduca sexta wing (assets/moth): its mass matrix against
// Table 2 of Smith (1996) and the wing model's own integration, and its natural modes (docs/structure.md).
#include <gtest/gtest.h>

#include <cmath>

#include "core/case/input/wing_model_file.hpp"
#include "core/io/shipped_data.hpp"
#include "core/model/mass_properties.hpp"
#include "core/structure/fe_mass_properties.hpp"
#include "core/structure/fe_model.hpp"
#include "core/structure/mesh_refinement.hpp"
#include "core/structure/modal_analysis.hpp"

using namespace flapsim;

namespace {

const WingModel& moth() {
  static const WingModel model = load_wing_model(asset_path("moth/model.toml"));
  return model;
}

std::vector<Mode> moth_modes(std::optional<double> stiffness_factor, int n = 4) {
  StructureOptions o;
  o.stiffness_factor = stiffness_factor;
  return modal_analysis(assemble_fe_model(moth(), o), {.modes = n});
}

double relative(double value, double reference) { return std::abs(value / reference - 1.0); }

}  // namespace

// Mass, spanwise centre of mass and radius of gyration about the root from the assembled consistent mass
// matrix (u^T M u with rigid-body vectors u): Table 2 gives 39.743 mg, 2.36e-2 m, 2.696e-2 m (tolerance
// 0.1 %, the wing model's calibration meets them to 1e-5); core/model/mass_properties integrates the same
// elements exactly (tolerance 1e-4: the skin's quadrature against the piecewise-linear thickness profile).
TEST(ModesMoth, MassMatrixMatchesTable2) {
  const FeMassProperties fe = fe_mass_properties(moth());
  EXPECT_LT(relative(fe.mass, 39.743e-6), 1e-3);
  EXPECT_LT(relative(fe.y_cg, 2.36e-2), 1e-3);
  EXPECT_LT(relative(fe.radius_of_gyration, 2.696e-2), 1e-3);
  const MassProperties exact = mass_properties(moth());
  EXPECT_LT(relative(fe.mass, exact.mass), 1e-4);
  EXPECT_LT(relative(fe.y_cg, exact.centre_of_mass_y), 1e-4);
  EXPECT_LT(relative(fe.x_cg, exact.centre_of_mass_x), 1e-4);
  EXPECT_LT(relative(fe.radius_of_gyration, exact.radius_of_gyration), 1e-4);
}

// On the paper's freedoms every stiffness term resists out-of-plane motion, so the corrugation factor
// scales K as a whole and every frequency with its square root: factor 75 halves them (to rounding).
// The default is the model's own factor, 300.
TEST(ModesMoth, FrequenciesScaleWithTheSquareRootOfTheStiffnessFactor) {
  const auto paper = moth_modes(std::nullopt), quarter = moth_modes(75.0), explicit_300 = moth_modes(300.0);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(quarter[k].frequency_hz, 0.5 * paper[k].frequency_hz, 1e-8 * paper[k].frequency_hz);
    EXPECT_DOUBLE_EQ(explicit_300[k].frequency_hz, paper[k].frequency_hz);
  }
}

// The first mode is the first bending mode, as in the paper (144 Hz there); a torsion mode is among the
// first four (the paper's 2nd and 4th). With the one calibration of docs/structure.md, stiffness factor
// 191.48 instead of 300, f1 is the paper's 144 Hz (tolerance 0.05 %).
TEST(ModesMoth, FirstModeIsFirstBendingAndCalibrates) {
  const auto modes = moth_modes(std::nullopt);
  EXPECT_EQ(modes[0].label(), "1st bending");
  EXPECT_TRUE(std::any_of(modes.begin(), modes.end(), [](const Mode& m) { return m.kind == ModeKind::Torsion; }));
  for (int k = 1; k < 4; ++k) EXPECT_GT(modes[k].frequency_hz, modes[k - 1].frequency_hz);
  EXPECT_NEAR(moth_modes(191.48, 1)[0].frequency_hz, 144.0, 0.0005 * 144.0);
}

// The plate-skin option on the moth converges under refinement (docs/structure.md: f1 216.0 -> 216.4 Hz,
// f2 697.9 -> 703.2 Hz from refinement 1 to 2): within 1 % for the first two modes; refinement keeps the
// mass to the quadrature's accuracy (1e-4).
TEST(ModesMoth, PlateSkinConvergesUnderRefinement) {
  StructureOptions o;
  o.skin = SkinModel::Plate;
  const WingModel refined = refine_wing_model(moth(), 2);
  const auto coarse = modal_analysis(assemble_fe_model(moth(), o), {.modes = 2});
  const auto fine = modal_analysis(assemble_fe_model(refined, o), {.modes = 2});
  for (int k = 0; k < 2; ++k) EXPECT_LT(relative(fine[k].frequency_hz, coarse[k].frequency_hz), 0.01);
  EXPECT_EQ(fine[0].label(), "1st bending");
  EXPECT_EQ(fine[1].label(), "1st torsion");
  EXPECT_LT(relative(fe_mass_properties(refined).mass, fe_mass_properties(moth()).mass), 1e-4);
}
