// Where the overlay's texts go so that none covers the drawing or another text: the image-space footprint
// of a scene's primitives (what its triangles, segments and markers cover, as the painter draws them) and
// a placer that puts each text box at the first of its candidate places, in the caller's order of
// preference, that stays in the viewport and meets neither the footprint nor a box placed before it.
// Pure arithmetic on a ViewTransform: tested without GL.
#pragma once

#include <vector>

#include "core/scene/scene.hpp"
#include "render/image_rect.hpp"
#include "render/view_transform.hpp"

namespace flapsim::render {

ImageRect to_rect(const PixelRect& r);

// What the scene's primitives cover in the image: each triangle, each segment as the quad the painter
// draws (its width times the UI scale, square caps, one pixel of smoothed edge), each marker as its
// bounding square, each sphere as the disc of its silhouette (and a pixel). Primitives with a vertex
// behind the camera are left out.
class SceneFootprint {
 public:
  SceneFootprint(const scene::Scene& scene, const ViewTransform& view, double ui_scale);

  // Whether `box` meets anything drawn; `hits` counts the primitives it meets (for a box that must go
  // somewhere anyway, the place that covers least).
  bool covers(const ImageRect& box) const { return hits(box, 1) > 0; }
  int hits(const ImageRect& box, int enough = 1 << 30) const;

 private:
  struct Triangle {
    Vec2 a, b, c;
  };
  struct Quad {  // an oriented rectangle: centre, unit axis along, half length and half width
    Vec2 centre, along;
    double half_length, half_width;
  };
  struct Disc {
    Vec2 centre;
    double radius;
  };
  std::vector<Triangle> triangles_;
  std::vector<Quad> quads_;
  std::vector<ImageRect> squares_;
  std::vector<Disc> discs_;
  std::vector<ImageRect> bounds_;  // (triangles, quads, squares, discs) in that order: each one's bounding box
};

// The places tried for a scene label of `size` anchored at `anchor` (image pixels): first where the scene
// asks for it (centred above the anchor, `preferred_offset` away), then above, right, below and left of the
// anchor and at its four diagonals, `gap` away, then 2, 3, 4, 5, 6, 8, 10, 13, 16 and 20 times as far.
std::vector<ImageRect> places_around(const Vec2& anchor, const Vec2& size, const Vec2& preferred_offset, double gap);

// The four corners of `area`, `margin` inside it: top left, top right, bottom left, bottom right.
std::vector<ImageRect> corners_of(const ImageRect& area, const Vec2& size, double margin);

// Each box at the first of its places inside `area` that the footprint does not cover and that meets
// neither an obstacle (the overlay's windows: panel, colour bars, plot) nor a box placed before it; when
// there is none, at the place inside the area (or, failing that, its first) meeting the fewest primitives
// and no obstacle or box placed before it where possible. Every box needs a place (std::invalid_argument
// otherwise); the result has one rectangle per box, in order.
std::vector<ImageRect> place_boxes(const std::vector<std::vector<ImageRect>>& places, const SceneFootprint& footprint,
                                   const ImageRect& area, const std::vector<ImageRect>& obstacles = {});

}  // namespace flapsim::render
