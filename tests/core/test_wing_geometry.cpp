// Wings of any planform: sections linear between them (taper, sweep, dihedral, twist), camber lines, the
// non-planar lattices they give, overlapping wings, and the errors bad geometry input gives.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "core/aero/classical_theory.hpp"
#include "core/aero/wing_overlap.hpp"
#include "core/common/errors.hpp"
#include "core/common/units.hpp"
#include "core/geometry/lattice_overlap.hpp"
#include "core/kinematics/motion.hpp"

using namespace flapsim;

namespace {

constexpr double kDeg = kRadPerDeg;

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

SectionedWing two_sections(WingSection root, WingSection tip, CamberLine camber = {}) {
  return SectionedWing({root, tip}, std::move(camber), "test wing");
}

}  // namespace

TEST(WingSections, InterpolateLinearlyBetweenSections) {
  const SectionedWing w({{0, 0, 0, 2, 0}, {1, 0.5, 0.1, 1, 4 * kDeg}, {3, 1.5, 0.5, 0.5, -2 * kDeg}}, {}, "test");
  EXPECT_EQ(w.span(), 3);
  const WingSection mid = w.at(2);
  EXPECT_DOUBLE_EQ(mid.x_le, 1.0);
  EXPECT_DOUBLE_EQ(mid.z_le, 0.3);
  EXPECT_DOUBLE_EQ(mid.chord, 0.75);
  EXPECT_NEAR(mid.twist, 1 * kDeg, 1e-15);
  EXPECT_DOUBLE_EQ(w.at(1).chord, 1.0);
  // The planform's area is the integral of the chord: 1.5 + 1.5.
  EXPECT_NEAR(w.planform().area(), 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(w.planform().leading_edge_x(2), 1.0);
}

TEST(WingSections, DihedralTiltsTheLatticeAndItsNormals) {
  // A rectangular wing of chord 1 with 10 deg of dihedral: every panel lies in the plane z = y tan(10 deg),
  // its normal (0, -sin, cos), its area its chordwise size times its spanwise size along the slope, and
  // its control point at three quarters of its chord, mid-span, on the plane.
  const double g = 10 * kDeg, span = 2;
  const SectionedWing w = two_sections({0, 0, 0, 1, 0}, {span, 0, span * std::tan(g), 1, 0});
  const Lattice l = make_lattice(w, {4, 8, Spacing::Uniform, Spacing::Cosine});
  double area = 0;
  for (int i = 0; i < l.n_chord; ++i)
    for (int j = 0; j < l.n_span; ++j) {
      const int q = l.panel(i, j);
      EXPECT_LT((l.normals[q] - Vec3(0, -std::sin(g), std::cos(g))).norm(), 1e-12);
      const double dy = l.corners[l.node(i, j + 1)].y() - l.corners[l.node(i, j)].y();
      EXPECT_NEAR(l.areas[q], 0.25 * dy / std::cos(g), 1e-12);
      const Vec3& cp = l.control_points[q];
      EXPECT_NEAR(cp.x(), 0.25 * (i + 0.75), 1e-12);
      EXPECT_NEAR(cp.y(), l.corners[l.node(i, j)].y() + 0.5 * dy, 1e-12);
      EXPECT_NEAR(cp.z(), cp.y() * std::tan(g), 1e-12);
      area += l.areas[q];
    }
  EXPECT_NEAR(area, span / std::cos(g), 1e-12);
}

TEST(WingSections, TwistTurnsEachSectionNoseUpAboutItsLeadingEdge) {
  // Twist 6 deg at the root, -2 deg at the tip (washout), swept and tapered: the leading edge stays on the
  // leading-edge line, the trailing edge of the section at y goes down by c(y) sin t(y), and the normals
  // lean aft by t (nose up: the freestream then meets the wing from below).
  const SectionedWing w = two_sections({0, 0, 0, 1.0, 6 * kDeg}, {2, 0.5, 0, 0.5, -2 * kDeg});
  const Lattice l = make_lattice(w, {4, 8});
  for (int j = 0; j <= l.n_span; ++j) {
    const double y = l.corners[l.node(0, j)].y(), t = (6 - 4 * y) * kDeg, c = 1 - 0.25 * y;
    EXPECT_LT((l.corners[l.node(0, j)] - Vec3(0.25 * y, y, 0)).norm(), 1e-12);
    EXPECT_LT((l.corners[l.node(4, j)] - Vec3(0.25 * y + c * std::cos(t), y, -c * std::sin(t))).norm(), 1e-12) << j;
  }
  const double t_root_panel = std::atan2(l.normals[l.panel(0, 0)].x(), l.normals[l.panel(0, 0)].z());
  EXPECT_NEAR(t_root_panel, 5.5 * kDeg, 0.1 * kDeg);  // the root panel spans y = 0 to 0.25: t = 6 to 5 deg
  EXPECT_LT(l.normals[l.panel(0, 7)].x(), 0);          // the tip is twisted nose down
}

TEST(WingSections, InnerSectionsFallOnPanelEdges) {
  // A cranked wing (break at y = 1 of 3): the station nearest the break moves onto it, so no panel
  // straddles the kink of its leading edge.
  const SectionedWing w({{0, 0, 0, 2, 0}, {1, 0.2, 0, 1.5, 0}, {3, 1.5, 0, 0.5, 0}}, {}, "cranked");
  const Lattice l = make_lattice(w, {2, 10, Spacing::Uniform, Spacing::Cosine});
  int on_break = 0;
  for (int j = 0; j <= l.n_span; ++j) on_break += l.corners[l.node(0, j)].y() == 1.0;
  EXPECT_EQ(on_break, 1);
  for (int j = 0; j < l.n_span; ++j) EXPECT_LT(l.corners[l.node(0, j)].y(), l.corners[l.node(0, j + 1)].y());
  // Every leading-edge node on the two straight leading-edge lines.
  for (int j = 0; j <= l.n_span; ++j) {
    const Vec3& c = l.corners[l.node(0, j)];
    EXPECT_NEAR(c.x(), c.y() <= 1 ? 0.2 * c.y() : 0.2 + 0.65 * (c.y() - 1), 1e-12);
  }
}

TEST(CamberLine, NacaMeanLineAndTable) {
  // NACA 2412: m = 0.02 at p = 0.4, slope 2 m / p = 0.1 at the leading edge, -2 m / (1 - p) = -1/15 at the
  // trailing edge (NACA Report 460's mean line).
  const CamberLine c = CamberLine::naca("NACA2412", "test");
  EXPECT_FALSE(c.flat());
  EXPECT_NEAR(c.z(0.4), 0.02, 1e-15);
  EXPECT_NEAR(c.z(0), 0, 1e-15);
  EXPECT_NEAR(c.z(1), 0, 1e-15);
  EXPECT_NEAR(c.slope(0), 0.1, 1e-15);
  EXPECT_NEAR(c.slope(1), -1.0 / 15, 1e-15);
  EXPECT_TRUE(CamberLine::naca("naca0012", "test").flat());
  // A table follows its points linearly; a fine table of the NACA line has its zero-lift angle.
  std::vector<Vec2> points;
  for (int k = 0; k <= 200; ++k) points.push_back({k / 200.0, c.z(k / 200.0)});
  const CamberLine t = CamberLine::table(points, "test");
  EXPECT_NEAR(t.z(0.4025), 0.5 * (c.z(0.4) + c.z(0.405)), 1e-15);
  EXPECT_NEAR(thin_airfoil_zero_lift_angle(t), thin_airfoil_zero_lift_angle(c), 0.005 * kDeg);
  EXPECT_EQ(thin_airfoil_zero_lift_angle(CamberLine()), 0.0);
}

TEST(CamberLine, TheLatticeFollowsTheMeanLine) {
  // Nodes at z = c z/c(x/c) along each chord, for a planform and for sections (here twisted: the mean line
  // turns with the chord).
  const CamberLine c = CamberLine::naca("naca4412", "test");
  const Lattice flat_planform = make_lattice(Planform::rectangle(2, 0.5), {8, 4, Spacing::Cosine, Spacing::Uniform}, c);
  const auto f = spacing_fractions(8, Spacing::Cosine, false);
  for (int i = 0; i <= 8; ++i) EXPECT_NEAR(flat_planform.corners[flat_planform.node(i, 2)].z(), 0.5 * c.z(f[i]), 1e-15);
  const double t = 3 * kDeg;
  const Lattice twisted =
      make_lattice(two_sections({0, 0, 0, 0.5, t}, {2, 0, 0, 0.5, t}, c), {8, 4, Spacing::Cosine, Spacing::Uniform});
  for (int i = 0; i <= 8; ++i) {
    const Vec3 expected(0.5 * (f[i] * std::cos(t) + c.z(f[i]) * std::sin(t)), 1.0,
                        0.5 * (-f[i] * std::sin(t) + c.z(f[i]) * std::cos(t)));
    EXPECT_LT((twisted.corners[twisted.node(i, 2)] - expected).norm(), 1e-15);
  }
  // Camber makes the panels' normals lean forward ahead of the maximum and aft behind it.
  EXPECT_LT(flat_planform.normals[flat_planform.panel(0, 0)].x(), 0);
  EXPECT_GT(flat_planform.normals[flat_planform.panel(7, 0)].x(), 0);
}

TEST(WingGeometryErrors, BadSectionsAndCambersNameWhatIsWrong) {
  const auto sections = [](std::vector<WingSection> s) {
    return message_of([&] { SectionedWing(s, {}, "case.toml: [wing] sections"); });
  };
  std::string m = sections({{0, 0, 0, 1, 0}, {1, 0, 0, 1, 0}, {1, 0, 0, 1, 0}});
  EXPECT_TRUE(contains(m, "case.toml: [wing] sections") && contains(m, "section 3") && contains(m, "increases strictly")) << m;
  m = sections({{0, 0, 0, 1, 0}, {2, 0, 0, 1, 0}, {1, 0, 0, 1, 0}});
  EXPECT_TRUE(contains(m, "section 3") && contains(m, "not above")) << m;
  m = sections({{0, 0, 0, 1, 0}, {1, 0, 0, 0, 0}});
  EXPECT_TRUE(contains(m, "section 2") && contains(m, "positive chord")) << m;
  m = sections({{0, 0, 0, -1, 0}, {1, 0, 0, 1, 0}});
  EXPECT_TRUE(contains(m, "section 1") && contains(m, "positive chord")) << m;
  m = sections({{0.5, 0, 0, 1, 0}, {1, 0, 0, 1, 0}});
  EXPECT_TRUE(contains(m, "section 1") && contains(m, "y = 0")) << m;
  m = sections({{0, 0, 0, 1, 0}, {1, NAN, 0, 1, 0}});
  EXPECT_TRUE(contains(m, "section 2") && contains(m, "finite")) << m;
  EXPECT_TRUE(contains(sections({{0, 0, 0, 1, 0}}), "at least 2 sections"));

  const auto table = [](std::vector<Vec2> p) { return message_of([&] { CamberLine::table(p, "case.toml: [wing] camber"); }); };
  m = table({{0, 0}, {0.5, 0.02}, {0.4, 0.03}, {1, 0}});
  EXPECT_TRUE(contains(m, "case.toml: [wing] camber") && contains(m, "camber point 3") && contains(m, "increase strictly")) << m;
  EXPECT_TRUE(contains(table({{0, 0}, {0.5, 0.02}, {0.9, 0}}), "from x/c = 0 to x/c = 1"));
  EXPECT_TRUE(contains(table({{0, 0}, {0.5, 0.02}, {1, 0.01}}), "z/c = 0 at x/c = 0 and 1"));
  EXPECT_TRUE(contains(table({{0, 0}}), "at least 2 points"));
  m = message_of([] { CamberLine::naca("clark-y", "case.toml: [wing] camber"); });
  EXPECT_TRUE(contains(m, "case.toml: [wing] camber") && contains(m, "unknown camber 'clark-y'") && contains(m, "naca2412")) << m;
  EXPECT_TRUE(contains(message_of([] { CamberLine::naca("naca241", "x"); }), "unknown camber"));
  EXPECT_TRUE(contains(message_of([] { CamberLine::naca("naca2012", "x"); }), "no position"));

  // Too few spanwise panels for the sections' edges.
  const SectionedWing cranked({{0, 0, 0, 1, 0}, {1, 0, 0, 1, 0}, {2, 0, 0, 1, 0}, {3, 0, 0, 1, 0}}, {}, "cranked");
  EXPECT_TRUE(contains(message_of([&] { make_lattice(cranked, {2, 2}); }), "cannot put a panel edge"));
  // The panel-count bound of the planform lattice holds on a sectioned or cambered one (docs/case-format.md,
  // Limits), before anything is allocated.
  EXPECT_EQ(message_of([&] { make_lattice(cranked, {4, kMaxPanelsPerSide + 1}); }),
            "[lattice] spanwise: expected 1 to 1000 panels, got 1001");
  EXPECT_EQ(message_of([&] { make_lattice(cranked, {kMaxPanelsPerSide + 1, 4}); }),
            "[lattice] chordwise: expected 1 to 1000 panels, got 1001");
  EXPECT_EQ(message_of([] { make_lattice(Planform::rectangle(1, 1), {4, 0}, CamberLine::naca("naca2412", "x")); }),
            "[lattice] spanwise: expected 1 to 1000 panels, got 0");
}

namespace {

// The lattice moved by a rotation about x through the origin and a translation.
Lattice moved(Lattice l, double roll, const Vec3& shift) {
  const Mat3 r = Eigen::AngleAxisd(roll, Vec3::UnitX()).toRotationMatrix();
  for (Vec3& c : l.corners) c = r * c + shift;
  update_lattice_geometry(l);
  return l;
}

}  // namespace

TEST(LatticeOverlap, FindsCoincidentStackedAndCrossingWingsNotNeighbours) {
  const Lattice a = make_lattice(Planform::rectangle(2, 1), {4, 8});
  const double tolerance = 0.01;
  EXPECT_TRUE(find_overlap(a, a, tolerance));                                       // the same place
  EXPECT_TRUE(find_overlap(a, moved(a, 0, {0.1, 0.3, 0.005}), tolerance));           // stacked within 0.01
  EXPECT_TRUE(find_overlap(a, moved(a, M_PI / 2, {0.3, 1.1, -0.43}), tolerance));   // one through the other
  const auto crossing = find_overlap(a, moved(a, M_PI / 2, {0.3, 1.0, -0.5}), tolerance);  // along grid lines
  ASSERT_TRUE(crossing);
  EXPECT_NEAR(crossing->point.y(), 1.0, 1e-12);
  EXPECT_NEAR(crossing->point.z(), 0.0, 1e-12);
  EXPECT_TRUE(find_overlap(a, moved(a, M_PI / 2, {0.3, 1.0, 0.0}), tolerance));      // standing on it (a T)
  EXPECT_FALSE(find_overlap(a, moved(a, 0, {0, 0, 0.05}), tolerance));              // stacked 5 tolerances apart
  EXPECT_FALSE(find_overlap(a, moved(a, 0, {2.5, 0, 0}), tolerance));               // tandem
  EXPECT_FALSE(find_overlap(a, moved(a, M_PI, {0, 0, 0}), tolerance));              // the left wing: shares the root
  EXPECT_FALSE(find_overlap(a, moved(a, 0, {1.0, 0, 0}), tolerance));               // touching trailing to leading edge
}

TEST(LatticeOverlap, OverlappingWingsAreBadInputNamingBoth) {
  // Two wings whose roots coincide and whose spans cross at 90 deg of root angle (one flapped up).
  AeroConfig c;
  const Lattice l = make_lattice(Planform::rectangle(1, 0.2), {2, 4});
  c.wings.push_back({"fore", l, std::make_shared<FixedMotion>()});
  c.wings.push_back({"hind", l,
                     std::make_shared<RootAngleMotion>(RootAngleMotion::Angles{constant_signal(0), constant_signal(0),
                                                                               constant_signal(M_PI / 2)},
                                                       Vec3(0.1, 0.5, -0.5))});
  const std::string m = message_of([&] { check_wings_apart(c); });
  EXPECT_TRUE(contains(m, "wing 1 'fore'") && contains(m, "wing 2 'hind'") && contains(m, "overlap")) << m;
  // Apart: the second wing one span further out.
  c.wings[1].motion = std::make_shared<RootAngleMotion>(
      RootAngleMotion::Angles{constant_signal(0), constant_signal(0), constant_signal(0)}, Vec3(0, 3, 0));
  EXPECT_NO_THROW(check_wings_apart(c));
}
