// The overlay's label placement without GL: a scene drawn in image pixels (an orthographic camera whose
// world units are the pixels, as the contact sheet's), its footprint (triangles, segments with their width
// and smoothed edge, markers) and the placer choosing the first free place in order.
#include <gtest/gtest.h>

#include "render/label_placement.hpp"

using namespace flapsim;
using namespace flapsim::render;

namespace {

constexpr int kWidth = 400, kHeight = 300;

scene::Scene pixel_scene() {
  scene::Scene s;
  s.camera.projection = scene::Projection::Orthographic;
  s.camera.target = Vec3(0.5 * kWidth, 0.5 * kHeight, 0);
  s.camera.eye = s.camera.target - Vec3(0, 0, 1);
  s.camera.up = Vec3(0, -1, 0);
  s.camera.visible_extent = Vec2(kWidth, kHeight);
  return s;
}

ViewTransform view_of(const scene::Scene& s) { return view_transform(s.camera, scene_bounds(s), kWidth, kHeight); }

const ImageRect kImage{0, 0, kWidth, kHeight};

}  // namespace

TEST(LabelPlacement, PixelSceneMapsWorldToPixels) {
  const scene::Scene s = pixel_scene();
  const Vec2 p = view_of(s).to_image(Vec3(120, 45, 0));
  EXPECT_NEAR(p.x(), 120, 1e-9);
  EXPECT_NEAR(p.y(), 45, 1e-9);
}

TEST(LabelPlacement, FootprintCoversWhatIsDrawnAndNoMore) {
  scene::Scene s = pixel_scene();
  scene::add_triangle(s, Vec3(100, 100, 0), Vec3(200, 100, 0), Vec3(100, 200, 0), {});
  s.segments.push_back({Vec3(300, 50, 0), Vec3(300, 250, 0), {}, 4.0f});  // 4 px wide at scale 1: x 298 .. 302
  s.points.push_back({Vec3(50, 250, 0), {}, 10.0f});                      // radius 5
  const SceneFootprint f(s, view_of(s), 1.0);
  EXPECT_TRUE(f.covers({110, 110, 120, 120}));    // inside the triangle
  EXPECT_FALSE(f.covers({160, 160, 190, 190}));   // beyond its hypotenuse x + y = 300 (and its 1 px edge)
  EXPECT_TRUE(f.covers({150, 140, 160, 148}));    // across the hypotenuse
  EXPECT_TRUE(f.covers({302.5, 100, 310, 110}));  // in the segment's smoothed edge
  EXPECT_FALSE(f.covers({303.5, 100, 310, 110}));
  EXPECT_TRUE(f.covers({290, 252, 310, 260}));  // past its end: the square cap reaches y = 252 + 1
  EXPECT_FALSE(f.covers({290, 254, 310, 260}));
  EXPECT_TRUE(f.covers({55.5, 240, 60, 245}));
  EXPECT_FALSE(f.covers({57, 240, 60, 245}));
  EXPECT_EQ(f.hits({0, 0, kWidth, kHeight}), 3);
}

// A sphere covers the disc of its silhouette: radius 20 world units = 20 px here, and a pixel of edge.
TEST(LabelPlacement, FootprintCoversASpheresDisc) {
  scene::Scene s = pixel_scene();
  s.spheres.push_back({Vec3(200, 150, 0), 20.0f, {}});
  const SceneFootprint f(s, view_of(s), 1.0);
  EXPECT_TRUE(f.covers({195, 125, 205, 131}));   // above the centre, 19 .. 25 px from it
  EXPECT_FALSE(f.covers({195, 120, 205, 128}));  // 22 px away: clear
  EXPECT_TRUE(f.covers({219, 145, 230, 155}));   // right, 19 px
  // Inside the disc's bounding square, towards its corner: 16 and 15 px from the centre along the axes
  // (21.9 px away) is clear, 12 and 13 px (17.7 px) is not.
  EXPECT_FALSE(f.covers({216, 132, 220, 135}));
  EXPECT_TRUE(f.covers({212, 134, 216, 137}));
  EXPECT_EQ(f.hits({0, 0, kWidth, kHeight}), 1);
}

TEST(LabelPlacement, ASegmentsWidthFollowsTheUiScale) {
  scene::Scene s = pixel_scene();
  s.segments.push_back({Vec3(300, 50, 0), Vec3(300, 250, 0), {}, 4.0f});
  EXPECT_FALSE(SceneFootprint(s, view_of(s), 1.0).covers({304, 100, 310, 110}));
  EXPECT_TRUE(SceneFootprint(s, view_of(s), 2.0).covers({304, 100, 310, 110}));  // 8 px wide and its edge: x 295 .. 305
}

TEST(LabelPlacement, TheSceneAskedPlaceComesFirstThenTheRings) {
  const std::vector<ImageRect> places = places_around(Vec2(100, 100), Vec2(40, 10), Vec2(0, -4), 3);
  ASSERT_EQ(places.size(), 1u + 11 * 8);
  EXPECT_DOUBLE_EQ(places[0].left, 80);  // centred on the anchor, its bottom 4 px above
  EXPECT_DOUBLE_EQ(places[0].bottom, 96);
  EXPECT_DOUBLE_EQ(places[1].bottom, 97);  // then above, 3 px away
  EXPECT_DOUBLE_EQ(places[2].left, 103);   // right
  EXPECT_DOUBLE_EQ(places[3].top, 103);    // below
  EXPECT_DOUBLE_EQ(places[4].right, 97);   // left
  EXPECT_DOUBLE_EQ(places[9].bottom, 94);  // the second ring, 6 px away
  EXPECT_DOUBLE_EQ(places[1 + 6 * 8].bottom, 76);   // the seventh, 8 gaps (24 px) away
  EXPECT_DOUBLE_EQ(places[1 + 10 * 8].bottom, 40);  // the last, 20 gaps (60 px) away
}

TEST(LabelPlacement, ALabelMovesOffTheDrawingAndOffAnotherLabel) {
  scene::Scene s = pixel_scene();
  s.segments.push_back({Vec3(50, 92, 0), Vec3(150, 92, 0), {}, 2.0f});  // through the place asked for
  const SceneFootprint f(s, view_of(s), 1.0);
  const std::vector<ImageRect> around = places_around(Vec2(100, 100), Vec2(40, 10), Vec2(0, -4), 3);
  const std::vector<ImageRect> boxes = place_boxes({around, around}, f, kImage);
  ASSERT_EQ(boxes.size(), 2u);
  // The segment covers y 90 .. 94 (1 px half width and 1 px edge): the asked place and the one above meet it.
  EXPECT_TRUE(f.covers(around[0]));
  EXPECT_TRUE(f.covers(around[1]));
  EXPECT_EQ(boxes[0].left, around[2].left);  // right of the anchor, y 95 .. 105: the first clear place
  EXPECT_EQ(boxes[0].top, around[2].top);
  EXPECT_EQ(boxes[1].left, around[4].left);  // below would meet the first label: left of the anchor
  EXPECT_EQ(boxes[1].top, around[4].top);
  for (const ImageRect& b : boxes) EXPECT_FALSE(f.covers(b));
  EXPECT_FALSE(boxes[0].overlaps(boxes[1]));
}

// An obstacle (a window of the overlay, e.g. a colour bar) over the asked place and the one above sends
// the label right of its anchor; with no free place it still stays off the obstacle.
TEST(LabelPlacement, ALabelStaysOffTheObstacles) {
  const scene::Scene s = pixel_scene();
  const SceneFootprint f(s, view_of(s), 1.0);
  const std::vector<ImageRect> around = places_around(Vec2(100, 100), Vec2(40, 10), Vec2(0, -4), 3);
  const ImageRect window{60, 60, 102, 98};  // on around[0] (80 .. 120 x 86 .. 96) and around[1] (87 .. 97)
  const ImageRect box = place_boxes({around}, f, kImage, {window}).front();
  EXPECT_EQ(box.left, around[2].left);
  EXPECT_EQ(box.top, around[2].top);
  EXPECT_FALSE(box.overlaps(window));

  scene::Scene crowded = pixel_scene();
  scene::add_quad(crowded, Vec3(0, 0, 0), Vec3(kWidth, 0, 0), Vec3(kWidth, kHeight, 0), Vec3(0, kHeight, 0), {});
  const SceneFootprint everywhere(crowded, view_of(crowded), 1.0);
  const ImageRect forced = place_boxes({around}, everywhere, kImage, {window}).front();
  EXPECT_FALSE(forced.overlaps(window));
}

TEST(LabelPlacement, PlacesLeavingTheAreaAreSkipped) {
  const scene::Scene s = pixel_scene();
  const SceneFootprint f(s, view_of(s), 1.0);
  const std::vector<ImageRect> around = places_around(Vec2(100, 2), Vec2(40, 10), Vec2(0, -4), 3);  // at the top
  const ImageRect box = place_boxes({around}, f, kImage).front();
  EXPECT_TRUE(kImage.contains(box));
  EXPECT_GE(box.top, 2.0);
}

TEST(LabelPlacement, NoFreePlaceTakesTheOneMeetingFewest) {
  scene::Scene s = pixel_scene();
  for (int k = 0; k < 40; ++k)
    s.segments.push_back({Vec3(0, 5.0 + 7.5 * k, 0), Vec3(kWidth, 5.0 + 7.5 * k, 0), {}, 1.0f});
  s.segments.push_back({Vec3(0, 100, 0), Vec3(kWidth, 100, 0), {}, 1.0f});
  const SceneFootprint f(s, view_of(s), 1.0);
  const std::vector<ImageRect> around = places_around(Vec2(200, 100), Vec2(40, 10), Vec2(0, -4), 3);
  const ImageRect box = place_boxes({around}, f, kImage).front();
  int fewest = 1 << 30;
  for (const ImageRect& r : around)
    if (kImage.contains(r)) fewest = std::min(fewest, f.hits(r));
  EXPECT_EQ(f.hits(box), fewest);
  EXPECT_THROW(place_boxes({{}}, f, kImage), std::invalid_argument);
}

TEST(LabelPlacement, CornersInsideTheArea) {
  const std::vector<ImageRect> c = corners_of({10, 20, 110, 220}, Vec2(30, 8), 4);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_DOUBLE_EQ(c[0].left, 14);
  EXPECT_DOUBLE_EQ(c[0].top, 24);
  EXPECT_DOUBLE_EQ(c[3].right, 106);
  EXPECT_DOUBLE_EQ(c[3].bottom, 216);
}
