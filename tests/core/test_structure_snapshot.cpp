// The structure in a case run's snapshots: the moth's vein network, the nodes' displacement under a
// prescribed twist (closed form), and the nodes placed exactly where the solver put the lattice.
#include <gtest/gtest.h>

#include <cmath>

#include "core/aero/aero_solver.hpp"
#include "core/aero/structure_positions.hpp"
#include "core/case/case_model.hpp"
#include "core/case/case_run.hpp"
#include "core/case/input/wing_model_file.hpp"
#include "core/case/structure_snapshot.hpp"
#include "core/io/shipped_data.hpp"
#include "core/io/staged_output.hpp"
#include "tests/core/test_case_files.hpp"
#include "tests/support/coarse_moth_case.hpp"

namespace flapsim {
namespace {

using test_support::coarse_forced_moth;

// assets/moth: Table 1 of Smith (1996) less the three dropped nodes (nodes.csv), and its veins.
TEST(StructureSnapshot, MothStructureHasItsNodesAndVeins) {
  const WingModel model = load_wing_model(asset_path("moth/model.toml"));
  const WingStructure s = wing_structure(model);
  ASSERT_EQ(s.nodes.size(), 61u);
  EXPECT_EQ(s.veins.size(), 60u);
  EXPECT_EQ(s.nodes[5], Vec3(1.6e-06, 0.0561941, 0.0));  // node 6, the wing tip
  for (const auto& [a, b] : s.veins) {
    EXPECT_NE(a, b);
    EXPECT_LT(std::max(a, b), 61);
  }
}

// A constant twist tau_tip, linear along the span: the section at y turns nose-up by tau = tau_tip y / span
// about the y axis (R2(tau)^T, docs/conventions.md), so (x, y, 0) moves by (x (cos tau - 1), 0, -x sin tau).
TEST(StructureSnapshot, TwistMovesTheNodesAsItTurnsTheSections) {
  const double span = 0.05, tau_tip = 0.4;
  const RootAngleMotion twisted({constant_signal(0), constant_signal(0), constant_signal(0)}, Vec3::Zero(),
                                SpanwiseTwist(constant_signal(tau_tip), span));
  WingStructure s;
  s.nodes = {Vec3(0.01, 0.0, 0.0), Vec3(0.01, 0.025, 0.0), Vec3(-0.004, 0.05, 0.0)};
  const std::vector<Vec3> d = prescribed_displacement(s, twisted, 0.0);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_LT(d[0].norm(), 1e-18);  // the root section does not turn
  for (std::size_t n = 1; n < 3; ++n) {
    const double tau = tau_tip * s.nodes[n].y() / span, x = s.nodes[n].x();
    EXPECT_LT((d[n] - Vec3(x * (std::cos(tau) - 1), 0, -x * std::sin(tau))).norm(), 1e-17);
  }
  const RootAngleMotion rigid({constant_signal(0), constant_signal(0.2), constant_signal(0.5)});
  EXPECT_TRUE(prescribed_displacement(s, rigid, 0.0).empty());
}

// Nodes put on the rest lattice's corners land on the snapshot's corners, for the right wing and its
// mirror image, at every step: the scene places them as the solver placed the lattice.
TEST(StructureSnapshot, NodesOnTheLatticeLandOnItsCorners) {
  const CaseSpec spec = coarse_forced_moth();
  const CaseModel model = build_case_model(spec);
  AeroSolver solver(aero_config(spec, model));
  const auto on_corners = std::make_shared<WingStructure>(WingStructure{model.lattice.corners, {}});
  AeroSnapshot snapshot;
  for (int k = 0; k < 5; ++k) {
    solver.solve();
    solver.commit(&snapshot);
    ASSERT_EQ(snapshot.wings.size(), 2u);
    for (WingSnapshot& w : snapshot.wings) {
      w.structure = on_corners;
      w.node_displacement = prescribed_displacement(*on_corners, *model.motion, snapshot.time);
      ASSERT_FALSE(w.node_displacement.empty());  // the case twists the wing
      const std::vector<Vec3> at = structure_positions(w);
      for (std::size_t n = 0; n < at.size(); ++n) EXPECT_LT((at[n] - w.corners[n]).norm(), 1e-15) << "step " << k;
    }
  }
}

// A forced run with [structure] gives every wing the moth's structure and the twist's displacement.
TEST(StructureSnapshot, ForcedRunCarriesTheStructure) {
  CaseSpec spec = coarse_forced_moth();
  spec.time.steps = 3;
  CaseRun run(spec);
  testing::ScratchDir dir;
  StagedOutput out(dir.path() / "out");
  std::vector<AeroSnapshot> seen;
  CaseRunOptions options;
  options.snapshots = false;
  options.on_snapshot = [&](const AeroSnapshot& s) { seen.push_back(s); };
  ASSERT_EQ(run.run(out, options).status, "ok");
  ASSERT_EQ(seen.size(), 3u);
  const CaseModel model = build_case_model(spec);
  for (const AeroSnapshot& s : seen)
    for (const WingSnapshot& w : s.wings) {
      ASSERT_TRUE(w.structure);
      EXPECT_EQ(w.structure->nodes.size(), 61u);
      EXPECT_EQ(w.node_displacement, prescribed_displacement(*w.structure, *model.motion, s.time));
    }
}

}  // namespace
}  // namespace flapsim
