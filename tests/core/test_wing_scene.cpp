// The wing-and-wake scene's draw data, without GL: counts from the lattice and wake sizes, bounds, colours
// of a known circulation, the fixed scales of an animation, camera presets and their errors.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/common/errors.hpp"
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

  WingSceneOptions quads = bare(WingField::DeltaCp);
  quads.wake_lines = quads.wireframe = false;
  quads.wake_quads = true;
  const Scene q = wing_scene(s, quads, scales_for(s, WingField::DeltaCp));
  EXPECT_EQ(q.triangle_count(), std::size_t(2 * (kChord + kWakeRows) * kSpan * 2));
  EXPECT_TRUE(q.segments.empty());
  for (std::size_t k = 2 * kChord * kSpan * 2 * 3; k < q.triangles.size(); ++k)
    EXPECT_LT(q.triangles[k].colour.a, 1.0f);  // the wake quads are translucent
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
  const Bounds all = wing_and_wake_bounds(s);
  EXPECT_DOUBLE_EQ(all.hi.x(), 0.045);
  EXPECT_DOUBLE_EQ(all.lo.z(), -0.002);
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
  ASSERT_TRUE(scene.colour_bar);
  EXPECT_DOUBLE_EQ(scene.colour_bar->min, -0.5);
  EXPECT_EQ(scene.colour_bar->title, "circulation (m^2/s)");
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
  EXPECT_DOUBLE_EQ(s.framing.hi.x(), 1.045);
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
  WingSceneOptions o;
  o.camera = camera_preset("front", "--camera");
  Camera c = wing_scene(s, o, scales).camera;
  EXPECT_LT(c.eye.x(), scales.framing.lo.x());  // from ahead
  EXPECT_NEAR(c.eye.y(), scales.framing.centre().y(), 1e-12);
  EXPECT_NEAR(c.eye.z(), scales.framing.centre().z(), 1e-12);

  o.camera = camera_preset("front_underside", "--camera");
  c = wing_scene(s, o, scales).camera;
  EXPECT_LT(c.eye.x(), scales.framing.lo.x());
  EXPECT_LT(c.eye.z(), scales.framing.lo.z());  // from below

  o.camera = camera_preset("top", "--camera");
  c = wing_scene(s, o, scales).camera;
  EXPECT_GT(c.eye.z(), scales.framing.hi.z());
  EXPECT_EQ(c.up, Vec3(-1, 0, 0));  // the head up the image

  const double fit = (c.eye - c.target).norm();
  o.camera.distance = 2.0;
  EXPECT_NEAR((wing_scene(s, o, scales).camera.eye - c.target).norm(), 2.0 * fit, 1e-12);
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
  ASSERT_EQ(scene.panel->rows.size(), 3u);
  EXPECT_EQ(scene.panel->rows[1], (std::pair<std::string, std::string>{"time", "0.0125 s"}));
  EXPECT_EQ(scene.panel->rows[2], (std::pair<std::string, std::string>{"step", "5"}));
  EXPECT_LT(scene.camera.viewport.right, 1.0);
  EXPECT_DOUBLE_EQ(wing_scene(s, WingSceneOptions{}, scales_for(s, WingField::DeltaCp)).camera.viewport.right, 1.0);
}
