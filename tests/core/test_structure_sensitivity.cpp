// Stiffness parameters and eigenvalue sensitivities: K(p) from its assembled parts against a direct
// assembly, d(omega^2)/dp = phi^T dK/dp phi (Fox & Kapoor, AIAA J. 6, 1968) against central finite
// differences of directly assembled models, Euler's identity for a stiffness homogeneous in p, and the
// parameters' checks.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/errors.hpp"
#include "core/structure/modal_analysis.hpp"
#include "core/structure/stiffness_parameters.hpp"
#include "tests/core/test_structure_models.hpp"

using namespace flapsim;

namespace {

// The start of every test here: the zoned veined plate with all five of its parameters set.
WingModel plate_wing() { return test::zoned_plate({120, 60, 80, 30, 2e-3}); }

StructureOptions plate_skin() {
  StructureOptions o;
  o.skin = SkinModel::Plate;
  return o;
}

}  // namespace

// K(p) = K_0 + sum p_i dK/dp_i equals the stiffness assembled directly from the wing with those values
// (to rounding, 1e-13 relative), at the start and at another point; M is the same matrix.
TEST(StructureSensitivity, ParametrisedStiffnessEqualsDirectAssembly) {
  const WingModel wing = plate_wing();
  const StiffnessParametrisation param(wing, plate_skin(), test::zoned_plate_parameters(wing));
  EXPECT_EQ(param.initial(), (Eigen::VectorXd(5) << 120, 60, 80, 30, 2e-3).finished());
  const Eigen::VectorXd other = (Eigen::VectorXd(5) << 300, 7, 45, 500, 4e-5).finished();
  for (const Eigen::VectorXd& p : {param.initial(), other}) {
    const FeModel parts = param.model_at(p), direct = assemble_fe_model(param.wing_at(p), plate_skin());
    EXPECT_LT(SparseMatrix(parts.K - direct.K).norm(), 1e-13 * direct.K.norm());
    EXPECT_EQ(SparseMatrix(parts.M - direct.M).norm(), 0.0);
  }
}

// Analytic d(omega_k^2)/dp_i for the lowest 6 modes and all 5 parameters against central differences of
// modal analyses of directly assembled models at p_i (1 +- 1e-4) (truncation ~1e-8 relative): tolerance
// 1e-5 relative to each entry (observed at most 2.3e-6).
TEST(StructureSensitivity, EigenvalueSensitivitiesMatchFiniteDifferences) {
  const WingModel wing = plate_wing();
  const StiffnessParametrisation param(wing, plate_skin(), test::zoned_plate_parameters(wing));
  const Eigen::VectorXd p0 = param.initial();
  const auto modes = modal_analysis(param.model_at(p0), {.modes = 6});
  const Eigen::MatrixXd analytic = param.eigenvalue_sensitivities(modes);
  auto eigenvalues = [&](const Eigen::VectorXd& p) {
    const auto m = modal_analysis(assemble_fe_model(param.wing_at(p), plate_skin()), {.modes = 6});
    Eigen::VectorXd v(6);
    for (int k = 0; k < 6; ++k) v[k] = m[k].eigenvalue;
    return v;
  };
  for (int i = 0; i < param.size(); ++i) {
    const double h = 1e-4 * p0[i];
    Eigen::VectorXd up = p0, down = p0;
    up[i] += h;
    down[i] -= h;
    const Eigen::VectorXd fd = (eigenvalues(up) - eigenvalues(down)) / (2 * h);
    for (int k = 0; k < 6; ++k)
      EXPECT_NEAR(analytic(k, i), fd[k], 1e-5 * std::abs(fd[k])) << param.parameters()[i].name << ", mode " << k + 1;
  }
}

// On the paper's dofs with a membrane skin every stiffness term is out of plane, so with all of them
// parametrised K is homogeneous of degree 1 in p and, by Euler's theorem, sum_i p_i d(omega^2)/dp_i =
// omega^2 (Rayleigh quotient). Tolerance: rounding, 1e-10 relative.
TEST(StructureSensitivity, SensitivitiesSumToTheEigenvalue) {
  WingModel wing = plate_wing();
  StructureOptions membrane;
  std::vector<StiffnessParameter> all = test::zoned_plate_parameters(wing);
  all.erase(all.begin() + 3);  // the plate term scales nothing with a membrane skin
  const StiffnessParametrisation param(wing, membrane, all);
  const auto modes = modal_analysis(param.model_at(param.initial()), {.modes = 5});
  const Eigen::VectorXd euler = param.eigenvalue_sensitivities(modes) * param.initial();
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(euler[k], modes[k].eigenvalue, 1e-10 * modes[k].eigenvalue);
}

// Parameters that cannot be fitted stop with one line naming the parameter.
TEST(StructureSensitivity, BadParametersAreInputErrors) {
  const WingModel wing = plate_wing();
  const std::string where = "veined plate: calibration parameter ";
  auto error = [&](std::vector<StiffnessParameter> ps, StructureOptions o = plate_skin()) {
    return test::input_error_of([&] { StiffnessParametrisation(wing, o, std::move(ps)); });
  };
  using T = StiffnessTerm;
  EXPECT_EQ(error({{"a", {{0, T::BeamBending}}, {}, 300, 10}}),
            where + "'a': bounds must satisfy 0 < lower <= upper, got [300, 10]");
  EXPECT_EQ(error({{"a", {{0, T::BeamBending}}, {}, 0, 10}}),
            where + "'a': bounds must satisfy 0 < lower <= upper, got [0, 10]");
  EXPECT_EQ(error({{"a", {{5, T::BeamBending}}, {}, 1, 1000}}), where + "'a': zone 5 does not exist (the model has 3)");
  EXPECT_EQ(error({{"a", {{0, T::BeamBending}}, {}, 1, 1000}, {"b", {{0, T::BeamBending}}, {}, 1, 1000}}),
            where + "'b': beam bending of zone 'spanwise veins' is already fitted by parameter 'a'");
  EXPECT_EQ(error({{"a", {{0, T::BeamBending}, {0, T::BeamTorsion}}, {}, 1, 1000}}),
            where + "'a': ties values that differ at the start (120 and 60)");
  EXPECT_EQ(error({{"a", {{0, T::BeamBending}}, {}, 200, 1000}}),
            where + "'a': starts at 120, outside its bounds [200, 1000]");
  EXPECT_EQ(error({{"a", {{0, T::BeamBending}}, {0}, 1, 1000}}),
            where + "'a': mixes zone factors and root springs (they have different units)");
  EXPECT_EQ(error({{"a", {}, {}, 1, 1000}}), where + "'a': names no zone term and no root spring");
  EXPECT_EQ(error({{"a", {}, {7}, 1e-5, 1}}), where + "'a': node index 7 holds no root spring");
  EXPECT_EQ(error({{"a", {{2, T::BeamBending}}, {}, 1, 1000}}),
            where + "'a': scales no stiffness of this model (no element of its zones has the term, or the skin is "
                    "not a plate)");
  EXPECT_EQ(error({{"a", {{2, T::PlateBending}}, {}, 1, 1000}}, StructureOptions{}),
            where + "'a': scales no stiffness of this model (no element of its zones has the term, or the skin is "
                    "not a plate)");
}
