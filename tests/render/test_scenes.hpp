// Hand-made scenes for the render tests.
#pragma once

#include "core/scene/scene.hpp"

namespace flapsim::test_support {

// Every kind of draw data: a lit, translucent and tilted surface under a perspective camera, segments of
// three widths, the three markers, labels, a colour bar and the time.
inline scene::Scene primitives_scene() {
  scene::Scene s;
  const scene::Colour red{0.85f, 0.2f, 0.15f, 1}, blue{0.1f, 0.35f, 0.8f, 1}, green{0.1f, 0.6f, 0.3f, 0.6f};
  for (int i = 0; i < 8; ++i)  // a sheet of 8 x 2 quads curved as z = 0.3 x^2: the shading follows the normal
    for (int j = 0; j < 2; ++j) {
      const double x0 = -1 + 0.25 * i, x1 = x0 + 0.25;
      auto z = [](double x) { return 0.3 * x * x; };
      const Vec3 a(x0, j - 1.0, z(x0)), b(x1, j - 1.0, z(x1)), c(x1, j, z(x1)), d(x0, j, z(x0));
      scene::add_quad(s, a, b, c, d, j == 0 ? red : blue);
    }
  scene::add_quad(s, {-0.5, -0.5, 0.5}, {0.5, -0.5, 0.5}, {0.5, 0.5, 0.5}, {-0.5, 0.5, 0.5}, green);
  for (int k = 0; k < 3; ++k)
    s.segments.push_back({{-1, 1.2 + 0.2 * k, 0}, {1, 1.2 + 0.2 * k, 0.2}, {0.1f, 0.1f, 0.1f, 1}, 1.0f + 2.0f * k});
  const scene::Marker markers[] = {scene::Marker::Disc, scene::Marker::Square, scene::Marker::Diamond};
  for (int k = 0; k < 3; ++k) s.points.push_back({{-0.6 + 0.6 * k, -1.3, 0}, {0.9f, 0.6f, 0.0f, 1}, 10, markers[k]});
  s.labels.push_back({{0, 1.8, 0.1}, "segments 1, 3, 5 px", {0, 0, 0, 1}, {0, 0}});
  s.labels.push_back({{0, -1.3, 0}, "disc, square, diamond", {0, 0, 0, 1}, {0, -14}});
  s.camera.projection = scene::Projection::Perspective;
  s.camera.eye = {0.6, -3.2, 3.0};
  s.camera.target = {0, 0.1, 0};
  s.camera.up = {0, 0, 1};
  s.camera.fov_y = 0.6;
  s.camera.viewport = {0.0, 0.0, 0.75, 1.0};
  s.colour_bars = {scene::ColourBar{"pressure (Pa)", -2.5, 4.0, {blue, {1, 1, 1, 1}, red}}};
  s.time = 0.0125;
  return s;
}

}  // namespace flapsim::test_support
