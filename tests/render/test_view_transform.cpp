// Camera arithmetic without GL: where world points land in the image.
#include <gtest/gtest.h>

#include <cmath>

#include "render/offscreen_renderer.hpp"
#include "render/view_transform.hpp"

using namespace flapsim;
using render::view_transform;

namespace {

scene::Camera top_view() {
  scene::Camera c;
  c.projection = scene::Projection::Orthographic;
  c.eye = {0, 0, 1};
  c.target = {0, 0, 0};
  c.up = {-1, 0, 0};  // x down the image
  c.visible_extent = {2.0, 1.0};
  return c;
}

scene::Bounds unit_box() {
  scene::Bounds b;
  b.add(Vec3(-1, -1, -0.1));
  b.add(Vec3(1, 1, 0.1));
  return b;
}

void expect_pixel(const Vec2& p, double x, double y) {
  EXPECT_NEAR(p.x(), x, 1e-9);
  EXPECT_NEAR(p.y(), y, 1e-9);
}

}  // namespace

TEST(ViewTransform, OrthographicTopViewPutsYRightAndXDown) {
  // 200 x 100 image, extent 2 x 1 world units: 100 pixels per unit, target at the centre.
  const auto t = view_transform(top_view(), unit_box(), 200, 100);
  expect_pixel(t.to_image({0, 0, 0}), 100, 50);
  expect_pixel(t.to_image({0, 0.5, 0}), 150, 50);   // +y to the right
  expect_pixel(t.to_image({0.25, 0, 0}), 100, 75);  // +x (aft) down
  EXPECT_TRUE(t.towards_camera.isApprox(Vec3(0, 0, 1)));
  EXPECT_TRUE(t.right.isApprox(Vec3(0, 1, 0)));  // the image's x axis, +y
  EXPECT_TRUE(t.up.isApprox(Vec3(-1, 0, 0)));    // up the image, -x
}

TEST(ViewTransform, OrthographicExtentWidensToTheViewportsAspect) {
  scene::Camera c = top_view();
  c.visible_extent = {1.0, 1.0};  // square extent in a 2:1 viewport: the width widens to 2
  const auto t = view_transform(c, unit_box(), 200, 100);
  expect_pixel(t.to_image({0, 1.0, 0}), 200, 50);
  expect_pixel(t.to_image({-0.5, 0, 0}), 100, 0);
}

TEST(ViewTransform, ViewportIsAFractionOfTheImage) {
  scene::Camera c = top_view();
  c.viewport = {0.0, 0.0, 0.5, 1.0};  // the left half of 400 x 100: 200 x 100
  const auto t = view_transform(c, unit_box(), 400, 100);
  EXPECT_EQ(t.viewport.width, 200);
  EXPECT_EQ(t.viewport.height, 100);
  expect_pixel(t.to_image({0, 0, 0}), 100, 50);
}

TEST(ViewTransform, DepthRangeKeepsTheContentBetweenTheClipPlanes) {
  for (const auto projection : {scene::Projection::Orthographic, scene::Projection::Perspective}) {
    scene::Camera c = top_view();
    c.projection = projection;
    c.eye = {0.3, -2.0, 1.5};
    c.up = {0, 0, 1};
    const scene::Bounds box = unit_box();
    const auto t = view_transform(c, box, 320, 240);
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector4d p((k & 1) ? 1.0 : -1.0, (k & 2) ? 1.0 : -1.0, (k & 4) ? 0.1 : -0.1, 1.0);
      const Eigen::Vector4d clip = t.view_projection * p;
      EXPECT_GT(clip.w(), 0.0);
      EXPECT_LT(std::abs(clip.z() / clip.w()), 1.0);
    }
  }
}

TEST(ViewTransform, PerspectiveCentresTheTargetAndShrinksWithDistance) {
  scene::Camera c;
  c.eye = {0, 0, 4};
  c.target = {0, 0, 0};
  c.up = {0, 1, 0};
  c.fov_y = 2 * std::atan(0.5);  // tan(fov/2) = 1/2: at distance 4 the half height is 2
  const auto t = view_transform(c, unit_box(), 100, 100);
  expect_pixel(t.to_image({0, 0, 0}), 50, 50);
  expect_pixel(t.to_image({0, 1, 0}), 50, 25);  // y up the image: 1 of 2 half-heights above the centre
}

TEST(UiScale, FollowsTheImageFrom640x360Up) {
  EXPECT_FLOAT_EQ(render::ui_scale_for(320, 240), 1.0f);  // never below 1
  EXPECT_FLOAT_EQ(render::ui_scale_for(640, 360), 1.0f);
  EXPECT_FLOAT_EQ(render::ui_scale_for(960, 540), 1.5f);
  EXPECT_FLOAT_EQ(render::ui_scale_for(1280, 720), 2.0f);
  EXPECT_FLOAT_EQ(render::ui_scale_for(1280, 540), 1.5f);  // the smaller ratio wins
  EXPECT_FLOAT_EQ(render::ui_scale_for(3840, 2160), 6.0f);
}
