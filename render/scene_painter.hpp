// Draws a scene's triangles, spheres, segments and points into the bound framebuffer: opaque triangles
// and spheres first (writing depth), then translucent triangles, segments and points (testing depth only,
// so what lies on a surface shows over it and later items over earlier ones).
#pragma once

#include <cstddef>
#include <initializer_list>
#include <memory>
#include <vector>

#include "core/scene/scene.hpp"
#include "render/shader_program.hpp"
#include "render/view_transform.hpp"

namespace flapsim::render {

class ScenePainter {
 public:
  ScenePainter();  // needs a current context
  ~ScenePainter();
  ScenePainter(const ScenePainter&) = delete;
  ScenePainter& operator=(const ScenePainter&) = delete;

  // `image_height` turns the viewport's top-left origin into GL's bottom-left; `pixel_scale` multiplies
  // the scene's _px sizes.
  void draw(const scene::Scene& scene, const ViewTransform& view, int image_height, float pixel_scale);

 private:
  void draw_triangles(const scene::Scene& scene, bool translucent);
  void draw_spheres(const scene::Scene& scene, const Eigen::Matrix4f& view_projection, const ViewTransform& view);
  void draw_segments(const scene::Scene& scene);
  void draw_points(const scene::Scene& scene);

  // A vertex array with its one buffer of interleaved float attributes (and, for quads, the shared
  // index buffer `quad_indices`; 0 for none).
  struct Batch {
    unsigned vertex_array = 0, buffer = 0;
  };
  static unsigned make_buffer();
  static Batch make_batch(std::initializer_list<int> attribute_sizes, unsigned quad_indices);
  void upload(const Batch& batch);  // staging_ into the batch's buffer
  void upload_and_draw_triangles(const Batch& batch, int floats_per_vertex);
  void upload_and_draw_quads(const Batch& batch, std::size_t quads);  // staging_ holds 4 vertices a quad

  ShaderProgram mesh_, segments_, points_, spheres_;
  unsigned quad_indices_;  // the triangles of quads 0, 1, ...: 6 indices a quad, (6 indexed_quads_)
  std::size_t indexed_quads_ = 0;
  Batch mesh_batch_, segment_batch_, point_batch_, sphere_batch_;
  std::vector<float> staging_;  // interleaved vertex attributes of the draw being prepared
};

}  // namespace flapsim::render
