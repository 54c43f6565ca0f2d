// The vortex-lattice solver's contract: solve/commit, reuse of the factorization, shapes supplied by the
// caller, mirror images, snapshots, reproducibility and the errors it reports.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <functional>
#include <string>

#include "core/common/errors.hpp"
#include "core/kinematics/frames.hpp"
#include "test_aero_cases.hpp"

using namespace flapsim;
using namespace flapsim::test;

TEST(AeroSolver, RigidHeaveAndPitchReuseTheFactorization) {
  for (auto motion : {std::shared_ptr<const Motion>(heave_motion(0.1, 0.2, 0.0)),
                      std::shared_ptr<const Motion>(pitch_motion(3 * kDeg, 0.2, 0.0, 0.25))}) {
    AeroSolver s(symmetric_wing(Planform::rectangle(3.0, 1.0), {4, 6}, motion, 2 * kDeg, 0.25, 12, WakeModel::free));
    run(s);
    EXPECT_EQ(s.factorizations(), 1);
  }
}

TEST(AeroSolver, FlappingPairRebuildsEveryStep) {
  // The wing and its image change their relative geometry as they flap about the root.
  AeroSolver s(flapping_plate(6, WakeModel::free));
  run(s);
  EXPECT_EQ(s.factorizations(), 6);
}

TEST(AeroSolver, SolveIsRepeatableAndChangesNoState) {
  AeroSolver s(flapping_plate(10, WakeModel::free));
  for (int k = 0; k < 4; ++k) {
    s.solve();
    s.commit();
  }
  const std::vector<double> first = s.solve().wings[0].circulation;
  // A different shape in between (tip bent up), then the motion's shape again.
  WingShape bent;
  s.motion_shape(0, s.time(), bent);
  for (Vec3& c : bent.corners) c.z() += 0.05 * c.y() * c.y();
  const std::vector<double> deformed = s.solve(std::span<const WingShape>(&bent, 1)).wings[0].circulation;
  const std::vector<double> again = s.solve().wings[0].circulation;
  EXPECT_EQ(first, again);
  EXPECT_NE(first, deformed);
  EXPECT_EQ(s.step(), 4);
  EXPECT_EQ(s.history().size(), 4u);
}

TEST(AeroSolver, ImageEqualsAnExplicitMirrorWing) {
  // The symmetric run's implicit image against a second, real wing: the mirrored lattice flapping the
  // other way. Same flow, so the same circulation (the mirror's rings run the other way: opposite sign)
  // and the same wake.
  const int steps = 8;
  AeroConfig sym = flapping_plate(steps, WakeModel::free);
  sym.root_joined = false;  // the explicit pair sees its root edges as free edges too
  AeroConfig pair = sym;
  pair.symmetric = false;
  pair.wings.push_back({"left", mirror_lattice(sym.wings[0].lattice), flap_about_root(-30 * kDeg, 0.1)});
  AeroSolver a(sym), b(pair);
  AeroSnapshot sa, sb;
  for (int k = 0; k < steps; ++k) {
    a.solve();
    b.solve();
    a.commit(&sa);
    b.commit(&sb);
  }
  ASSERT_EQ(sa.wings.size(), 2u);
  ASSERT_EQ(sb.wings.size(), 2u);
  for (std::size_t q = 0; q < sa.wings[0].circulation.size(); ++q) {
    EXPECT_NEAR(sa.wings[0].circulation[q], sb.wings[0].circulation[q], 1e-10);
    EXPECT_NEAR(sa.wings[0].circulation[q], -sb.wings[1].circulation[q], 1e-10);
  }
  for (std::size_t n = 0; n < sa.wings[1].wake_nodes.size(); ++n)
    EXPECT_LT((sa.wings[1].wake_nodes[n] - sb.wings[1].wake_nodes[n]).norm(), 1e-10);
  EXPECT_LT((sa.totals.force_i - sb.totals.force_i).norm(), 1e-9 * sa.totals.force_i.norm());
  EXPECT_NEAR(sa.totals.power, sb.totals.power, 1e-9 * std::abs(sa.totals.power));
  EXPECT_NEAR(sa.totals.force_i.y(), 0.0, 1e-12);  // the pair's side forces cancel
}

TEST(AeroSolver, SnapshotHoldsWingsImagesAndWake) {
  AeroSolver s(flapping_plate(5, WakeModel::free));
  AeroSnapshot snap;
  std::vector<double> trailing_edge;  // TE-row circulation of each step, newest last
  for (int k = 0; k < 5; ++k) {
    const AeroSolution& sol = s.solve();
    const auto& g = sol.wings[0].circulation;
    trailing_edge.assign(g.end() - 8, g.end());
    s.commit(&snap);
  }
  EXPECT_EQ(snap.step, 4);
  ASSERT_EQ(snap.wings.size(), 2u);
  const WingSnapshot &right = snap.wings[0], &left = snap.wings[1];
  EXPECT_TRUE(left.image);
  EXPECT_EQ(right.corners.size(), 5u * 9u);
  EXPECT_EQ(right.circulation.size(), 32u);
  EXPECT_EQ(right.wake_rows, 4);  // the wake the last solve saw: one ring row per earlier step
  EXPECT_EQ(right.wake_nodes.size(), 5u * 9u);
  for (std::size_t n = 0; n < right.corners.size(); ++n) EXPECT_EQ(left.corners[n], mirror_y() * right.corners[n]);
  EXPECT_EQ(left.circulation, right.circulation);
  // The shed row sits behind the trailing edge; the newest wake ring carries the previous step's
  // trailing-edge circulation (checked again, over a whole run, in the wake validation).
  EXPECT_GT(right.wake_nodes[0].x(), right.corners[4 * 9].x());
  EXPECT_EQ(left.loads.force_i, mirror_y() * right.loads.force_i);
}

TEST(AeroSolver, ResultsDoNotDependOnTheThreadCount) {
  const int saved = omp_get_max_threads();
  std::vector<TotalLoads> totals;
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    AeroSolver s(flapping_plate(12, WakeModel::free));
    run(s);
    totals.push_back(s.history().back().totals);
  }
  omp_set_num_threads(saved);
  EXPECT_EQ(totals[0].force_i, totals[1].force_i);  // bitwise
  EXPECT_EQ(totals[0].power, totals[1].power);
}

TEST(AeroSolver, NoWakeKeepsTheQuasiSteadyCirculation) {
  // Wake model none: a fixed wing's circulation is the same every step, and no wake is stored.
  AeroSolver s(symmetric_wing(Planform::rectangle(2.0, 1.0), {4, 6}, std::make_shared<FixedMotion>(), 5 * kDeg, 0.2,
                              5, WakeModel::none));
  AeroSnapshot snap;
  std::vector<double> first;
  for (int k = 0; k < 5; ++k) {
    const auto& g = s.solve().wings[0].circulation;
    if (k == 0) first = g;
    EXPECT_EQ(g, first);
    s.commit(&snap);
  }
  EXPECT_EQ(snap.wings[0].wake_rows, 0);
  EXPECT_GT(snap.totals.CL, 0.0);
}

TEST(AeroSolver, WindAxesAreRightHanded) {
  const WindAxes level = wind_axes({3, 0, 0});
  EXPECT_EQ(level.drag, Vec3::UnitX());
  EXPECT_EQ(level.side, Vec3::UnitY());
  EXPECT_EQ(level.lift, Vec3::UnitZ());
  const Vec3 v = Freestream{2.0, 10 * kDeg, 5 * kDeg}.velocity();
  const WindAxes w = wind_axes(v);
  EXPECT_NEAR(w.drag.dot(v.normalized()), 1.0, 1e-15);
  EXPECT_NEAR(w.lift.dot(w.drag), 0.0, 1e-15);
  EXPECT_NEAR(w.drag.cross(w.side).dot(w.lift), 1.0, 1e-15);
  // Tilted back with the stream: lift . x = -sin a cos a cos^2 b / sqrt(1 - sin^2 a cos^2 b).
  const double sa = std::sin(10 * kDeg), ca = std::cos(10 * kDeg), cb = std::cos(5 * kDeg);
  EXPECT_NEAR(w.lift.dot(Vec3::UnitX()), -sa * ca * cb * cb / std::sqrt(1 - sa * sa * cb * cb), 1e-15);
}

TEST(AeroSolver, ReportsNumericalTroubleWhereItHappens) {
  {  // A non-finite corner: the circulation is NaN at step 2.
    AeroSolver s(flapping_plate(5, WakeModel::free));
    for (int k = 0; k < 2; ++k) {
      s.solve();
      s.commit();
    }
    WingShape bad;
    s.motion_shape(0, s.time(), bad);
    bad.corners[7].z() = std::nan("");
    const std::string m = message_of([&] { s.solve(std::span<const WingShape>(&bad, 1)); });
    EXPECT_NE(m.find("step 2"), std::string::npos) << m;
    // The failed solve is not committed, and spoils nothing: the next good solve is the same as on a
    // solver that never saw the bad shape.
    EXPECT_THROW(s.commit(), std::logic_error);
    AeroSolver fresh(flapping_plate(5, WakeModel::free));
    for (int k = 0; k < 2; ++k) {
      fresh.solve();
      fresh.commit();
    }
    EXPECT_EQ(s.solve().wings[0].circulation, fresh.solve().wings[0].circulation);
  }
  {  // Two identical wings in the same place: a singular influence matrix.
    AeroConfig c = flapping_plate(3, WakeModel::free);
    c.wings.push_back(c.wings[0]);
    AeroSolver s(c);
    EXPECT_THROW(s.solve(), NumericalError);
  }
  {  // A wake blow-up (the threshold set absurdly low): thrown at commit, the state left as it was.
    AeroConfig c = flapping_plate(5, WakeModel::free);
    c.blowup_speed_ratio = 1e-6;
    AeroSolver s(c);
    s.solve();
    const std::string m = message_of([&] { s.commit(); });
    EXPECT_NE(m.find("step 0"), std::string::npos) << m;
    EXPECT_NE(m.find("blow-up"), std::string::npos) << m;
    EXPECT_EQ(s.step(), 0);
    EXPECT_TRUE(s.history().empty());
  }
}

TEST(AeroSolver, ZeroCoreRadiusMeansTheDefault) {
  AeroConfig c = flapping_plate(3, WakeModel::free);
  const double expected = default_core_radius(c.wings[0].lattice);
  c.core_radius = 0;
  EXPECT_EQ(AeroSolver(c).config().core_radius, expected);
  // A quarter of the shortest panel mid-line: 4 x 8 panels on a 1 x 2.63 plate, 0.25 chordwise.
  EXPECT_NEAR(expected, 0.25 * 0.25, 1e-15);
  // Uniform panels: the median panel is the smallest, so the wake's core is the same.
  EXPECT_EQ(AeroSolver(c).config().wake_core_radius, expected);
}

// On a planform whose panels shrink towards a pointed tip the wake's default core follows the median
// panel, not the smallest: an ellipse's 6 x 12 lattice has its tip panels 2 % of the root chord long.
TEST(AeroSolver, WakeCoreFollowsTheMedianPanel) {
  const Lattice l = make_lattice(Planform::ellipse(0.5, 0.1), {6, 12, Spacing::Uniform, Spacing::Uniform});
  std::vector<double> sides;
  for (int i = 0; i < l.n_chord; ++i)
    for (int j = 0; j < l.n_span; ++j) {
      const double chord = (l.corners[l.node(i + 1, j)] - l.corners[l.node(i, j)] + l.corners[l.node(i + 1, j + 1)] -
                            l.corners[l.node(i, j + 1)]).norm() / 2;
      const double span = (l.corners[l.node(i, j + 1)] - l.corners[l.node(i, j)] + l.corners[l.node(i + 1, j + 1)] -
                           l.corners[l.node(i + 1, j)]).norm() / 2;
      sides.push_back(std::min(chord, span));
    }
  std::sort(sides.begin(), sides.end());
  EXPECT_DOUBLE_EQ(default_core_radius(l), 0.25 * sides.front());
  EXPECT_DOUBLE_EQ(default_wake_core_radius(l), 0.25 * sides[sides.size() / 2]);
  EXPECT_GT(default_wake_core_radius(l), 3 * default_core_radius(l));
}

TEST(AeroSolver, RejectsBadConfigurationsNamingTheKey) {
  const auto bad = [](auto change) {
    AeroConfig c = flapping_plate(3, WakeModel::free);
    change(c);
    return message_of([&] { AeroSolver s(c); });
  };
  EXPECT_NE(bad([](AeroConfig& c) { c.dt = 0; }).find("[aero] dt"), std::string::npos);
  EXPECT_NE(bad([](AeroConfig& c) { c.core_radius = -1e-3; }).find("core_radius"), std::string::npos);
  EXPECT_NE(bad([](AeroConfig& c) { c.freestream.beta = 0.1; }).find("symmetric"), std::string::npos);
  EXPECT_NE(bad([](AeroConfig& c) { c.freestream.speed = 0; }).find("reference_speed"), std::string::npos);
  EXPECT_NE(bad([](AeroConfig& c) { c.wings.clear(); }).find("wings"), std::string::npos);
}
