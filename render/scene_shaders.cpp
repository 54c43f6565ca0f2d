#include "render/scene_shaders.hpp"

namespace flapsim::render::shaders {
namespace {

// Shared by the segment and point vertex shaders.
const char* const kScreenSpacePrelude = R"(#version 330 core
uniform mat4 u_view_projection;
uniform vec2 u_half_viewport;  // pixels
uniform float u_scale;         // the UI scale, multiplying every _px size
uniform float u_depth_bias;    // NDC depth, towards the camera
// The clip-space point `clip` moved `pixels` across the image and pulled towards the camera.
vec4 offset_in_pixels(vec4 clip, vec2 pixels) {
  return vec4(clip.xy + pixels / u_half_viewport * clip.w, clip.z - u_depth_bias * clip.w, clip.w);
}
)";

}  // namespace

const std::string kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_colour;
uniform mat4 u_view_projection;
out vec3 v_normal;
out vec4 v_colour;
void main() {
  gl_Position = u_view_projection * vec4(a_position, 1.0);
  v_normal = a_normal;
  v_colour = a_colour;
}
)";

const std::string kMeshFragment = R"(#version 330 core
uniform vec3 u_towards_camera;
in vec3 v_normal;
in vec4 v_colour;
out vec4 o_colour;
void main() {
  float facing = abs(dot(normalize(v_normal), u_towards_camera));
  o_colour = vec4(v_colour.rgb * (0.35 + 0.65 * facing), v_colour.a);
}
)";

// a_corner.x: 0 at `from`, 1 at `to`; a_corner.y: -1 or +1 across the segment.
const std::string kSegmentVertex = std::string(kScreenSpacePrelude) + R"(
layout(location = 0) in vec3 a_from;
layout(location = 1) in vec3 a_to;
layout(location = 2) in vec2 a_corner;
layout(location = 3) in vec4 a_colour;
layout(location = 4) in float a_width;
out vec4 v_colour;
noperspective out float v_across;  // pixels from the centre line
flat out float v_half_width;
void main() {
  vec4 c0 = u_view_projection * vec4(a_from, 1.0);
  vec4 c1 = u_view_projection * vec4(a_to, 1.0);
  vec2 s0 = c0.xy / c0.w * u_half_viewport;
  vec2 s1 = c1.xy / c1.w * u_half_viewport;
  vec2 d = s1 - s0;
  vec2 along = length(d) > 1e-6 ? normalize(d) : vec2(1.0, 0.0);
  vec2 across = vec2(-along.y, along.x);
  v_half_width = 0.5 * a_width * u_scale;
  float reach = v_half_width + 0.5;  // where the fragment shader's cover reaches 0
  bool at_to = a_corner.x > 0.5;
  v_across = a_corner.y * reach;
  v_colour = a_colour;
  // Square caps half a width beyond each end, so joined segments leave no gap.
  gl_Position = offset_in_pixels(at_to ? c1 : c0, across * v_across + along * ((at_to ? 1.0 : -1.0) * v_half_width));
}
)";

const std::string kSegmentFragment = R"(#version 330 core
in vec4 v_colour;
noperspective in float v_across;
flat in float v_half_width;
out vec4 o_colour;
void main() {
  float cover = clamp(v_half_width + 0.5 - abs(v_across), 0.0, 1.0);
  if (cover <= 0.0) discard;
  o_colour = vec4(v_colour.rgb, v_colour.a * cover);
}
)";

// a_corner: (+-1, +-1); a_marker: 0 disc, 1 square, 2 diamond.
const std::string kPointVertex = std::string(kScreenSpacePrelude) + R"(
layout(location = 0) in vec3 a_centre;
layout(location = 1) in vec2 a_corner;
layout(location = 2) in vec4 a_colour;
layout(location = 3) in float a_size;
layout(location = 4) in float a_marker;
out vec4 v_colour;
noperspective out vec2 v_local;  // pixels from the centre
flat out float v_radius;
flat out int v_marker;
void main() {
  vec4 c = u_view_projection * vec4(a_centre, 1.0);
  v_radius = 0.5 * a_size * u_scale;
  float reach = v_radius + 0.5;  // where the fragment shader's cover reaches 0
  v_local = a_corner * reach;
  v_colour = a_colour;
  v_marker = int(a_marker + 0.5);
  gl_Position = offset_in_pixels(c, v_local);
}
)";

const std::string kPointFragment = R"(#version 330 core
uniform float u_scale;
in vec4 v_colour;
noperspective in vec2 v_local;
flat in float v_radius;
flat in int v_marker;
out vec4 o_colour;
void main() {
  vec2 a = abs(v_local);
  float d = v_marker == 0 ? length(v_local) : v_marker == 1 ? max(a.x, a.y) : a.x + a.y;
  float cover = clamp(v_radius + 0.5 - d, 0.0, 1.0);
  if (cover <= 0.0) discard;
  float inside_rim = clamp(v_radius - u_scale + 0.5 - d, 0.0, 1.0);
  o_colour = vec4(mix(0.45 * v_colour.rgb, v_colour.rgb, inside_rim), v_colour.a * cover);
}
)";

// a_corner: (+-1, +-1) across the ball's silhouette, a square of side 2 radius facing the camera.
const std::string kSphereVertex = R"(#version 330 core
layout(location = 0) in vec3 a_centre;
layout(location = 1) in vec2 a_corner;
layout(location = 2) in vec4 a_colour;
layout(location = 3) in float a_radius;
uniform mat4 u_view_projection;
uniform vec3 u_right, u_up;  // unit, world: the camera's image axes
out vec2 v_local;            // the corner, interpolated: (0, 0) at the centre, 1 on the silhouette
out vec4 v_colour;
flat out vec3 v_centre;
flat out float v_radius;
void main() {
  v_local = a_corner;
  v_colour = a_colour;
  v_centre = a_centre;
  v_radius = a_radius;
  gl_Position = u_view_projection * vec4(a_centre + a_radius * (a_corner.x * u_right + a_corner.y * u_up), 1.0);
}
)";

// The ball's surface point under the fragment gives its normal (diffuse light from above and left of the
// camera, a highlight, a darker rim that outlines it on a light background) and its depth, so balls cut
// each other and the wings where they really meet.
const std::string kSphereFragment = R"(#version 330 core
uniform mat4 u_view_projection;
uniform vec3 u_right, u_up, u_towards_camera;
in vec2 v_local;
in vec4 v_colour;
flat in vec3 v_centre;
flat in float v_radius;
out vec4 o_colour;
void main() {
  float r2 = dot(v_local, v_local);
  if (r2 > 1.0) discard;
  float facing = sqrt(1.0 - r2);
  vec3 n = v_local.x * u_right + v_local.y * u_up + facing * u_towards_camera;
  vec3 light = normalize(u_towards_camera + 0.6 * u_up - 0.4 * u_right);
  float diffuse = max(dot(n, light), 0.0);
  float highlight = pow(max(dot(reflect(-light, n), u_towards_camera), 0.0), 24.0);
  float rim = smoothstep(0.0, 0.25, facing);
  vec3 lit = v_colour.rgb * (0.30 + 0.70 * diffuse) + vec3(0.35 * highlight);
  o_colour = vec4(mix(0.25 * v_colour.rgb, lit, rim), v_colour.a);
  vec4 clip = u_view_projection * vec4(v_centre + v_radius * n, 1.0);
  gl_FragDepth = 0.5 + 0.5 * clip.z / clip.w;
}
)";

}  // namespace flapsim::render::shaders
