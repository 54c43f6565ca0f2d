#include "render/label_placement.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace flapsim::render {
namespace {

// The image position of a world point, or nothing when it is not in front of the camera.
std::optional<Vec2> project(const ViewTransform& view, const Vec3& world) {
  const Eigen::Vector4d clip = view.view_projection * Eigen::Vector4d(world.x(), world.y(), world.z(), 1.0);
  if (!(clip.w() > 1e-12)) return std::nullopt;
  return view.to_image(world);
}

ImageRect bounds_of(std::initializer_list<Vec2> points, double grow) {
  ImageRect r{INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (const Vec2& p : points)
    r = {std::min(r.left, p.x()), std::min(r.top, p.y()), std::max(r.right, p.x()), std::max(r.bottom, p.y())};
  return r.grown(grow);
}

// Whether the projections of `points` on `axis` and of the box's corners on it are disjoint.
template <class Points>
bool separated(const Points& points, const ImageRect& box, const Vec2& axis) {
  double lo = INFINITY, hi = -INFINITY;
  for (const Vec2& p : points) lo = std::min(lo, p.dot(axis)), hi = std::max(hi, p.dot(axis));
  double box_lo = INFINITY, box_hi = -INFINITY;
  for (const Vec2& c :
       {Vec2(box.left, box.top), Vec2(box.right, box.top), Vec2(box.left, box.bottom), Vec2(box.right, box.bottom)})
    box_lo = std::min(box_lo, c.dot(axis)), box_hi = std::max(box_hi, c.dot(axis));
  return hi <= box_lo || box_hi <= lo;
}

// The places of one ring `distance` from the anchor: above, right, below, left, then the diagonals.
void ring(std::vector<ImageRect>& out, const Vec2& a, const Vec2& size, double distance) {
  const double w = size.x(), h = size.y(), d = distance;
  const Vec2 top_left[] = {{a.x() - 0.5 * w, a.y() - d - h}, {a.x() + d, a.y() - 0.5 * h},
                           {a.x() - 0.5 * w, a.y() + d},     {a.x() - d - w, a.y() - 0.5 * h},
                           {a.x() + d, a.y() - d - h},       {a.x() + d, a.y() + d},
                           {a.x() - d - w, a.y() + d},       {a.x() - d - w, a.y() - d - h}};
  for (const Vec2& p : top_left) out.push_back({p.x(), p.y(), p.x() + w, p.y() + h});
}

}  // namespace

ImageRect to_rect(const PixelRect& r) {
  return {static_cast<double>(r.x), static_cast<double>(r.y), static_cast<double>(r.x + r.width),
          static_cast<double>(r.y + r.height)};
}

SceneFootprint::SceneFootprint(const scene::Scene& scene, const ViewTransform& view, double ui_scale) {
  constexpr double kEdge = 1.0;  // the smoothed or multisampled edge, pixels
  for (std::size_t k = 0; k + 2 < scene.triangles.size(); k += 3) {
    const auto a = project(view, scene.triangles[k].position), b = project(view, scene.triangles[k + 1].position),
               c = project(view, scene.triangles[k + 2].position);
    if (a && b && c) triangles_.push_back({*a, *b, *c});
  }
  for (const scene::Segment& s : scene.segments) {
    const auto a = project(view, s.from), b = project(view, s.to);
    if (!a || !b) continue;
    const double half_width = 0.5 * s.width_px * ui_scale;
    const Vec2 d = *b - *a;
    const double length = d.norm();
    const Vec2 along = length > 1e-9 ? Vec2(d / length) : Vec2(1, 0);
    quads_.push_back({0.5 * (*a + *b), along, 0.5 * length + half_width + kEdge, half_width + kEdge});
  }
  for (const scene::Point& p : scene.points) {
    const auto c = project(view, p.position);
    if (!c) continue;
    const double r = 0.5 * p.size_px * ui_scale + kEdge;
    squares_.push_back({c->x() - r, c->y() - r, c->x() + r, c->y() + r});
  }
  for (const scene::Sphere& sphere : scene.spheres) {
    // The painter's square of side 2 radius facing the camera, the ball's disc inscribed in it.
    const auto c = project(view, sphere.centre);
    if (!c) continue;
    double radius = 0;
    for (const Vec3& side : {view.right, view.up}) {
      const auto edge = project(view, sphere.centre + sphere.radius * side);
      if (edge) radius = std::max(radius, (*edge - *c).norm());
    }
    discs_.push_back({*c, radius + kEdge});
  }
  for (const Triangle& t : triangles_) bounds_.push_back(bounds_of({t.a, t.b, t.c}, kEdge));
  for (const Quad& q : quads_) {
    const Vec2 across(-q.along.y(), q.along.x());
    const Vec2 l = q.half_length * q.along, w = q.half_width * across;
    bounds_.push_back(bounds_of({q.centre + l + w, q.centre + l - w, q.centre - l + w, q.centre - l - w}, 0));
  }
  bounds_.insert(bounds_.end(), squares_.begin(), squares_.end());
  for (const Disc& d : discs_) bounds_.push_back(bounds_of({d.centre}, d.radius));
}

int SceneFootprint::hits(const ImageRect& box, int enough) const {
  int count = 0;
  const std::size_t n_triangles = triangles_.size(), n_quads = quads_.size(), first_disc = bounds_.size() - discs_.size();
  for (std::size_t k = 0; k < bounds_.size() && count < enough; ++k) {
    if (!bounds_[k].overlaps(box)) continue;
    bool meets = true;  // a marker's square is its bounds
    if (k < n_triangles) {
      const Triangle& t = triangles_[k];
      const ImageRect grown = box.grown(1.0);  // the triangle's smoothed edge
      const std::array<Vec2, 3> corners = {t.a, t.b, t.c};
      for (int e = 0; e < 3 && meets; ++e) {
        const Vec2 edge = corners[(e + 1) % 3] - corners[e];
        if (edge.squaredNorm() > 0 && separated(corners, grown, Vec2(-edge.y(), edge.x()))) meets = false;
      }
    } else if (k < n_triangles + n_quads) {
      const Quad& q = quads_[k - n_triangles];
      const Vec2 across(-q.along.y(), q.along.x());
      const Vec2 l = q.half_length * q.along, w = q.half_width * across;
      const std::array<Vec2, 4> corners = {q.centre + l + w, q.centre + l - w, q.centre - l - w, q.centre - l + w};
      meets = !separated(corners, box, q.along) && !separated(corners, box, across);
    } else if (k >= first_disc) {
      const Disc& d = discs_[k - first_disc];  // the box's point nearest the centre is within the radius
      const Vec2 nearest(std::clamp(d.centre.x(), box.left, box.right), std::clamp(d.centre.y(), box.top, box.bottom));
      meets = (nearest - d.centre).squaredNorm() < d.radius * d.radius;
    }
    if (meets) ++count;
  }
  return count;
}

std::vector<ImageRect> places_around(const Vec2& anchor, const Vec2& size, const Vec2& preferred_offset, double gap) {
  const Vec2 at = anchor + preferred_offset;
  std::vector<ImageRect> places = {{at.x() - 0.5 * size.x(), at.y() - size.y(), at.x() + 0.5 * size.x(), at.y()}};
  // Farther rings, further apart, for an anchor under a window of the overlay (a colour bar).
  for (int k : {1, 2, 3, 4, 5, 6, 8, 10, 13, 16, 20}) ring(places, anchor, size, k * gap);
  return places;
}

std::vector<ImageRect> corners_of(const ImageRect& area, const Vec2& size, double margin) {
  const double left = area.left + margin, right = area.right - margin - size.x();
  const double top = area.top + margin, bottom = area.bottom - margin - size.y();
  std::vector<ImageRect> places;
  for (const Vec2& p : {Vec2(left, top), Vec2(right, top), Vec2(left, bottom), Vec2(right, bottom)})
    places.push_back({p.x(), p.y(), p.x() + size.x(), p.y() + size.y()});
  return places;
}

std::vector<ImageRect> place_boxes(const std::vector<std::vector<ImageRect>>& places, const SceneFootprint& footprint,
                                   const ImageRect& area, const std::vector<ImageRect>& obstacles) {
  std::vector<ImageRect> placed;
  for (const std::vector<ImageRect>& candidates : places) {
    if (candidates.empty()) throw std::invalid_argument("place_boxes: a box with no place to go");
    auto meets_placed = [&](const ImageRect& r) {
      auto meets = [&](const ImageRect& p) { return p.overlaps(r); };
      return std::any_of(placed.begin(), placed.end(), meets) || std::any_of(obstacles.begin(), obstacles.end(), meets);
    };
    std::optional<ImageRect> chosen;
    // The least bad place when no place is free: inside the area, clear of the obstacles and boxes placed,
    // fewest hits.
    std::optional<ImageRect> fallback;
    int fallback_score = std::numeric_limits<int>::max();
    for (const ImageRect& r : candidates) {
      if (!area.contains(r)) continue;
      const bool clear = !meets_placed(r);
      if (clear && !footprint.covers(r)) {
        chosen = r;
        break;
      }
      const int score = (clear ? 0 : 1 << 20) + footprint.hits(r);
      if (score < fallback_score) fallback_score = score, fallback = r;
    }
    placed.push_back(chosen ? *chosen : fallback ? *fallback : candidates.front());
  }
  return placed;
}

}  // namespace flapsim::render
