// Assembled K and M: symmetry, definiteness, rigid-body modes, Spectra against a dense solver, and the
// messages for models that cannot carry load.
#include <gtest/gtest.h>

#include <numbers>

#include "core/common/errors.hpp"
#include "core/structure/fe_model.hpp"
#include "core/structure/mesh_refinement.hpp"
#include "core/structure/modal_analysis.hpp"
#include "core/structure/static_solver.hpp"
#include "tests/core/test_structure_models.hpp"

using namespace flapsim;

namespace {

const Material kCuticle = test::isotropic(1.0e10, 0.3, 1200.0);  // Smith (1996) Table 2: E, rho
const BeamSection kVein = test::tube(60e-6, 70e-6);              // Table 2 vein, beam type 2

StructureOptions options(DofSet dofs, SkinModel skin) {
  StructureOptions o;
  o.dofs = dofs;
  o.skin = skin;
  return o;
}

double asymmetry(const SparseMatrix& A) {
  return SparseMatrix(A - SparseMatrix(A.transpose())).norm() / A.norm();
}

struct Variant {
  DofSet dofs;
  SkinModel skin;
  bool triangles;
};
const Variant kVariants[] = {{DofSet::Paper, SkinModel::Membrane, false}, {DofSet::Paper, SkinModel::Plate, true},
                             {DofSet::Full, SkinModel::Membrane, true}, {DofSet::Full, SkinModel::Plate, false}};

}  // namespace

// K and M symmetric (to rounding), M positive definite, K positive definite once the root is clamped,
// for both dof sets and both skin models.
TEST(StructureFeModel, MatricesAreSymmetricAndDefinite) {
  for (const Variant& v : kVariants) {
    const WingModel wing = test::veined_plate(3, 4, 0.02, 0.05, kCuticle, kVein, v.triangles, true);
    const FeModel fe = assemble_fe_model(wing, options(v.dofs, v.skin));
    const int free_nodes = 4 * 5 - 4;
    EXPECT_EQ(fe.dofs.size(), free_nodes * (v.dofs == DofSet::Paper ? 3 : 6));
    EXPECT_LT(asymmetry(fe.K), 1e-13);
    EXPECT_LT(asymmetry(fe.M), 1e-13);
    EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(Eigen::MatrixXd(fe.M)).info(), Eigen::Success);
    EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(Eigen::MatrixXd(fe.K)).info(), Eigen::Success);
  }
}

// Spectra's shift-invert Lanczos on the CHOLMOD factor agrees with a dense generalized eigensolver
// (Eigen's GeneralizedSelfAdjointEigenSolver) on a small model; modes come back mass-normalised.
// Tolerance 1e-8 relative (both are converged to rounding).
TEST(StructureFeModel, SparseModesMatchDenseSolver) {
  for (const Variant& v : kVariants) {
    const WingModel wing = test::veined_plate(3, 4, 0.02, 0.05, kCuticle, kVein, v.triangles, true);
    const FeModel fe = assemble_fe_model(wing, options(v.dofs, v.skin));
    const auto modes = modal_analysis(fe, {.modes = 6});
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense{Eigen::MatrixXd(fe.K), Eigen::MatrixXd(fe.M)};
    ASSERT_EQ(modes.size(), 6u);
    for (int k = 0; k < 6; ++k) {
      const double f = std::sqrt(dense.eigenvalues()[k]) / (2 * std::numbers::pi);
      EXPECT_NEAR(modes[k].frequency_hz, f, 1e-8 * f) << "mode " << k + 1;
      EXPECT_NEAR(modes[k].shape.dot(fe.M * modes[k].shape), 1.0, 1e-10);
      EXPECT_NEAR(modes[k].shape.dot(fe.K * modes[k].shape), modes[k].eigenvalue, 1e-8 * modes[k].eigenvalue);
    }
  }
}

// A free model has as many zero-frequency modes as its dofs admit rigid motions: 6 on the full set, 3 (w,
// theta_x, theta_y) on the paper's, found with a negative shift and classified as rigid body.
TEST(StructureFeModel, FreeModelHasRigidBodyModes) {
  for (const Variant& v : kVariants) {
    const WingModel wing = test::veined_plate(3, 4, 0.02, 0.05, kCuticle, kVein, v.triangles, false);
    const FeModel fe = assemble_fe_model(wing, options(v.dofs, v.skin));
    const int rigid = v.dofs == DofSet::Full ? 6 : 3;
    EXPECT_EQ(static_cast<int>(free_rigid_motions(fe).size()), rigid);
    const auto modes = modal_analysis(fe, {.modes = rigid + 2, .shift = -std::pow(2 * std::numbers::pi * 10.0, 2)});
    const double first_elastic = modes[rigid].frequency_hz;
    EXPECT_GT(first_elastic, 1.0);
    for (int k = 0; k < rigid; ++k) {
      EXPECT_LT(modes[k].frequency_hz, 1e-4 * first_elastic) << "mode " << k + 1;
      EXPECT_EQ(modes[k].kind, ModeKind::RigidBody);
    }
    EXPECT_NE(modes[rigid].kind, ModeKind::RigidBody);
  }
}

// The factor is kept: solves with different loads reuse it and satisfy K q = f.
TEST(StructureFeModel, StaticSolverReusesFactor) {
  const WingModel wing = test::veined_plate(3, 4, 0.02, 0.05, kCuticle, kVein, false, true);
  const FeModel fe = assemble_fe_model(wing, options(DofSet::Paper, SkinModel::Membrane));
  const StaticSolver solver(fe);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd f = Eigen::VectorXd::Random(fe.dofs.size()) * 1e-4;
    const Eigen::VectorXd q = solver.solve(f);
    EXPECT_LT((fe.K * q - f).norm(), 1e-10 * f.norm());
  }
}

// Models that cannot carry load stop with one line naming the model and the free motion or nodes.
TEST(StructureFeModel, SingularStiffnessIsExplained) {
  const auto paper_membrane = options(DofSet::Paper, SkinModel::Membrane);
  WingModel loose = test::veined_plate(2, 2, 0.02, 0.05, kCuticle, kVein, false, false);
  EXPECT_EQ(test::input_error_of([&] { StaticSolver{assemble_fe_model(loose, paper_membrane)}; }),
            "veined plate: stiffness matrix is singular: the model can translate in z, rotate about x and rotate "
            "about y (no clamped node?)");
  EXPECT_EQ(test::input_error_of([&] { modal_analysis(assemble_fe_model(loose, paper_membrane), {.modes = 2}); }),
            test::input_error_of([&] { StaticSolver{assemble_fe_model(loose, paper_membrane)}; }));

  WingModel island = test::veined_plate(2, 2, 0.02, 0.05, kCuticle, kVein, false, true);
  const int a = test::add_node(island, 0.03, 0.01), b = test::add_node(island, 0.03, 0.02);
  test::add_element(island, ElementShape::Beam2, {a, b, -1, -1});
  EXPECT_EQ(test::input_error_of([&] { StaticSolver{assemble_fe_model(island, paper_membrane)}; }),
            "veined plate: stiffness matrix is singular: nodes 10, 11 are not connected to the clamped root by "
            "any element");

  WingModel bare = test::plate(2, 2, 0.02, 0.05, 50e-6, 50e-6, kCuticle, false);  // skin, no veins
  for (auto& n : bare.nodes) n.clamped = n.xy.y() == 0.0;
  EXPECT_EQ(test::input_error_of([&] { StaticSolver{assemble_fe_model(bare, paper_membrane)}; }),
            "plate: free nodes 4, 5, 6, 7, 8, 9 lie on no vein (beam element): the membrane skin gives no "
            "out-of-plane stiffness (use the plate skin: skin = \"plate\" in [structure] or the model, or --skin plate)");
  EXPECT_NO_THROW(StaticSolver{assemble_fe_model(bare, options(DofSet::Paper, SkinModel::Plate))});

  EXPECT_EQ(test::input_error_of([&] { modal_analysis(assemble_fe_model(bare, options(DofSet::Paper, SkinModel::Plate)), {.modes = 18}); }),
            "plate: 18 modes asked for, but the model has 18 dof (at most 17 modes)");
}

// Mode names follow the shape: on a clamped plate strip (span 3 x chord) the classification agrees with
// the chordwise symmetry of w (bending: w(x) = w(c - x); torsion: w(x) = -w(c - x)).
TEST(StructureFeModel, ModesAreClassifiedByShape) {
  WingModel strip = test::plate(4, 12, 0.02, 0.06, 50e-6, 50e-6, kCuticle, false);
  for (auto& n : strip.nodes) n.clamped = n.xy.y() == 0.0;
  const FeModel fe = assemble_fe_model(strip, options(DofSet::Paper, SkinModel::Plate));
  const auto modes = modal_analysis(fe, {.modes = 5});
  int bending = 0, torsion = 0;
  for (const Mode& mode : modes) {
    const NodalField q = fe.dofs.scatter(mode.shape);
    double mirrored = 0.0, norm = 0.0;
    for (std::size_t n = 0; n < strip.nodes.size(); ++n) {
      const int mirror = static_cast<int>(n) + 4 - 2 * static_cast<int>(n % 5);  // node at x -> c - x
      mirrored += q(2, n) * q(2, mirror);
      norm += q(2, n) * q(2, n);
    }
    const bool antisymmetric = mirrored < -0.9 * norm, symmetric = mirrored > 0.9 * norm;
    ASSERT_TRUE(symmetric || antisymmetric) << mode.label();
    EXPECT_EQ(mode.kind, antisymmetric ? ModeKind::Torsion : ModeKind::Bending) << mode.frequency_hz;
    EXPECT_EQ(mode.order, antisymmetric ? ++torsion : ++bending);
  }
  EXPECT_EQ(modes[0].label(), "1st bending");
  EXPECT_GE(torsion, 1);
  EXPECT_GE(bending, 2);
}

TEST(StructureFeModel, ModeLabels) {
  Mode m;
  m.kind = ModeKind::Torsion;
  m.order = 2;
  EXPECT_EQ(m.label(), "2nd torsion");
  m.order = 13;
  EXPECT_EQ(m.label(), "13th torsion");
  m.kind = ModeKind::InPlane;
  m.order = 21;
  EXPECT_EQ(m.label(), "21st in-plane");
  m.kind = ModeKind::RigidBody;
  EXPECT_EQ(m.label(), "rigid body");
}

// Refinement shares edge nodes: a 2 x 3 plate refined by 3 is the 6 x 9 plate (same nodes, elements and
// frequencies to rounding); veins on the coarse grid lines are split onto the skin's edge nodes; an
// exact cantilever deflection stays exact.
TEST(StructureFeModel, RefinementSharesEdgeNodes) {
  const auto o = options(DofSet::Paper, SkinModel::Plate);
  for (bool triangles : {false, true}) {
    WingModel coarse = test::plate(2, 3, 0.02, 0.05, 60e-6, 40e-6, kCuticle, triangles);
    WingModel direct = test::plate(6, 9, 0.02, 0.05, 60e-6, 40e-6, kCuticle, triangles);
    for (WingModel* w : {&coarse, &direct})
      for (auto& n : w->nodes) n.clamped = n.xy.y() == 0.0;
    const WingModel fine = refine_wing_model(coarse, 3);
    ASSERT_EQ(fine.nodes.size(), direct.nodes.size());
    EXPECT_EQ(fine.elements.size(), direct.elements.size());
    EXPECT_EQ(std::count_if(fine.nodes.begin(), fine.nodes.end(), [](const StructNode& n) { return n.clamped; }), 7);
    const auto f_fine = modal_analysis(assemble_fe_model(fine, o), {.modes = 3});
    const auto f_direct = modal_analysis(assemble_fe_model(direct, o), {.modes = 3});
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(f_fine[k].frequency_hz, f_direct[k].frequency_hz, 1e-9 * f_direct[k].frequency_hz);
    const WingModel veined = refine_wing_model(test::veined_plate(2, 3, 0.02, 0.05, kCuticle, kVein, triangles, true), 3);
    EXPECT_EQ(veined.nodes.size(), direct.nodes.size());  // vein nodes are skin nodes
    EXPECT_EQ(veined.elements.size(), direct.elements.size() + 3 * (2 * 4 + 3 * 3));
  }
  const WingModel beam = test::cantilever(2, 0.05, kVein, kCuticle);
  const auto deflection = [](const WingModel& w) {
    const FeModel fe = assemble_fe_model(w, options(DofSet::Paper, SkinModel::Membrane));
    NodalField f = NodalField::Zero(6, static_cast<int>(w.nodes.size()));
    f(2, 2) = 1e-4;  // node 2 is the tip, also after refinement (original nodes keep their index)
    return fe.dofs.scatter(StaticSolver(fe).solve(fe.dofs.gather(f)))(2, 2);
  };
  EXPECT_NEAR(deflection(refine_wing_model(beam, 4)), deflection(beam), 1e-10 * deflection(beam));
}
