// The wing-and-wake scene's draw data, without GL: counts from the lattice and wake sizes, bounds, colours
// of a known circulation, the fixed scales of an animation, camera presets and their errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/common/errors.hpp"
#include "core/aero/structure_positions.hpp"
#include "core/scene/wing_scene.hpp"

using namespace flapsim;
using namespace flapsim::scene;

namespace {

constexpr int kChord = 2, kSpan = 3, kWakeRows = 2;

// A flat right wing on z = 0 (x = 0 .. 0.02, y = 0 .. 0.06) with ring circulation 0.1 (i + 1) (j + 1) and
// a wake of two rows behind it (row 0: +0.2, row 1: -0.2), and its mirror image.
AeroSnapshot two_wing_snapshot() {
  WingSnapshot right;
  right.name = "right";
  right.n_chord = kChord, right.n_span = kSpan, right.wake_rows = kWakeRows;
  for (int i = 0; i <= kChord; ++i)
    for (int j = 0; j <= kSpan; ++j) right.corners.emplace_back(0.01 * i, 0.02 * j, 0.0);
  for (int i = 0; i < kChord; ++i)
    for (int j = 0; j < kSpan; ++j) {
      right.circulation.push_back(0.1 * (i + 1) * (j + 1));
      right.delta_cp.push_back(-1.0 + i + j);
    }
  for (int i = 0; i <= kWakeRows; ++i)
    for (int j = 0; j <= kSpan; ++j) right.wake_nodes.emplace_back(0.025 + 0.01 * i, 0.02 * j, -0.001 * i);
  for (int i = 0; i < kWakeRows; ++i)
    for (int j = 0; j < kSpan; ++j) right.wake_circulation.push_back(i == 0 ? 0.2 : -0.2);
  WingSnapshot left = right;
  left.name = "left";
  left.image = true;
  for (auto* nodes : {&left.corners, &left.wake_nodes})
    for (Vec3& p : *nodes) p.y() = -p.y();
  AeroSnapshot s;
  s.time = 0.0125;
  s.step = 5;
  s.wings = {right, left};
  return s;
}

// Only the wings and wakes: no body, axes or freestream arrow.
WingSceneOptions bare(WingField field) {
  WingSceneOptions o;
  o.field = field;
  o.body = o.axes = o.freestream_arrow = false;
  return o;
}

WingSceneScales scales_for(const AeroSnapshot& s, WingField field) {
  WingSceneScaler scaler(field);
  scaler.add(s);
  return scaler.scales();
}

bool same(const Colour& a, const Colour& b) {
  return std::abs(a.r - b.r) < 1e-6 && std::abs(a.g - b.g) < 1e-6 && std::abs(a.b - b.b) < 1e-6;
}

}  // namespace

TEST(WingScene, CountsFollowTheLatticeAndTheWake) {
  const AeroSnapshot s = two_wing_snapshot();
  const Scene scene = wing_scene(s, bare(WingField::DeltaCp), scales_for(s, WingField::DeltaCp));
  EXPECT_EQ(scene.triangle_count(), std::size_t(2 * kChord * kSpan * 2));
  const int wireframe = kChord * (kSpan + 1) + kSpan * (kChord + 1);
  const int wake = (kWakeRows + 1) * kSpan + kWakeRows * (kSpan + 1);
  EXPECT_EQ(scene.segments.size(), std::size_t(2 * (wireframe + wake)));

  WingSceneOptions surfaces = bare(WingField::DeltaCp);
  surfaces.wireframe = false;
  surfaces.wake_style = WakeStyle::Surfaces;
  const Scene q = wing_scene(s, surfaces, scales_for(s, WingField::DeltaCp));
  EXPECT_EQ(q.triangle_count(), std::size_t(2 * (kChord + kWakeRows) * kSpan * 2));
  EXPECT_TRUE(q.segments.empty());
  for (std::size_t k = 2 * kChord * kSpan * 2 * 3; k < q.triangles.size(); ++k)
    EXPECT_LT(q.triangles[k].colour.a, 1.0f);  // the wake's surfaces are translucent

  WingSceneOptions none = bare(WingField::DeltaCp);
  none.wake = false;
  const Scene n = wing_scene(s, none, scales_for(s, WingField::DeltaCp));
  EXPECT_EQ(n.segments.size(), std::size_t(2 * wireframe));
  EXPECT_EQ(n.triangle_count(), std::size_t(2 * kChord * kSpan * 2));
}

// Each ring of the wake is two triangles of its circulation's colour on the wake's diverging map, with the
// corner normals of the sheet (unit, normal to a flat sheet); the wake's colour bar comes after the wing
// field's, over the scales' range, whichever field the wing shows.
TEST(WingScene, WakeSurfacesAreColouredByTheirRingsWithTheWakesColourBar) {
  const AeroSnapshot s = two_wing_snapshot();
  WingSceneScales scales;
  scales.field = {-0.5, 0.5};
  scales.wake = 0.4;
  WingSceneOptions o = bare(WingField::Circulation);
  o.wake_style = WakeStyle::Surfaces;
  const Scene scene = wing_scene(s, o, scales);
  const ColourMap wake = ColourMap::diverging(0.4);
  const WingSnapshot& right = s.wings[0];
  const std::size_t first = std::size_t(2 * 2 * kChord * kSpan * 3);  // after both wings' surfaces
  for (int i = 0; i < kWakeRows; ++i)
    for (int j = 0; j < kSpan; ++j)
      for (int v = 0; v < 6; ++v) {
        const Vertex& vertex = scene.triangles[first + 6 * (i * kSpan + j) + v];
        EXPECT_TRUE(same(vertex.colour, wake(right.wake_circulation[i * kSpan + j])));
        EXPECT_FLOAT_EQ(vertex.colour.a, 0.45f);
        EXPECT_NEAR(vertex.normal.norm(), 1.0, 1e-12);
      }
  ASSERT_EQ(scene.colour_bars.size(), 2u);
  EXPECT_EQ(scene.colour_bars[0].title, field_title(WingField::Circulation));
  EXPECT_EQ(scene.colour_bars[1].title, "wake circulation Γ (m²/s)");
  EXPECT_DOUBLE_EQ(scene.colour_bars[1].min, -0.4);
  EXPECT_DOUBLE_EQ(scene.colour_bars[1].max, 0.4);
  // Lines: the wake's range is in the legend, and the bar only when the wing is plain.
  o.wake_style = WakeStyle::Lines;
  EXPECT_EQ(wing_scene(s, o, scales).colour_bars.size(), 1u);
}

TEST(WingScene, BodyAxesAndArrowAddToTheWings) {
  const AeroSnapshot s = two_wing_snapshot();
  const WingSceneScales scales = scales_for(s, WingField::None);
  const Scene plain = wing_scene(s, bare(WingField::None), scales);
  const Scene full = wing_scene(s, WingSceneOptions{}, scales);
  EXPECT_GT(full.triangle_count(), plain.triangle_count());  // the body
  EXPECT_EQ(full.segments.size(), plain.segments.size() + 3 * 3 + 3);  // three axes and the arrow, 3 lines each
  ASSERT_EQ(full.labels.size(), 4u);
  EXPECT_EQ(full.labels.back().text, "U = 1 m/s");
  // The body lies between the wings of a pair: centred on y = 0.
  const Bounds b = triangle_bounds(full);
  EXPECT_NEAR(b.centre().y(), 0.0, 1e-12);
}

TEST(WingScene, BoundsAreTheWingsCorners) {
  const AeroSnapshot s = two_wing_snapshot();
  WingSceneOptions o = bare(WingField::Circulation);
  const Bounds b = triangle_bounds(wing_scene(s, o, scales_for(s, WingField::Circulation)));
  EXPECT_DOUBLE_EQ(b.lo.x(), 0.0);
  EXPECT_DOUBLE_EQ(b.hi.x(), 0.02);
  EXPECT_DOUBLE_EQ(b.lo.y(), -0.06);
  EXPECT_DOUBLE_EQ(b.hi.y(), 0.06);
}

// The framing holds the wings of every frame and the middle half of the last wake's nodes per axis, so
// one node flung far away by the roll-up does not shrink the wing in the view.
TEST(WingScene, FramingHoldsEveryFramesWingsAndTheBulkOfTheWake) {
  AeroSnapshot first = two_wing_snapshot(), last = two_wing_snapshot();
  for (WingSnapshot& w : first.wings)
    for (Vec3& p : w.corners) p.z() += 0.01;  // the wings were up
  last.wings[0].wake_nodes.back().x() = 50.0;
  WingSceneScaler scaler(WingField::DeltaCp);
  scaler.add(first);
  scaler.add(last);
  const Bounds f = scaler.scales().framing.bounds();
  EXPECT_DOUBLE_EQ(f.hi.z(), 0.01);  // the first frame's wings
  EXPECT_DOUBLE_EQ(f.lo.z(), -0.002);  // 24 wake nodes, 8 at each z: the first quartile (rank 6) is the lowest
  EXPECT_DOUBLE_EQ(f.lo.x(), 0.0);
  EXPECT_DOUBLE_EQ(f.hi.x(), 0.045);  // the last wake row, not the node at x = 50
  EXPECT_DOUBLE_EQ(f.lo.y(), -0.06);
  EXPECT_DOUBLE_EQ(f.hi.y(), 0.06);
}

TEST(WingScene, PanelsAndWakeLinesAreColouredByTheirCirculation) {
  const AeroSnapshot s = two_wing_snapshot();
  WingSceneScales scales;
  scales.field = {-0.5, 0.5};
  scales.wake = 0.4;
  const Scene scene = wing_scene(s, bare(WingField::Circulation), scales);
  const ColourMap field = ColourMap::diverging(0.5), wake = ColourMap::diverging(0.4);
  // Panel (i, j) of the right wing: triangles 2 (i n_span + j) and the next, 3 vertices each.
  for (int i = 0; i < kChord; ++i)
    for (int j = 0; j < kSpan; ++j)
      for (int v = 0; v < 6; ++v)
        EXPECT_TRUE(same(scene.triangles[6 * (i * kSpan + j) + v].colour, field(0.1 * (i + 1) * (j + 1))));
  EXPECT_TRUE(same(field(0.6), field(0.5)));  // panel (1, 2) = 0.6 is clamped to the range's top
  // The right wing's wake lines follow its wireframe: first the spanwise edges row by row.
  const std::size_t wake_start = std::size_t(2 * (kChord * (kSpan + 1) + kSpan * (kChord + 1)));
  EXPECT_TRUE(same(scene.segments[wake_start].colour, wake(0.2)));                // leading edge of row 0
  EXPECT_TRUE(same(scene.segments[wake_start + kSpan].colour, wake(0.0)));        // between +0.2 and -0.2: white
  EXPECT_TRUE(same(scene.segments[wake_start + 2 * kSpan].colour, wake(-0.2)));   // the oldest edge
  ASSERT_EQ(scene.colour_bars.size(), 1u);
  EXPECT_DOUBLE_EQ(scene.colour_bars[0].min, -0.5);
  EXPECT_EQ(scene.colour_bars[0].title, "circulation Γ (m²/s)");
}

TEST(WingScene, ScalesAreFixedOverAnAnimation) {
  AeroSnapshot first = two_wing_snapshot(), last = two_wing_snapshot();
  for (WingSnapshot& w : last.wings) {
    for (Vec3& p : w.wake_nodes) p.x() += 1.0;  // the wake convected a metre
    for (double& g : w.wake_circulation) g *= 3.0;
  }
  WingSceneScaler scaler(WingField::DeltaCp);
  EXPECT_THROW(scaler.scales(), std::logic_error);
  scaler.add(first);
  scaler.add(last);
  const WingSceneScales s = scaler.scales();
  EXPECT_DOUBLE_EQ(s.field.lo, -1.0);  // Delta Cp = -1 + i + j over 0 <= i < 2, 0 <= j < 3
  EXPECT_DOUBLE_EQ(s.field.hi, 2.0);
  EXPECT_DOUBLE_EQ(s.wake, 0.6);        // the last frame's wake
  EXPECT_DOUBLE_EQ(s.framing.bounds().hi.x(), 1.045);
  // Every frame drawn with these scales has the same camera.
  const Scene a = wing_scene(first, WingSceneOptions{}, s), b = wing_scene(last, WingSceneOptions{}, s);
  EXPECT_EQ(a.camera.eye, b.camera.eye);
}

TEST(WingScene, ARigidWingsDeflectionIsZero) {
  const AeroSnapshot s = two_wing_snapshot();
  const std::vector<double> d = field_values(s.wings[0], WingField::Deflection);
  ASSERT_EQ(d.size(), std::size_t((kChord + 1) * (kSpan + 1)));
  EXPECT_TRUE(std::all_of(d.begin(), d.end(), [](double v) { return v == 0.0; }));
  WingSnapshot bent = s.wings[0];
  bent.deflection.assign(d.size(), 0.002);
  EXPECT_DOUBLE_EQ(field_values(bent, WingField::Deflection)[3], 2.0);  // mm
}

TEST(WingScene, CameraPresetsLookFromWhereTheySay) {
  const AeroSnapshot s = two_wing_snapshot();
  WingSceneScales scales = scales_for(s, WingField::None);
  const Bounds framed = scales.framing.bounds();
  WingSceneOptions o = bare(WingField::None);  // the axes and arrow would widen the framing
  auto looking = [](const Camera& c) { return Vec3((c.target - c.eye).normalized()); };
  o.camera = camera_preset("front", "--camera");
  Camera c = wing_scene(s, o, scales).camera;
  EXPECT_LT(c.eye.x(), framed.lo.x());  // from ahead
  EXPECT_NEAR((looking(c) - Vec3::UnitX()).norm(), 0.0, 1e-12);  // straight aft
  EXPECT_NEAR(c.target.y(), 0.0, 1e-9);  // the pair is symmetric about y = 0

  o.camera = camera_preset("front_underside", "--camera");
  c = wing_scene(s, o, scales).camera;
  EXPECT_LT(c.eye.x(), framed.lo.x());
  EXPECT_LT(c.eye.z(), framed.lo.z());  // from below

  o.camera = camera_preset("top", "--camera");
  c = wing_scene(s, o, scales).camera;
  EXPECT_GT(c.eye.z(), framed.hi.z());
  EXPECT_NEAR((looking(c) + Vec3::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_EQ(c.up, Vec3(-1, 0, 0));  // the head up the image

  const double fit = (c.eye - c.target).norm();
  o.camera.distance = 2.0;
  const Camera far = wing_scene(s, o, scales).camera;
  EXPECT_NEAR((far.eye - far.target).norm(), 2.0 * fit, 1e-12);
}

TEST(WingScene, UnknownPresetsAndFieldsNameTheValidOnes) {
  try {
    camera_preset("below", "--camera");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--camera: unknown camera preset 'below'; valid presets: iso, front_underside, top, side, front");
  }
  EXPECT_THROW(parse_wing_field("pressure", "--field"), InputError);
  EXPECT_EQ(parse_wing_field("deflection", "--field"), WingField::Deflection);
}

TEST(WingScene, PanelGetsTimeAndStepAndLeavesRoomBesideTheView) {
  const AeroSnapshot s = two_wing_snapshot();
  WingSceneOptions o;
  o.panel = Panel{"moth", {{"frequency", "22.2 Hz"}}, {}, {}};
  const Scene scene = wing_scene(s, o, scales_for(s, WingField::DeltaCp));
  ASSERT_TRUE(scene.panel);
  ASSERT_EQ(scene.panel->rows.size(), 2u);
  EXPECT_EQ(scene.panel->rows[1], (std::pair<std::string, std::string>{"time (step)", "0.0125 s (5)"}));
  EXPECT_LT(scene.camera.viewport.right, 1.0);
  EXPECT_DOUBLE_EQ(scene.camera.viewport.bottom, 1.0);
  EXPECT_FALSE(scene.plot_area);
  // A plot goes in a strip under the view: 130 px of 720 at UI scale 2, 260 / 720 of the height.
  o.panel->plot = Plot{"force", {}, std::nullopt};
  const Scene with_plot = wing_scene(s, o, scales_for(s, WingField::DeltaCp));
  ASSERT_TRUE(with_plot.plot_area);
  EXPECT_NEAR(with_plot.camera.viewport.bottom, 1.0 - 260.0 / 720.0, 1e-12);
  EXPECT_DOUBLE_EQ(with_plot.plot_area->top, with_plot.camera.viewport.bottom);
  EXPECT_DOUBLE_EQ(with_plot.plot_area->right, with_plot.camera.viewport.right);
  EXPECT_DOUBLE_EQ(with_plot.plot_area->bottom, 1.0);
  EXPECT_DOUBLE_EQ(wing_scene(s, WingSceneOptions{}, scales_for(s, WingField::DeltaCp)).camera.viewport.right, 1.0);
}

namespace {

// Three nodes at rest on the flat wing and two veins, 0-1 and 1-2.
std::shared_ptr<const WingStructure> three_nodes() {
  auto s = std::make_shared<WingStructure>();
  s->nodes = {Vec3(0.005, 0.0, 0.0), Vec3(0.005, 0.03, 0.0), Vec3(0.015, 0.06, 0.0)};
  s->veins = {{0, 1}, {1, 2}};
  return s;
}

// The two-wing snapshot flapped up 30 deg about x and lifted 1 cm (the image: mirrored), each wing with
// the three-node structure.
AeroSnapshot flapped_with_structure() {
  AeroSnapshot s = two_wing_snapshot();
  const Mat3 R = Eigen::AngleAxisd(30.0 * M_PI / 180.0, Vec3::UnitX()).toRotationMatrix();
  const Mat3 M = Vec3(1, -1, 1).asDiagonal();
  s.wings[0].placement = {R, Vec3(0, 0, 0.01)};
  s.wings[1].placement = {M * R, M * Vec3(0, 0, 0.01)};
  for (WingSnapshot& w : s.wings) w.structure = three_nodes();
  return s;
}

}  // namespace

TEST(WingScene, EveryVeinIsASegmentAndEveryNodeAPoint) {
  const AeroSnapshot s = flapped_with_structure();
  const WingSceneScales scales = scales_for(s, WingField::DeltaCp);
  WingSceneOptions none = bare(WingField::DeltaCp);
  none.veins = none.nodes = false;
  const Scene without = wing_scene(s, none, scales), with = wing_scene(s, bare(WingField::DeltaCp), scales);
  EXPECT_EQ(with.segments.size(), without.segments.size() + 2 * 2);  // two veins on each of two wings
  EXPECT_EQ(with.points.size(), std::size_t(2 * 3));                  // three nodes on each
  EXPECT_TRUE(without.points.empty());
  WingSceneOptions veins_only = bare(WingField::DeltaCp);
  veins_only.nodes = false;
  const Scene v = wing_scene(s, veins_only, scales);
  EXPECT_EQ(v.segments.size(), with.segments.size());
  EXPECT_TRUE(v.points.empty());
  // A snapshot without a structure (no model, or a file from before) draws neither, with the options on.
  const Scene plain = wing_scene(two_wing_snapshot(), bare(WingField::DeltaCp), scales);
  EXPECT_EQ(plain.segments.size(), without.segments.size());
  EXPECT_TRUE(plain.points.empty());
}

// A rigid wing's nodes sit at rest in {a}, carried to {i} by the wing's placement: r_i = o + R r_a.
TEST(WingScene, RigidWingsNodesMoveWithTheRoot) {
  const AeroSnapshot s = flapped_with_structure();
  const Scene scene = wing_scene(s, bare(WingField::DeltaCp), scales_for(s, WingField::DeltaCp));
  const double c = std::cos(30.0 * M_PI / 180.0), sn = std::sin(30.0 * M_PI / 180.0);
  // Node 1 at (0.005, 0.03, 0): rotated about x by 30 deg (tip up), lifted 0.01.
  const Vec3 right(0.005, 0.03 * c, 0.01 + 0.03 * sn);
  EXPECT_LT((scene.points[1].position - right).norm(), 1e-15);
  EXPECT_LT((scene.points[4].position - Vec3(right.x(), -right.y(), right.z())).norm(), 1e-15);  // the image
  // The veins follow both wings' wireframes; the first runs from node 0 (on the root line, only lifted)
  // to node 1.
  const std::size_t first_vein = std::size_t(2 * (kChord * (kSpan + 1) + kSpan * (kChord + 1)));
  EXPECT_LT((scene.segments[first_vein].from - Vec3(0.005, 0, 0.01)).norm(), 1e-15);
  EXPECT_LT((scene.segments[first_vein].to - right).norm(), 1e-15);
}

// A free wing's node displacement, given in {a}, moves the drawn node by exactly that displacement
// turned into {i}: R d, on top of where the rigid wing has it.
TEST(WingScene, FreeWingsNodesMoveByTheirDisplacementAfterTheRootTransform) {
  AeroSnapshot rigid = flapped_with_structure(), bent = flapped_with_structure();
  const Vec3 d(0.0005, -0.001, 0.004);
  for (WingSnapshot& w : bent.wings) w.node_displacement = {Vec3::Zero(), Vec3::Zero(), d};
  const WingSceneScales scales = scales_for(rigid, WingField::DeltaCp);
  const Scene a = wing_scene(rigid, bare(WingField::DeltaCp), scales), b = wing_scene(bent, bare(WingField::DeltaCp), scales);
  ASSERT_EQ(b.points.size(), 6u);
  const Mat3& R = rigid.wings[0].placement.T_ia;
  EXPECT_LT((b.points[2].position - a.points[2].position - R * d).norm(), 1e-15);
  EXPECT_EQ(b.points[0].position, a.points[0].position);  // a node without displacement stays
  // The image moves by the mirrored displacement: its placement has the reflection.
  EXPECT_LT((b.points[5].position - a.points[5].position - Vec3(1, -1, 1).asDiagonal() * (R * d)).norm(), 1e-15);
  EXPECT_EQ(structure_positions(bent.wings[0])[2], b.points[2].position);

  bent.wings[0].node_displacement.pop_back();
  EXPECT_THROW(structure_positions(bent.wings[0]), std::invalid_argument);
  EXPECT_TRUE(structure_positions(two_wing_snapshot().wings[0]).empty());
}

TEST(WingScene, LegendNamesVeinsAndNodesWhenDrawn) {
  const auto names = [](const Scene& scene) {
    std::vector<std::string> n;
    for (const LegendEntry& e : scene.panel->legend) n.push_back(e.text);
    return n;
  };
  WingSceneOptions o;
  o.panel = Panel{"moth", {}, {}, {}};
  const AeroSnapshot s = flapped_with_structure();
  const std::vector<std::string> with = names(wing_scene(s, o, scales_for(s, WingField::DeltaCp)));
  EXPECT_NE(std::find(with.begin(), with.end(), "veins"), with.end());
  EXPECT_NE(std::find(with.begin(), with.end(), "structural nodes"), with.end());
  const std::vector<std::string> without = names(wing_scene(two_wing_snapshot(), o, scales_for(s, WingField::DeltaCp)));
  EXPECT_EQ(std::find(without.begin(), without.end(), "veins"), without.end());
  EXPECT_EQ(without.size() + 2, with.size());
}

// Particles of core vorticity 1, 2, ..., 100 (alpha along z, sigma 1 mm) behind the pair.
AeroSnapshot with_particles() {
  AeroSnapshot s = two_wing_snapshot();
  const double sigma = 1e-3, z0 = 1 / (std::pow(2 * M_PI, 1.5) * sigma * sigma * sigma);
  for (int p = 1; p <= 100; ++p) s.particles.add(Vec3(0.05 + 1e-3 * p, 0.03, 0.0), Vec3(0, 0, p / z0), sigma);
  return s;
}

TEST(WingScene, ParticlesAndTheirImagesAreSpheresColouredByCoreVorticity) {
  const AeroSnapshot s = with_particles();
  const WingSceneScales scales = scales_for(s, WingField::None);
  EXPECT_NEAR(scales.particle_vorticity, 98.0, 1e-9);  // the 98th percentile (nearest rank) of 1 .. 100
  const Scene scene = wing_scene(s, bare(WingField::None), scales);
  ASSERT_EQ(scene.spheres.size(), 200u);  // the particles, then their mirror images
  const ColourMap map = ColourMap::bright(0, 98.0);
  for (int p : {0, 49, 99}) {
    const Sphere& real = scene.spheres[p];
    const Sphere& image = scene.spheres[100 + p];
    EXPECT_FLOAT_EQ(real.radius, 0.35e-3f);  // 0.35 of the core
    EXPECT_TRUE(same(real.colour, map(p + 1.0))) << p;
    EXPECT_TRUE(same(image.colour, real.colour)) << p;
    EXPECT_EQ(image.centre, Vec3(real.centre.x(), -real.centre.y(), real.centre.z()));
  }
  ASSERT_EQ(scene.colour_bars.size(), 1u);  // the wing is plain: the bar explains the particles
  EXPECT_EQ(scene.colour_bars[0].title, "particle vorticity |ω| (1/s)");
  EXPECT_NEAR(scene.colour_bars[0].max, 98.0, 1e-9);
  // A field on the wing keeps the bar; no particles without the option.
  EXPECT_EQ(wing_scene(s, bare(WingField::DeltaCp), scales).colour_bars.at(0).title, field_title(WingField::DeltaCp));
  WingSceneOptions off = bare(WingField::None);
  off.particles = false;
  EXPECT_TRUE(wing_scene(s, off, scales).spheres.empty());
  // The spheres are in the scene's bounds, and the framing takes in the particles' bulk.
  EXPECT_GE(scene_bounds(scene).hi.x(), 0.15);
  EXPECT_TRUE(std::any_of(scales.framing.points.begin(), scales.framing.points.end(),
                          [](const Vec3& p) { return p.x() > 0.1; }));
}

TEST(WingScene, TheBrightMapLeavesOutViridisDarkestQuarter) {
  const ColourMap bright = ColourMap::bright(0, 1), viridis = ColourMap::sequential(0, 1);
  EXPECT_TRUE(same(bright(0), viridis(0.25)));
  EXPECT_TRUE(same(bright(1), viridis(1)));
  EXPECT_TRUE(same(bright(0.5), viridis(0.625)));
}
