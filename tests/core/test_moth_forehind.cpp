// The moth's fore and hind wings (assets/moth/README.md, Fore and hind wings): the two outlines tile the
// combined wing's, the pair passes the overlap check and flies, and a root-angle phase shifts every angle.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "core/case/case_run.hpp"
#include "core/case/input/case_overrides.hpp"
#include "core/case/input/wing_model_file.hpp"
#include "core/io/csv_table.hpp"
#include "core/io/shipped_data.hpp"
#include "core/io/staged_output.hpp"
#include "core/output/wings_csv.hpp"
#include "tests/core/test_case_files.hpp"

namespace flapsim {
namespace {

Planform moth_outline(const std::string& file) { return read_outline(asset_path("moth/" + file)); }

// The shipped outlines: the combined wing's and its two parts'.
struct MothOutlines : ::testing::Test {
  const Planform combined = moth_outline("outline.csv");
  const Planform forewing = moth_outline("forewing_outline.csv");
  const Planform hindwing = moth_outline("hindwing_outline.csv");
};

TEST_F(MothOutlines, TheTwoAddUpToTheCombinedArea) {
  // Polygons that share the anal margin 42-45-58-61-62 and together run round the combined outline: their
  // areas add exactly, up to rounding (1e-12 relative).
  EXPECT_NEAR(forewing.area() + hindwing.area(), combined.area(), 1e-12 * combined.area());
  EXPECT_GT(hindwing.area(), 0.2 * combined.area());  // the split is not degenerate
  EXPECT_GT(forewing.area(), 0.5 * combined.area());
  EXPECT_EQ(forewing.span(), combined.span());  // the forewing carries the tip (node 6)
  EXPECT_NEAR(hindwing.span(), 0.0256249, 1e-12);  // the hindwing's outermost point: the tornus, node 62
}

TEST_F(MothOutlines, EveryPointOfTheCombinedWingLiesInExactlyOneOfThem) {
  // A 300 x 300 grid over the combined wing's box, offset so that no point falls on an outline: each point
  // of the combined outline is in one part, none in both, none outside the combined outline in a part.
  double x0 = 1e9, x1 = -1e9;
  for (const Vec2& p : combined.outline()) x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
  const int n = 300;
  int inside = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Vec2 p(x0 + (i + 0.5 + 1e-3 * std::sqrt(2.0)) / n * (x1 - x0),
                   (j + 0.5 + 1e-3 * std::sqrt(3.0)) / n * combined.span());
      const bool in_fore = forewing.contains(p), in_hind = hindwing.contains(p);
      ASSERT_FALSE(in_fore && in_hind) << "(" << p.x() << ", " << p.y() << ") in both";
      ASSERT_EQ(combined.contains(p), in_fore || in_hind) << "(" << p.x() << ", " << p.y() << ")";
      inside += combined.contains(p);
    }
  EXPECT_GT(inside, n * n / 4);  // the grid samples the wing
}

// The shipped pair on a coarse lattice with a prescribed wake: `steps` steps.
CaseSpec coarse_forehind(int steps) {
  CaseSpec spec = load_case(asset_path("cases/manduca_forehind_split.toml"));
  spec.lattice.n_chord = 3;
  spec.lattice.n_span = 6;
  spec.wake.model = WakeModel::prescribed;
  spec.time.steps = steps;
  return spec;
}

TEST(MothForeHind, TheShippedForcedPairLoadsAndRuns) {
  // Both wings in the file, moth_forewing and moth_hindwing, symmetric, in phase; CaseRun's overlap check
  // accepts the two surfaces that touch along the anal margin; wings.csv holds the four wings.
  CaseSpec spec = coarse_forehind(3);
  ASSERT_EQ(spec.wing_count(), 2);
  EXPECT_EQ(spec.wing.planform, PlanformKind::MothForewing);
  EXPECT_EQ(spec.more_wings[0].wing.planform, PlanformKind::MothHindwing);
  EXPECT_EQ(spec.more_wings[0].motion.phase, 0.0);
  testing::ScratchDir dir;
  {
    StagedOutput out(dir.path() / "run");
    CaseRun(spec).run(out, CaseRunOptions{});
    out.commit();
  }
  const CsvTable wings = CsvTable::read((dir.path() / "run/wings.csv").string());
  ASSERT_EQ(wings.rows(), 4u * 3u);
  const std::vector<std::string> names = {"forewing", "hindwing", "forewing (mirror)", "hindwing (mirror)"};
  for (std::size_t w = 0; w < 4; ++w) {
    EXPECT_EQ(wings.text(8 + w, "wing"), names[w]);
    EXPECT_TRUE(std::isfinite(wings.number(8 + w, "Fz")));
    EXPECT_NE(wings.number(8 + w, "Fz"), 0.0);
  }
  const auto summary = nlohmann::json::parse(std::ifstream(dir.path() / "run/summary.json"));
  EXPECT_EQ(summary["wings"].size(), 4u);
}

TEST(MothForeHind, ARootAnglePhaseLeadsEveryAngle) {
  // phase_deg = 90: every root angle and the twist a quarter period ahead of the unshifted file's.
  const auto motion = [](const std::string& phase) {
    return parse_case("[flow]\nspeed = 3.36\n[wing]\nplanform = \"moth\"\n[motion]\nkind = \"root_angles\"\n"
                          "file = \"asset:kinematics/manduca_22hz.toml\"\n" + phase + "[time]\nsteps = 2\ndt = 0.001\n",
                      "/cases/phase.toml")
        .motion;
  };
  const MotionSpec base = motion(""), lead = motion("phase_deg = 90.0\n");
  EXPECT_NEAR(lead.phase, M_PI / 2, 1e-15);
  const double quarter = 0.25 / base.frequency_hz;
  for (double t : {0.0, 0.003, 0.017}) {
    EXPECT_NEAR(lead.angles.phi->at(t).value, base.angles.phi->at(t + quarter).value, 1e-12) << t;
    EXPECT_NEAR(lead.angles.theta->at(t).rate, base.angles.theta->at(t + quarter).rate, 1e-9) << t;
    EXPECT_NEAR(lead.angles.psi->at(t).value, base.angles.psi->at(t + quarter).value, 1e-12) << t;
    EXPECT_NEAR(lead.angles.twist->at(t).accel, base.angles.twist->at(t + quarter).accel, 1e-6) << t;
  }
  EXPECT_GT(std::abs(lead.angles.phi->at(0.0).value - base.angles.phi->at(0.0).value), 0.1);  // it moved
}

// A shipped case made free ([coupling] wing = "free") on a coarse lattice with a prescribed wake, `steps`
// steps: each step's largest structural deflection, and the snapshot's wings.
struct FreeRun {
  std::vector<double> tip;
  std::vector<WingSnapshot> last;
  AeroSnapshot last_snapshot;
};
FreeRun free_run(const std::string& asset, int steps) {
  // manduca_free.toml's coupling, for either case
  const CaseOverrides free{{"coupling.wing", "free"}, {"coupling.tolerance", 0.01}, {"coupling.max_iterations", 30}};
  CaseSpec spec = load_case(asset_path(asset), free);
  spec.lattice.n_chord = 3;
  spec.lattice.n_span = 6;
  spec.wake.model = WakeModel::prescribed;
  spec.time.steps = steps;
  FreeRun r;
  run_steps(spec, [&](const CaseStep& s) {
    EXPECT_TRUE(s.coupling && s.coupling->converged) << asset << ", step " << s.index;
    r.tip.push_back(s.coupling ? s.coupling->tip_deflection : 0.0);
    r.last = s.snapshot.wings;
    r.last_snapshot = s.snapshot;
    return true;
  });
  return r;
}

TEST(MothForeHind, TheFreePairBendsTheOneStructureAsTheCombinedWingDoes) {
  // One structure under both surfaces: the loads of both reach it and its deflection moves both. The same
  // structure under the combined wing bends alike at the start of the downstroke, where the inertial load
  // dominates: the largest deflection within 5 % at steps 2 to 5 (measured: within 2 %). Step 1 follows the
  // impulsive start, whose loads the cut changes most (11 % there), and is not compared.
  const FreeRun pair = free_run("cases/manduca_forehind_split.toml", 6);
  const FreeRun whole = free_run("cases/manduca_free.toml", 6);
  ASSERT_EQ(pair.tip.size(), 6u);
  for (std::size_t k = 2; k < pair.tip.size(); ++k) EXPECT_NEAR(pair.tip[k], whole.tip[k], 0.05 * whole.tip[k]) << k;
  EXPECT_GT(whole.tip.back(), 1e-5);
  // Each snapshot wing carries its own lattice's deflection; the structure is drawn with the forewing pair.
  ASSERT_EQ(pair.last.size(), 4u);
  for (const WingSnapshot& w : pair.last) EXPECT_EQ(w.deflection.size(), w.corners.size()) << w.name;
  EXPECT_NE(pair.last[0].structure, nullptr);
  EXPECT_EQ(pair.last[1].structure, nullptr);
  const auto largest = [](const std::vector<double>& v) {
    double m = 0;
    for (double x : v) m = std::max(m, std::abs(x));
    return m;
  };
  EXPECT_GT(largest(pair.last[1].deflection), 0.0);  // the hindwing moves with the structure
}

TEST(MothForeHind, TheOneSurfacePairIsTheCombinedWingWithItsLoadsSplit) {
  // manduca_forehind_free.toml flies the combined wing's lattice and structure: the same deflections as
  // manduca_free.toml to the last bit (same inputs, same arithmetic), and wings.csv's rows are the fore and
  // hind wings of each side, adding up to the side's loads; the forewing, 72 % of the area with the leading
  // edge, carries most of the lift.
  const FreeRun parts = free_run("cases/manduca_forehind_free.toml", 4);
  const FreeRun whole = free_run("cases/manduca_free.toml", 4);
  ASSERT_EQ(parts.tip.size(), 4u);
  for (std::size_t k = 0; k < parts.tip.size(); ++k) EXPECT_EQ(parts.tip[k], whole.tip[k]) << k;
  EXPECT_GT(whole.tip.back(), 1e-5);
  const std::vector<WingRow> rows = wing_rows(parts.last_snapshot);
  const std::vector<std::string> names = {"forewing", "hindwing", "forewing (mirror)", "hindwing (mirror)"};
  ASSERT_EQ(rows.size(), names.size());
  for (std::size_t k = 0; k < rows.size(); ++k) EXPECT_EQ(rows[k].name, names[k]);
  ASSERT_EQ(parts.last.size(), 2u);
  for (std::size_t w = 0; w < 2; ++w) {
    const WingSnapshot& side = parts.last[w];
    const WingSnapshot& combined = whole.last[w];
    EXPECT_EQ(side.loads.force_i, combined.loads.force_i) << side.name;
    const WingForceRow all = wing_force_row(side.loads, side.placement);
    for (std::size_t c = 0; c < WingForceRow::kColumns; ++c)
      EXPECT_NEAR(rows[2 * w].forces.values[c] + rows[2 * w + 1].forces.values[c], all.values[c],
                  1e-12 * (std::abs(all.values[c]) + 1e-6))
          << side.name << ", " << WingForceRow::kHeader[c];
  }
  const double fore_lift = rows[0].forces.values[6], hind_lift = rows[1].forces.values[6];
  EXPECT_GT(std::abs(fore_lift), std::abs(hind_lift));
}

TEST(MothForeHindErrors, TheWingsOfOneStructureMoveAlike) {
  // A phase lag is a study of separate wings: on one structure it is an error at the lagging wing.
  const std::string text = R"([flow]
speed = 3.36
[[wing]]
name = "forewing"
planform = "moth_forewing"
[wing.motion]
kind = "root_angles"
file = "asset:kinematics/manduca_22hz.toml"
[[wing]]
name = "hindwing"
planform = "moth_hindwing"
[wing.motion]
kind = "root_angles"
file = "asset:kinematics/manduca_22hz.toml"
phase_deg = -10.0
[time]
steps = 3
dt = 0.001
[structure]
model = "moth"
[coupling]
wing = "free"
)";
  const std::string m = testing::input_error([&] { CaseRun(parse_case(text, "/cases/bad.toml")); });
  EXPECT_EQ(m, "/cases/bad.toml:10: [wing[2]] name: the wings of one [structure] move as one, and this wing's root "
               "motion differs from the first's at t = 0 s: give it the same [wing.motion] (phase included)");
}

TEST(MothForeHindErrors, APartOfTheMothTakesNoModel) {
  const std::string m = testing::input_error([] {
    parse_case("[flow]\nspeed = 3.36\n[wing]\nplanform = \"moth_hindwing\"\nmodel = \"asset:moth/model.toml\"\n"
               "[time]\nsteps = 2\ndt = 0.001\n",
               "/cases/bad.toml");
  });
  EXPECT_EQ(m, "/cases/bad.toml:5: [wing] model: the moth's fore and hind wing outlines are shipped with "
               "assets/moth; a wing model needs planform = \"moth\"");
}

}  // namespace
}  // namespace flapsim
