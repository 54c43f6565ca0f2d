#include "render/scene_painter.hpp"

#include <cstdint>
#include <initializer_list>
#include <vector>

#include "render/gl_api.hpp"
#include "render/scene_shaders.hpp"

namespace flapsim::render {

using namespace flapsim::gl;

namespace {

constexpr float kSegmentDepthBias = 1e-3f;  // NDC: segments over the surfaces they lie on
constexpr float kPointDepthBias = 2e-3f;    // points over both

void push(std::vector<float>& out, const Vec3& v) {
  out.insert(out.end(), {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())});
}
void push(std::vector<float>& out, const scene::Colour& c) { out.insert(out.end(), {c.r, c.g, c.b, c.a}); }

// A quad's four corners (u, v) with u, v in {0, 1}, and its two triangles as indices into them. Indexed,
// each corner is shaded once instead of once per triangle, and a quad uploads 4 vertices instead of 6.
constexpr float kQuadCorners[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
constexpr GLuint kQuadTriangles[6] = {0, 1, 2, 0, 2, 3};

bool opaque(const scene::Scene& s, std::size_t triangle) {
  for (std::size_t k = 3 * triangle; k < 3 * triangle + 3; ++k)
    if (s.triangles[k].colour.a < 1.0f) return false;
  return true;
}

// Vertex layouts, floats per attribute at locations 0, 1, ...
constexpr std::initializer_list<int> kMeshLayout = {3, 3, 4};        // position, normal, colour
constexpr std::initializer_list<int> kSegmentLayout = {3, 3, 2, 4, 1};  // from, to, corner, colour, width
constexpr std::initializer_list<int> kPointLayout = {3, 2, 4, 1, 1};    // centre, corner, colour, size, marker
constexpr std::initializer_list<int> kSphereLayout = {3, 2, 4, 1};      // centre, corner, colour, radius

constexpr int floats(std::initializer_list<int> layout) {
  int n = 0;
  for (int s : layout) n += s;
  return n;
}

}  // namespace

ScenePainter::Batch ScenePainter::make_batch(std::initializer_list<int> attribute_sizes, GLuint quad_indices) {
  Batch b;
  glGenVertexArrays(1, &b.vertex_array);
  glGenBuffers(1, &b.buffer);
  glBindVertexArray(b.vertex_array);
  if (quad_indices != 0) glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, quad_indices);  // part of the vertex array's state
  glBindBuffer(GL_ARRAY_BUFFER, b.buffer);
  const int stride = floats(attribute_sizes) * sizeof(float);
  int location = 0, offset = 0;
  for (int size : attribute_sizes) {
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location++, size, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(static_cast<std::uintptr_t>(offset * sizeof(float))));
    offset += size;
  }
  glBindVertexArray(0);
  return b;
}

ScenePainter::ScenePainter()
    : mesh_("mesh", shaders::kMeshVertex, shaders::kMeshFragment),
      segments_("segments", shaders::kSegmentVertex, shaders::kSegmentFragment),
      points_("points", shaders::kPointVertex, shaders::kPointFragment),
      spheres_("spheres", shaders::kSphereVertex, shaders::kSphereFragment),
      quad_indices_(make_buffer()),
      mesh_batch_(make_batch(kMeshLayout, 0)),
      segment_batch_(make_batch(kSegmentLayout, quad_indices_)),
      point_batch_(make_batch(kPointLayout, quad_indices_)),
      sphere_batch_(make_batch(kSphereLayout, quad_indices_)) {}

ScenePainter::~ScenePainter() {
  for (const Batch& b : {mesh_batch_, segment_batch_, point_batch_, sphere_batch_}) {
    glDeleteBuffers(1, &b.buffer);
    glDeleteVertexArrays(1, &b.vertex_array);
  }
  glDeleteBuffers(1, &quad_indices_);
}

GLuint ScenePainter::make_buffer() {
  GLuint buffer = 0;
  glGenBuffers(1, &buffer);
  return buffer;
}

void ScenePainter::upload(const Batch& batch) {
  glBindVertexArray(batch.vertex_array);
  glBindBuffer(GL_ARRAY_BUFFER, batch.buffer);
  glBufferData(GL_ARRAY_BUFFER, staging_.size() * sizeof(float), staging_.data(), GL_STREAM_DRAW);
}

void ScenePainter::upload_and_draw_triangles(const Batch& batch, int floats_per_vertex) {
  if (staging_.empty()) return;
  upload(batch);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(staging_.size() / floats_per_vertex));
}

void ScenePainter::upload_and_draw_quads(const Batch& batch, std::size_t quads) {
  if (quads == 0) return;
  upload(batch);
  // The indices depend only on the quad count: uploaded again only when a scene has more quads than any before.
  if (quads > indexed_quads_) {
    std::vector<GLuint> indices;
    indices.reserve(6 * quads);
    for (std::size_t q = 0; q < quads; ++q)
      for (GLuint corner : kQuadTriangles) indices.push_back(static_cast<GLuint>(4 * q) + corner);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, indices.size() * sizeof(GLuint), indices.data(), GL_STATIC_DRAW);
    indexed_quads_ = quads;
  }
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(6 * quads), GL_UNSIGNED_INT, nullptr);
}

void ScenePainter::draw(const scene::Scene& scene, const ViewTransform& view, int image_height, float pixel_scale) {
  const PixelRect& vp = view.viewport;
  glViewport(vp.x, image_height - vp.y - vp.height, vp.width, vp.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDisable(GL_CULL_FACE);
  glDisable(GL_SCISSOR_TEST);

  const Eigen::Matrix4f vp_matrix = view.view_projection.cast<float>();  // column-major, as GL wants
  const Vec3& l = view.towards_camera;
  mesh_.use();
  glUniformMatrix4fv(mesh_.uniform("u_view_projection"), 1, GL_FALSE, vp_matrix.data());
  glUniform3f(mesh_.uniform("u_towards_camera"), float(l.x()), float(l.y()), float(l.z()));
  glDepthMask(GL_TRUE);
  draw_triangles(scene, false);
  draw_spheres(scene, vp_matrix, view);
  mesh_.use();
  glDepthMask(GL_FALSE);
  draw_triangles(scene, true);

  auto use_screen_space = [&](const ShaderProgram& p, float depth_bias) {
    p.use();
    glUniformMatrix4fv(p.uniform("u_view_projection"), 1, GL_FALSE, vp_matrix.data());
    glUniform2f(p.uniform("u_half_viewport"), 0.5f * vp.width, 0.5f * vp.height);
    glUniform1f(p.uniform("u_scale"), pixel_scale);
    glUniform1f(p.uniform("u_depth_bias"), depth_bias);
  };
  use_screen_space(segments_, kSegmentDepthBias);
  draw_segments(scene);
  use_screen_space(points_, kPointDepthBias);
  draw_points(scene);
  glDepthMask(GL_TRUE);
  glBindVertexArray(0);
}

void ScenePainter::draw_triangles(const scene::Scene& scene, bool translucent) {
  staging_.clear();
  for (std::size_t t = 0; t < scene.triangle_count(); ++t) {
    if (opaque(scene, t) == translucent) continue;
    for (std::size_t k = 3 * t; k < 3 * t + 3; ++k) {
      push(staging_, scene.triangles[k].position);
      push(staging_, scene.triangles[k].normal);
      push(staging_, scene.triangles[k].colour);
    }
  }
  upload_and_draw_triangles(mesh_batch_, floats(kMeshLayout));
}

void ScenePainter::draw_spheres(const scene::Scene& scene, const Eigen::Matrix4f& view_projection, const ViewTransform& view) {
  if (scene.spheres.empty()) return;
  spheres_.use();
  glUniformMatrix4fv(spheres_.uniform("u_view_projection"), 1, GL_FALSE, view_projection.data());
  for (const auto& [name, v] :
       {std::pair{"u_right", view.right}, std::pair{"u_up", view.up}, std::pair{"u_towards_camera", view.towards_camera}})
    glUniform3f(spheres_.uniform(name), float(v.x()), float(v.y()), float(v.z()));
  staging_.clear();
  for (const scene::Sphere& s : scene.spheres) {
    for (const auto& corner : kQuadCorners) {
      push(staging_, s.centre);
      staging_.insert(staging_.end(), {2.0f * corner[0] - 1.0f, 2.0f * corner[1] - 1.0f});
      push(staging_, s.colour);
      staging_.push_back(s.radius);
    }
  }
  upload_and_draw_quads(sphere_batch_, scene.spheres.size());
}

void ScenePainter::draw_segments(const scene::Scene& scene) {
  staging_.clear();
  for (const scene::Segment& s : scene.segments) {
    for (const auto& corner : kQuadCorners) {
      push(staging_, s.from);
      push(staging_, s.to);
      staging_.insert(staging_.end(), {corner[0], 2.0f * corner[1] - 1.0f});
      push(staging_, s.colour);
      staging_.push_back(s.width_px);
    }
  }
  upload_and_draw_quads(segment_batch_, scene.segments.size());
}

void ScenePainter::draw_points(const scene::Scene& scene) {
  staging_.clear();
  for (const scene::Point& p : scene.points) {
    for (const auto& corner : kQuadCorners) {
      push(staging_, p.position);
      staging_.insert(staging_.end(), {2.0f * corner[0] - 1.0f, 2.0f * corner[1] - 1.0f});
      push(staging_, p.colour);
      staging_.push_back(p.size_px);
      staging_.push_back(static_cast<float>(p.marker));
    }
  }
  upload_and_draw_quads(point_batch_, scene.points.size());
}

}  // namespace flapsim::render
