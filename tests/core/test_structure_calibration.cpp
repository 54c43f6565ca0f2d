// Stiffness calibration: known factors recovered from the frequencies of a model built with them, MAC
// tracking through a crossing of a bending and a torsion mode, the one-step wing-wide factor, stopping
// rules (bounded minimum, iteration limit) and the checks on targets; MAC and mode pairing.
#include <gtest/gtest.h>

#include <cmath>

#include "core/case/input/wing_model_file.hpp"
#include "core/common/errors.hpp"
#include "core/io/shipped_data.hpp"
#include "core/structure/mode_tracking.hpp"
#include "core/structure/stiffness_calibration.hpp"
#include "tests/core/test_structure_models.hpp"

using namespace flapsim;

namespace {

using T = StiffnessTerm;

StructureOptions plate_skin() {
  StructureOptions o;
  o.skin = SkinModel::Plate;
  return o;
}

// The lowest n frequencies of a model with their labels, as targets.
std::vector<FrequencyTarget> targets_of(const WingModel& truth, int n, bool labelled) {
  std::vector<FrequencyTarget> targets;
  for (const Mode& m : modal_analysis(assemble_fe_model(truth, plate_skin()), {.modes = n}))
    targets.push_back({m.frequency_hz, labelled ? std::optional(m.kind) : std::nullopt, m.order});
  return targets;
}

double max_relative_difference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a.array() / b.array() - 1.0).abs().maxCoeff();
}

}  // namespace

// Five parameters (two spanwise vein terms, the chordwise veins, the plate skin, the root springs) of a
// model built with known values are recovered from its lowest 8 frequencies, starting from values off by
// factors 0.5 to 3: to 1e-6 relative (the check; observed 4e-11), every target met, converged.
TEST(StructureCalibration, RecoversKnownFactorsOfAVeinedPlate) {
  const test::ZonedPlateValues truth{150, 40, 90, 60, 3e-3}, start{300, 100, 300, 30, 1e-3};
  const WingModel model = test::zoned_plate(start);
  const StiffnessParametrisation param(model, plate_skin(), test::zoned_plate_parameters(model));
  const auto targets = targets_of(test::zoned_plate(truth), 8, false);
  const CalibrationResult fit = calibrate_stiffness(param, targets);
  EXPECT_EQ(fit.status, CalibrationStatus::Converged) << fit.message;
  const Eigen::VectorXd expected = (Eigen::VectorXd(5) << 150, 40, 90, 60, 3e-3).finished();
  EXPECT_LT(max_relative_difference(fit.parameters, expected), 1e-6) << fit.parameters.transpose();
  EXPECT_LT(fit.max_relative_error(targets), 1e-9);
  EXPECT_TRUE(fit.tracked_modes_are_lowest());
  EXPECT_EQ(fit.history.front().parameters, param.initial());
  EXPECT_EQ(fit.history.back().parameters, fit.parameters);
  for (std::size_t k = 1; k < fit.history.size(); ++k) EXPECT_LT(fit.history[k].cost, fit.history[k - 1].cost);
}

// MAC tracking through a crossing: raising the spanwise veins' torsion factor moves the 1st torsion mode of
// this chordwise-symmetric plate above its 2nd bending mode (symmetric and antisymmetric modes cross, they do
// not veer). Targets labelled by mode kind follow their modes across it: the fit recovers the factors (1e-6)
// and ends with the 1st torsion as the 3rd mode, where a pairing by frequency order would have swapped them.
TEST(StructureCalibration, TrackingFollowsModesThroughACrossing) {
  const test::ZonedPlateValues truth{100, 900, 100, 30, 3e-3}, start{100, 40, 100, 30, 3e-3};
  WingModel model = test::zoned_plate(start);
  for (auto& node : model.nodes) node.root_spring.reset();
  const auto initial = modal_analysis(assemble_fe_model(model, plate_skin()), {.modes = 3});
  ASSERT_EQ(initial[1].label(), "1st torsion");  // below the 2nd bending at the start
  WingModel truth_model = test::zoned_plate(truth);
  for (auto& node : truth_model.nodes) node.root_spring.reset();
  const auto targets = targets_of(truth_model, 3, true);
  ASSERT_EQ(targets[2].kind, ModeKind::Torsion);  // above it in the model to reach
  std::vector<StiffnessParameter> parameters = test::zoned_plate_parameters(model);
  parameters.pop_back();  // no springs
  const StiffnessParametrisation param(model, plate_skin(), {parameters[1]});
  const CalibrationResult fit = calibrate_stiffness(param, targets);
  EXPECT_EQ(fit.status, CalibrationStatus::Converged) << fit.message;
  EXPECT_NEAR(fit.parameters[0], 900, 900e-6);
  EXPECT_EQ(fit.initial_tracked, (std::vector<int>{0, 2, 1}));
  EXPECT_EQ(fit.tracked, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(fit.modes[fit.tracked[2]].label(), "1st torsion");
  EXPECT_LT(fit.max_relative_error(targets), 1e-9);
  // The final modes against the uncalibrated ones: the torsion mode is still the start's torsion mode.
  EXPECT_GT(fit.mac(fit.tracked[2], fit.initial_tracked[2]), 0.9);
}

// On the paper's dofs one factor on every out-of-plane term scales K as a whole, so ln f is linear in ln p
// and one Gauss-Newton step hits the target: the moth's f1 = 144 Hz at 300 (144 / f1(300))^2 (docs/structure.md's
// 191.48), to 1e-9 relative, in one step.
TEST(StructureCalibration, WingWideFactorIsOneStep) {
  WingModel moth = load_wing_model(asset_path("moth/model.toml"));
  moth.stiffness_zones = {{"whole wing", {}}};
  for (auto& e : moth.elements) e.zone = 0;
  const StiffnessParametrisation param(moth, StructureOptions{},
                                       {{"factor", {{0, T::BeamBending}, {0, T::BeamTorsion}}, {}, 10, 3000}});
  const double f1 = modal_analysis(assemble_fe_model(moth, StructureOptions{}), {.modes = 1})[0].frequency_hz;
  const CalibrationSettings settings{.initial_damping = 1e-12};
  const CalibrationResult fit = calibrate_stiffness(param, {{144.0, ModeKind::Bending, 1}}, settings);
  EXPECT_EQ(fit.status, CalibrationStatus::Converged) << fit.message;
  EXPECT_NEAR(fit.parameters[0], 300 * std::pow(144.0 / f1, 2), 1e-9 * 191.5);
  EXPECT_NEAR(fit.parameters[0], 191.48, 0.01);
  EXPECT_EQ(fit.history.size(), 2u);
}

// A target beyond the bounds: the fit stops at the bound with the best point there (a bounded minimum,
// converged) and says so; with one step allowed from a far start it stops at the iteration limit with the
// better point kept.
TEST(StructureCalibration, StopsAtBoundsAndAtTheIterationLimit) {
  const WingModel model = test::zoned_plate({100, 100, 100, 30, 3e-3});
  std::vector<StiffnessParameter> parameters = test::zoned_plate_parameters(model);
  const StiffnessParametrisation one(model, plate_skin(), {parameters[0]});
  const double f1 = modal_analysis(assemble_fe_model(model, plate_skin()), {.modes = 1})[0].frequency_hz;
  const CalibrationResult bounded = calibrate_stiffness(one, {{10 * f1, std::nullopt, 1}});
  EXPECT_EQ(bounded.status, CalibrationStatus::Converged);
  EXPECT_EQ(bounded.message, "residuals orthogonal to every free direction (a bounded minimum)");
  EXPECT_EQ(bounded.parameters[0], 3000.0);
  EXPECT_GT(bounded.max_relative_error({{10 * f1, std::nullopt, 1}}), 0.5);

  const StiffnessParametrisation all(model, plate_skin(), parameters);
  const auto targets = targets_of(test::zoned_plate({150, 40, 90, 60, 3e-3}), 8, false);
  const CalibrationResult limited = calibrate_stiffness(all, targets, {.max_iterations = 1});
  EXPECT_EQ(limited.status, CalibrationStatus::IterationLimit);
  ASSERT_EQ(limited.history.size(), 2u);
  EXPECT_LT(limited.history[1].cost, limited.history[0].cost);
  EXPECT_EQ(limited.parameters, limited.history[1].parameters);
}

// Targets that cannot be fitted stop with one line.
TEST(StructureCalibration, BadTargetsAreInputErrors) {
  const WingModel model = test::zoned_plate({100, 100, 100, 30, 3e-3});
  const StiffnessParametrisation param(model, plate_skin(), {test::zoned_plate_parameters(model)[0]});
  auto error = [&](std::vector<FrequencyTarget> t) { return test::input_error_of([&] { calibrate_stiffness(param, t); }); };
  EXPECT_EQ(error({}), "veined plate: calibration: no target frequencies");
  EXPECT_EQ(error({{-5, std::nullopt, 1}}), "veined plate: calibration: target frequencies must be positive, got -5 Hz");
  EXPECT_EQ(error(std::vector<FrequencyTarget>(60, {100, std::nullopt, 1})),
            "veined plate: calibration: 60 target frequencies, but the model has 55 modes");
  EXPECT_EQ(error({{100, ModeKind::Torsion, 9}}),
            "veined plate: calibration: no 9th torsion among the 7 lowest modes of the uncalibrated model");
  EXPECT_EQ(error({{100, ModeKind::Bending, 1}, {200, ModeKind::Bending, 1}}),
            "veined plate: calibration: two targets follow the 1st bending");
}

// MAC of a set of modes with itself has a unit diagonal; pairing recovers a permutation and leaves out
// rows whose best remaining MAC is below the threshold.
TEST(StructureCalibration, MacPairsModes) {
  const WingModel model = test::zoned_plate({100, 100, 100, 30, 3e-3});
  const FeModel fe = assemble_fe_model(model, plate_skin());
  const auto modes = modal_analysis(fe, {.modes = 4});
  const Eigen::MatrixXd self = mac_matrix(fe, modes, fe, modes);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(self(k, k), 1.0, 1e-14);
  Eigen::MatrixXd mac(3, 3);
  mac << 0.1, 0.95, 0.2,  //
      0.9, 0.3, 0.1,      //
      0.2, 0.1, 0.4;
  EXPECT_EQ(pair_modes(mac, 0.5), (std::vector<int>{1, 0, -1}));
  EXPECT_EQ(pair_modes(mac, 0.3), (std::vector<int>{1, 0, 2}));
}
