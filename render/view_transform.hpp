// From a scene's camera to the matrices and the pixel rectangle it is drawn with: pure arithmetic, so
// tests check it without GL. Conventions of gluLookAt, glOrtho and gluPerspective.
#pragma once

#include <Eigen/Dense>

#include "core/scene/scene.hpp"

namespace flapsim::render {

// A rectangle of image pixels, origin at the image's top-left corner.
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
};

struct ViewTransform {
  Eigen::Matrix4d view_projection = Eigen::Matrix4d::Identity();  // world -> clip
  PixelRect viewport;
  Vec3 towards_camera{0, 0, 1};  // unit, world: the head-light direction
  Vec3 right{1, 0, 0}, up{0, 1, 0};  // unit, world: the image's x and (upwards) y axes

  // Image pixel coordinates (x right, y down from the top-left corner) of a world point; the point must be
  // in front of the camera.
  Vec2 to_image(const Vec3& world) const;
};

// The depth range is fitted to `content` (the scene's bounds) so nothing in it is clipped by the near or
// far plane. An orthographic camera's visible extent is widened to the viewport's aspect ratio.
ViewTransform view_transform(const scene::Camera& camera, const scene::Bounds& content, int image_width,
                             int image_height);

}  // namespace flapsim::render
