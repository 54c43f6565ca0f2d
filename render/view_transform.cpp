#include "render/view_transform.hpp"

#include <algorithm>
#include <cmath>

namespace flapsim::render {

Vec2 ViewTransform::to_image(const Vec3& world) const {
  const Eigen::Vector4d clip = view_projection * Eigen::Vector4d(world.x(), world.y(), world.z(), 1.0);
  const double ndc_x = clip.x() / clip.w(), ndc_y = clip.y() / clip.w();
  return {viewport.x + 0.5 * (ndc_x + 1.0) * viewport.width, viewport.y + 0.5 * (1.0 - ndc_y) * viewport.height};
}

ViewTransform view_transform(const scene::Camera& camera, const scene::Bounds& content, int image_width,
                             int image_height) {
  ViewTransform t;
  const auto& v = camera.viewport;
  t.viewport.x = static_cast<int>(std::lround(v.left * image_width));
  t.viewport.y = static_cast<int>(std::lround(v.top * image_height));
  t.viewport.width = std::max(1, static_cast<int>(std::lround(v.right * image_width)) - t.viewport.x);
  t.viewport.height = std::max(1, static_cast<int>(std::lround(v.bottom * image_height)) - t.viewport.y);
  const double aspect = static_cast<double>(t.viewport.width) / t.viewport.height;

  // gluLookAt: camera axes s (right), u (up), f (forward).
  const Vec3 f = (camera.target - camera.eye).normalized();
  const Vec3 s = f.cross(camera.up).normalized();
  const Vec3 u = s.cross(f);
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = s.transpose();
  view.block<1, 3>(1, 0) = u.transpose();
  view.block<1, 3>(2, 0) = -f.transpose();
  view(0, 3) = -s.dot(camera.eye);
  view(1, 3) = -u.dot(camera.eye);
  view(2, 3) = f.dot(camera.eye);
  t.towards_camera = -f;
  t.right = s;
  t.up = u;

  // Depth of the content's corners along f.
  double near = 0.1, far = 100.0;
  if (!content.empty()) {
    double lo = INFINITY, hi = -INFINITY;
    for (int k = 0; k < 8; ++k) {
      const Vec3 corner((k & 1) ? content.hi.x() : content.lo.x(), (k & 2) ? content.hi.y() : content.lo.y(),
                        (k & 4) ? content.hi.z() : content.lo.z());
      const double depth = f.dot(corner - camera.eye);
      lo = std::min(lo, depth);
      hi = std::max(hi, depth);
    }
    const double pad = 0.05 * std::max(hi - lo, 1e-3 * content.size().norm()) + 1e-9;
    near = lo - pad;
    far = hi + pad;
  }

  Eigen::Matrix4d projection = Eigen::Matrix4d::Zero();
  if (camera.projection == scene::Projection::Orthographic) {
    double width = camera.visible_extent.x(), height = camera.visible_extent.y();
    if (width / height < aspect)
      width = height * aspect;
    else
      height = width / aspect;
    projection(0, 0) = 2.0 / width;
    projection(1, 1) = 2.0 / height;
    projection(2, 2) = -2.0 / (far - near);
    projection(2, 3) = -(far + near) / (far - near);
    projection(3, 3) = 1.0;
  } else {
    far = std::max(far, 1e-6);
    near = std::max(near, 1e-3 * far);
    const double g = 1.0 / std::tan(0.5 * camera.fov_y);
    projection(0, 0) = g / aspect;
    projection(1, 1) = g;
    projection(2, 2) = (far + near) / (near - far);
    projection(2, 3) = 2.0 * far * near / (near - far);
    projection(3, 2) = -1.0;
  }
  t.view_projection = projection * view;
  return t;
}

}  // namespace flapsim::render
