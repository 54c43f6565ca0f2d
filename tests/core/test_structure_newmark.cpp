// Newmark's average-acceleration rule on a cantilever against the closed-form modal responses.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/common/errors.hpp"
#include "core/structure/modal_analysis.hpp"
#include "core/structure/newmark.hpp"
#include "core/structure/static_solver.hpp"
#include "tests/core/test_structure_models.hpp"

using namespace flapsim;
using std::numbers::pi;

namespace {

FeModel cantilever_model() {
  StructureOptions o;
  o.dofs = DofSet::Paper;
  o.stiffness_factor = 1.0;
  return assemble_fe_model(test::cantilever(10, 1.0, test::tube(0.015, 0.02), test::isotropic(2.0e11, 0.3, 7800.0)), o);
}

// Runs `steps` load-free steps released at rest from the mode shape q0 (its acceleration -w^2 q0, as the
// equation of motion gives) and returns the last deflection.
Eigen::VectorXd free_response(const NewmarkStepper& stepper, const Mode& mode, const Eigen::VectorXd& q0, int steps) {
  NewmarkState s = stepper.rest();
  s.q = q0;
  s.a = -mode.eigenvalue * q0;
  const Eigen::VectorXd no_load = Eigen::VectorXd::Zero(q0.size());
  for (int k = 0; k < steps; ++k) s = stepper.advance(s, stepper.solve(no_load, s));
  return s.q;
}

}  // namespace

// Released from its first mode shape, the undamped cantilever oscillates as q0 cos(w t). The rule's only
// error is a period elongation of (w dt)^2 / 12 (Bathe, Finite Element Procedures, Fig. 9.3): with
// 200 steps a period it is 8e-5 of a period, so half and whole periods match within 0.1 % of q0.
TEST(StructureNewmark, FirstModeOscillatesAtItsFrequency) {
  const FeModel fe = cantilever_model();
  const Mode mode = modal_analysis(fe, {.modes = 1}).front();
  const double period = 1 / mode.frequency_hz;
  const NewmarkStepper stepper(fe, period / 200, 0.0);
  const Eigen::VectorXd& q0 = mode.shape;
  EXPECT_LT((free_response(stepper, mode, q0, 100) + q0).norm(), 1e-3 * q0.norm());
  EXPECT_LT((free_response(stepper, mode, q0, 200) - q0).norm(), 1e-3 * q0.norm());
  EXPECT_LT(free_response(stepper, mode, q0, 50).norm(), 1e-2 * q0.norm());  // a quarter period: through zero
}

// Stiffness-proportional damping c gives the mode the ratio zeta = c w / 2, so its amplitude after n
// periods is exp(-2 pi n zeta / sqrt(1 - zeta^2)) (Clough & Penzien, Dynamics of Structures, Eq. 2-43);
// within 1 % at 200 steps a period.
TEST(StructureNewmark, StiffnessDampingDecaysTheModeAtItsRatio) {
  const FeModel fe = cantilever_model();
  const Mode mode = modal_analysis(fe, {.modes = 1}).front();
  const double zeta = 0.02, period = 1 / mode.frequency_hz;
  const NewmarkStepper stepper(fe, period / 200, stiffness_damping_for(zeta, mode.frequency_hz));
  const double ratio = mode.shape.dot(fe.M * free_response(stepper, mode, mode.shape, 5 * 200));  // mass-normalised
  const double expected = std::exp(-2 * pi * 5 * zeta / std::sqrt(1 - zeta * zeta));
  EXPECT_NEAR(ratio, expected, 0.01 * expected);
}

// A constant load on a damped structure settles on the static deflection K^-1 f (to 1e-6 relative).
TEST(StructureNewmark, ConstantLoadSettlesOnTheStaticDeflection) {
  const FeModel fe = cantilever_model();
  const Mode mode = modal_analysis(fe, {.modes = 1}).front();
  const NewmarkStepper stepper(fe, 0.1 / mode.frequency_hz, stiffness_damping_for(0.5, mode.frequency_hz));
  const Eigen::VectorXd load = Eigen::VectorXd::Constant(fe.K.rows(), 1.0);
  const Eigen::VectorXd q_static = StaticSolver(fe).solve(load);
  NewmarkState s = stepper.rest();
  for (int k = 0; k < 2000; ++k) s = stepper.advance(s, stepper.solve(load, s));
  EXPECT_LT((s.q - q_static).norm(), 1e-6 * q_static.norm());
}

TEST(StructureNewmark, BadStepOrDampingIsAnInputError) {
  const FeModel fe = cantilever_model();
  EXPECT_THROW((NewmarkStepper{fe, 0.0, 0.0}), InputError);
  EXPECT_THROW((NewmarkStepper{fe, 1e-4, -1.0}), InputError);
}
