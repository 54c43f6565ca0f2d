// Parts of one lattice (core/geometry/lattice_parts.hpp): which panels each holds, and their loads, which add
// up to the wing's and split it as the flow does.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "core/aero/aero_solver.hpp"
#include "core/common/errors.hpp"
#include "core/geometry/lattice_parts.hpp"
#include "core/output/wings_csv.hpp"
#include "test_aero_cases.hpp"

namespace flapsim {
namespace {

// A rectangle of chord c on x in [0, c] cut at half chord into a front and a rear part.
std::vector<Planform> halves(double span, double c) {
  return {Planform::rectangle(span, c / 2), Planform({{c / 2, 0}, {c, 0}, {c, span}, {c / 2, span}}, "rear half")};
}

TEST(LatticeParts, EachPanelGoesToTheOutlineHoldingItsCentre) {
  const Lattice l = make_lattice(Planform::rectangle(1.0, 0.2), {4, 3});
  const WingParts parts = lattice_parts(l, {"front", "rear"}, halves(1.0, 0.2), "test");
  ASSERT_EQ(parts.of_panel.size(), 12u);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_EQ(parts.of_panel[l.panel(i, j)], i < 2 ? 0 : 1) << "panel " << i << ", " << j;
}

TEST(LatticeParts, PartsThatOverlapOrLeaveAPanelOutAreRefused) {
  const Lattice l = make_lattice(Planform::rectangle(1.0, 0.2), {4, 3});
  const std::vector<Planform> both = {Planform::rectangle(1.0, 0.2), Planform::rectangle(1.0, 0.2)};
  const std::vector<Planform> short_rear = {Planform::rectangle(1.0, 0.1),
                                            Planform({{0.1, 0}, {0.2, 0}, {0.2, 0.6}, {0.1, 0.6}}, "rear to 0.6")};
  try {
    lattice_parts(l, {"a", "b"}, both, "case.toml:3: [wing] parts");
    FAIL() << "overlapping parts accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "case.toml:3: [wing] parts: panel (chordwise 1, spanwise 1) lies in both 'a' and 'b'; "
                           "expected parts that do not overlap");
  }
  try {
    lattice_parts(l, {"a", "b"}, short_rear, "case.toml:3: [wing] parts");
    FAIL() << "a panel outside every part accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "case.toml:3: [wing] parts: panel (chordwise 3, spanwise 3) lies in none of the parts; "
                           "expected parts that cover the wing");
  }
}

TEST(LatticeParts, TheSolverRefusesPartsThatDoNotFitTheLattice) {
  const Planform rect = Planform::rectangle(4.0, 1.0);
  AeroConfig c = test::symmetric_wing(rect, {4, 8}, std::make_shared<FixedMotion>(), 5 * test::kDeg, 4.0, 2,
                                      WakeModel::prescribed);
  c.wings[0].parts = {{"front", "rear"}, std::vector<int>(31, 0)};
  EXPECT_THROW(AeroSolver{c}, InputError);
  c.wings[0].parts.of_panel.assign(32, 2);
  EXPECT_THROW(AeroSolver{c}, InputError);
}

TEST(WingParts, TheHalvesOfAFlatWingAddUpToItAndCarryThinAirfoilTheorysShares) {
  // A steady rectangular wing of aspect ratio 20 at 5 deg, cut at half chord. The parts' forces, moments and
  // power add up to the wing's (to rounding), for the wing and its mirror image, and the front half carries
  // the flat plate's share of thin-airfoil theory: Delta p ~ cot(theta / 2) with x = c (1 - cos theta) / 2
  // (Katz & Plotkin, Low-Speed Aerodynamics, 2nd ed., eq. 5.37), so the lift ahead of mid-chord is
  // int_0^{pi/2} (1 + cos theta) d theta / int_0^pi (1 + cos theta) d theta = (pi / 2 + 1) / pi = 0.818. The
  // lattice's share converges to it with the chordwise panels: 4: 0.785, 8: 0.802, 16: 0.812 (within 1 %).
  const double half_span = 10.0, chord = 1.0;
  AeroConfig c = test::symmetric_wing(Planform::rectangle(half_span, chord), {16, 16, Spacing::Uniform, Spacing::Cosine},
                                      std::make_shared<FixedMotion>(), 5 * test::kDeg, half_span, 40, WakeModel::prescribed);
  c.wings[0].parts = lattice_parts(c.wings[0].lattice, {"front", "rear"}, halves(half_span, chord), "test");
  AeroSolver s(c);
  for (int k = 0; k < 39; ++k) {
    s.solve();
    s.commit();
  }
  s.solve();
  AeroSnapshot snap;
  s.snapshot(snap);
  const std::vector<WingRow> rows = wing_rows(snap);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].name, "front");
  EXPECT_EQ(rows[1].name, "rear");
  EXPECT_EQ(rows[2].name, "front (mirror)");
  EXPECT_EQ(rows[3].name, "rear (mirror)");
  for (std::size_t w = 0; w < 2; ++w) {
    const WingForceRow whole = wing_force_row(snap.wings[w].loads, snap.wings[w].placement);
    for (std::size_t k = 0; k < WingForceRow::kColumns; ++k) {
      const double sum = rows[2 * w].forces.values[k] + rows[2 * w + 1].forces.values[k];
      EXPECT_NEAR(sum, whole.values[k], 1e-12 * (std::abs(whole.values[k]) + std::abs(whole.values[6])))
          << "wing " << w << ", column " << WingForceRow::kHeader[k];
    }
  }
  const double front = rows[0].forces.values[6], rear = rows[1].forces.values[6];  // lift
  ASSERT_GT(front + rear, 0);
  const double theory = (std::numbers::pi / 2 + 1) / std::numbers::pi;
  EXPECT_NEAR(front / (front + rear), theory, 0.01 * theory);
}

}  // namespace
}  // namespace flapsim
