// GLSL 3.30 sources of the scene's four programs.
#pragma once

#include <string>

namespace flapsim::render::shaders {

// Triangles with a per-vertex colour and normal, lit by a head-light (two-sided: |n . l|).
extern const std::string kMeshVertex;
extern const std::string kMeshFragment;
// Segments as screen-space quads of a width in pixels, edges smoothed over one pixel (core profile has no
// wide lines), drawn slightly in front of the surfaces they lie on.
extern const std::string kSegmentVertex;
extern const std::string kSegmentFragment;
// Point markers as screen-space quads: disc, square or diamond with a darker one-pixel rim.
extern const std::string kPointVertex;
extern const std::string kPointFragment;
// Spheres as camera-facing quads of their world radius, shaded and depth-corrected per fragment.
extern const std::string kSphereVertex;
extern const std::string kSphereFragment;

}  // namespace flapsim::render::shaders
