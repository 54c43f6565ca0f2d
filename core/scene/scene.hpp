// An abstract scene: plain draw data that a renderer consumes and a test can count, with no GL in sight.
// Scene builders (core/scene/*_scene.hpp) turn models and snapshots into a Scene; render/ draws it. The
// split follows MuJoCo's mjv_updateScene -> mjvScene -> mjr_render and Box2D's debug-draw callbacks.
// Positions are in the builder's world frame (m). Sizes marked _px are pixels at UI scale 1; the renderer
// multiplies them by a scale that grows with the image size (ui_scale below).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/common/types.hpp"

namespace flapsim::scene {

// sRGB components in [0, 1] as written to the image; a is the opacity.
struct Colour {
  float r = 0, g = 0, b = 0, a = 1;

  Colour with_alpha(float alpha) const { return {r, g, b, alpha}; }
  bool operator==(const Colour&) const = default;
};

struct Vertex {
  Vec3 position{0, 0, 0};
  Vec3 normal{0, 0, 1};  // unit; lighting is two-sided, so either side's normal will do
  Colour colour;
};

struct Segment {
  Vec3 from{0, 0, 0}, to{0, 0, 0};
  Colour colour;
  float width_px = 1;
};

enum class Marker { Disc, Square, Diamond };

struct Point {
  Vec3 position{0, 0, 0};
  Colour colour;
  float size_px = 4;  // marker diameter (disc), side (square) or diagonal (diamond)
  Marker marker = Marker::Disc;
};

// A ball of a radius in the world, shaded as a sphere lit from above the camera (a vortex particle).
struct Sphere {
  Vec3 centre{0, 0, 0};
  float radius = 0;  // m
  Colour colour;
};

// Text whose anchor point is in the world; the text is placed above the anchor's image position, `offset_px`
// (right, down) away, and centred on it horizontally.
struct Label {
  Vec3 anchor{0, 0, 0};
  std::string text;
  Colour colour;
  Vec2 offset_px{0, 0};
};

// Where the scene's 3-D content goes in the image, as fractions of its width and height from the top left.
struct Viewport {
  double left = 0, top = 0, right = 1, bottom = 1;
};

enum class Projection { Perspective, Orthographic };

struct Camera {
  Projection projection = Projection::Perspective;
  Vec3 eye{0, 0, 1}, target{0, 0, 0}, up{0, 1, 0};
  double fov_y = 0.8;  // rad, perspective only
  // Orthographic: the width and height (m) around the target that must be visible; the renderer widens
  // one of them to the viewport's aspect ratio.
  Vec2 visible_extent{1, 1};
  Viewport viewport;
};

// A colour scale for a field drawn in the scene: `stops` evenly spaced from `min` to `max`.
struct ColourBar {
  std::string title;  // with the unit, e.g. "ΔCp" or "deflection (mm)"
  double min = 0, max = 1;
  std::vector<Colour> stops;  // at least 2
};

// One legend line: a sample of how a kind of item is drawn, and what it is.
struct LegendEntry {
  enum class Kind { Fill, Line, Point };
  Kind kind = Kind::Fill;
  std::string text;
  Colour colour;
  float size_px = 4;  // line width or marker size
  Marker marker = Marker::Disc;
};

// One line of a plot: y(x) through the points in order.
struct PlotSeries {
  std::string name;
  Colour colour;
  std::vector<double> x, y;  // (points)
};

// A small line plot (e.g. a force history against time) with a vertical cursor at `cursor_x` (the
// current time); the axes span the series' data, y always including 0.
struct Plot {
  std::string title;  // with the unit, e.g. "force (mN) vs t (s)"
  std::vector<PlotSeries> series;
  std::optional<double> cursor_x;
};

// A text panel in the image's top-right corner, as wide as the room right of the camera's viewport (when
// there is some) with the title wrapped to it: a title, name/value rows, a legend, the scene's colour bars
// and a plot. Rows that do not fit the image's height are left out from the last one up.
struct Panel {
  std::string title;
  std::vector<std::pair<std::string, std::string>> rows;
  std::vector<LegendEntry> legend;
  std::optional<Plot> plot;
};

struct Scene {
  Colour background{1, 1, 1, 1};
  std::vector<Vertex> triangles;  // (3 x n_triangles): vertices of triangle k at 3k, 3k+1, 3k+2
  std::vector<Segment> segments;
  std::vector<Point> points;
  std::vector<Sphere> spheres;
  std::vector<Label> labels;
  Camera camera;
  std::vector<ColourBar> colour_bars;  // in the panel in order; without a panel, stacked in a corner
  std::optional<Panel> panel;
  // Where the panel's plot goes instead of in the panel, as fractions of the image (its box filling
  // what the plot's title leaves).
  std::optional<Viewport> plot_area;
  std::optional<double> time;  // s, shown in the top-left corner when set

  std::size_t triangle_count() const { return triangles.size() / 3; }
};

// The factor the renderer multiplies pixel sizes (and the 12 px text) by: min(width / 640, height / 360),
// at least 1, so 1280 x 720 looks like 640 x 360 at twice the resolution and 960 x 540 at one and a half.
double ui_scale(int width, int height);

// Axis-aligned bounds of a set of positions; empty() until one is added.
struct Bounds {
  Vec3 lo{1, 1, 1}, hi{-1, -1, -1};

  bool empty() const { return lo.x() > hi.x(); }
  void add(const Vec3& p);
  void add(const Bounds& b);
  Vec3 size() const { return empty() ? Vec3::Zero() : Vec3(hi - lo); }
  Vec3 centre() const { return 0.5 * (lo + hi); }
};

Bounds triangle_bounds(const Scene& scene);
Bounds segment_bounds(const Scene& scene);
Bounds point_bounds(const Scene& scene);
Bounds sphere_bounds(const Scene& scene);
Bounds scene_bounds(const Scene& scene);  // triangles, segments, points, spheres and label anchors

// Append one triangle, or the two triangles of the quad a-b-c-d (in order around it), with the normal
// of the plane through a, b, c and one colour.
void add_triangle(Scene& scene, const Vec3& a, const Vec3& b, const Vec3& c, const Colour& colour);
void add_quad(Scene& scene, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Colour& colour);

// A line from `from` to `to` and a head of two short segments at `to`, in the plane through the line
// normal to `head_normal` (any other direction when the two are parallel).
void add_arrow(Scene& scene, const Vec3& from, const Vec3& to, const Colour& colour, float width_px,
               const Vec3& head_normal = Vec3(0, 0, 1));

}  // namespace flapsim::scene
