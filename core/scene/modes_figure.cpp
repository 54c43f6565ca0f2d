#include "core/scene/modes_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "core/common/errors.hpp"
#include "core/common/units.hpp"
#include "core/scene/colour_map.hpp"

namespace flapsim::scene {
namespace {

namespace style {
constexpr Colour outline{0.55f, 0.55f, 0.55f, 1.0f};
constexpr Colour vein{0.20f, 0.20f, 0.20f, 1.0f};
constexpr Colour text{0.15f, 0.15f, 0.15f, 1.0f};
constexpr float outline_px = 1.0f, vein_px = 1.5f;
}  // namespace style

// Skin colour of the normalized deflection w / max|w| in [-1, 1].
const ColourMap& deflection_map() {
  static const ColourMap map = ColourMap::diverging(1.0);
  return map;
}

// The camera's axes: towards the camera (aft, inboard, above), image right (about +y) and image up.
struct ViewAxes {
  Vec3 towards_camera, right, up;
};

ViewAxes oblique_view() {
  const Vec3 towards = Vec3(0.5, -0.12, 0.86).normalized();
  const Vec3 right = (-towards).cross(Vec3::UnitZ()).normalized();
  return {towards, right, right.cross(-towards)};
}

// The extent of the scene's geometry along the image's right and up axes.
struct ImageExtent {
  double right_lo = 1e300, right_hi = -1e300, up_lo = 1e300, up_hi = -1e300;

  void add(const Vec3& p, const ViewAxes& view) {
    right_lo = std::min(right_lo, p.dot(view.right));
    right_hi = std::max(right_hi, p.dot(view.right));
    up_lo = std::min(up_lo, p.dot(view.up));
    up_hi = std::max(up_hi, p.dot(view.up));
  }
};

ImageExtent geometry_extent(const Scene& scene, const ViewAxes& view) {
  ImageExtent e;
  for (const Vertex& v : scene.triangles) e.add(v.position, view);
  for (const Segment& s : scene.segments) {
    e.add(s.from, view);
    e.add(s.to, view);
  }
  return e;
}

// An orthographic camera on the extent, with `top` and `bottom` fractions of its height added for text.
void frame_camera(Scene& scene, const ViewAxes& view, const ImageExtent& e, double top, double bottom) {
  const double width = e.right_hi - e.right_lo, height = e.up_hi - e.up_lo;
  const double up_centre = 0.5 * (e.up_lo + e.up_hi) + 0.5 * (top - bottom) * height;
  const Vec3 target = 0.5 * (e.right_lo + e.right_hi) * view.right + up_centre * view.up;
  scene.camera.projection = Projection::Orthographic;
  scene.camera.target = target;
  scene.camera.eye = target + view.towards_camera;
  scene.camera.up = Vec3::UnitZ();
  scene.camera.visible_extent = Vec2(1.08 * width, (1.06 + top + bottom) * height);
}

ColourBar deflection_bar() { return deflection_map().bar("w / max|w|"); }

std::string format(const char* fmt, double value) {
  char text[64];
  std::snprintf(text, sizeof text, fmt, value);
  return text;
}

std::string mode_title(std::size_t index, const Mode& mode) {
  return "Mode " + std::to_string(index + 1) + ": " + mode.label() + ", " + format("%.1f Hz", mode.frequency_hz);
}

}  // namespace

std::vector<double> normalized_deflection(const FeModel& model, const Mode& mode) {
  const NodalField q = model.dofs.scatter(mode.shape);
  const Eigen::VectorXd w = q.row(static_cast<int>(Dof::W)).transpose();
  const double largest = w.cwiseAbs().maxCoeff();
  if (!(largest > 0))
    throw InputError("mode " + mode.label() + " (" + format("%.2f Hz", mode.frequency_hz) +
                     ") has no out-of-plane deflection to draw");
  std::vector<double> w_hat(w.size());
  for (Eigen::Index n = 0; n < w.size(); ++n) w_hat[n] = w[n] / largest;
  return w_hat;
}

void add_mode_shape(Scene& scene, const FeModel& model, const Mode& mode, double exaggeration, double phase,
                    const Vec3& offset) {
  const std::vector<double> w_hat = normalized_deflection(model, mode);
  const double c = std::cos(phase);
  const WingModel& wing = model.wing;
  auto position = [&](int n) -> Vec3 {
    return Vec3(wing.nodes[n].xy.x(), wing.nodes[n].xy.y(), exaggeration * c * w_hat[n]) + offset;
  };
  auto triangle = [&](int a, int b, int d) {
    const Vec3 pa = position(a), pb = position(b), pd = position(d);
    const Vec3 n = (pb - pa).cross(pd - pa);
    const Vec3 normal = n.norm() > 0 ? Vec3(n.normalized()) : Vec3::UnitZ();
    for (int k : {a, b, d}) scene.triangles.push_back({position(k), normal, deflection_map()(c * w_hat[k])});
  };
  for (const StructElement& e : wing.elements) {
    if (e.shape == ElementShape::Beam2) continue;
    triangle(e.nodes[0], e.nodes[1], e.nodes[2]);
    if (e.shape == ElementShape::Quad4) triangle(e.nodes[0], e.nodes[2], e.nodes[3]);
  }
  const auto& outline = wing.planform ? wing.planform->outline() : std::vector<Vec2>{};
  for (std::size_t k = 0; k < outline.size(); ++k) {
    const Vec2& a = outline[k];
    const Vec2& b = outline[(k + 1) % outline.size()];
    scene.segments.push_back(
        {Vec3(a.x(), a.y(), 0) + offset, Vec3(b.x(), b.y(), 0) + offset, style::outline, style::outline_px});
  }
  for (const StructElement& e : wing.elements)
    if (e.shape == ElementShape::Beam2)
      scene.segments.push_back({position(e.nodes[0]), position(e.nodes[1]), style::vein, style::vein_px});
}

Scene mode_scene(const FeModel& model, const Mode& mode, double exaggeration, double phase) {
  // Framed on both extremes of the oscillation, so that every phase has the same camera (an animation).
  Scene extremes;
  add_mode_shape(extremes, model, mode, exaggeration, 0.0, Vec3::Zero());
  add_mode_shape(extremes, model, mode, exaggeration, std::numbers::pi, Vec3::Zero());
  const ViewAxes view = oblique_view();
  Scene scene;
  add_mode_shape(scene, model, mode, exaggeration, phase, Vec3::Zero());
  frame_camera(scene, view, geometry_extent(extremes, view), 0.0, 0.0);
  scene.camera.viewport = {0.0, 0.0, 0.7, 1.0};  // the panel takes the rest
  scene.colour_bars = {deflection_bar()};
  scene.panel = Panel{"Mode shape: " + model.wing.name,
                      {{"kind", mode.label()},
                       {"frequency", format("%.2f Hz", mode.frequency_hz)},
                       {"peak deflection drawn", format("%.1f mm", exaggeration * 1e3)},
                       {"phase", format("%.0f deg", phase * kDegPerRad)}},
                      {},
                      std::nullopt};
  return scene;
}

Scene modes_figure_scene(const FeModel& model, const std::vector<Mode>& modes) {
  if (modes.empty()) throw InputError("modes figure: no modes to draw");
  const std::size_t count = std::min<std::size_t>(modes.size(), 4);
  const double exaggeration = 0.25 * model.wing.span();
  const ViewAxes view = oblique_view();

  // One wing's extent in the image (deflected either way) sets the grid's pitch.
  Scene probe;
  add_mode_shape(probe, model, modes[0], exaggeration, 0.0, Vec3::Zero());
  add_mode_shape(probe, model, modes[0], exaggeration, std::numbers::pi, Vec3::Zero());
  const ImageExtent one = geometry_extent(probe, view);
  const double one_width = one.right_hi - one.right_lo, one_height = one.up_hi - one.up_lo;
  const int rows = count > 2 ? 2 : 1;
  const double top_room = 0.3 / rows, bottom_room = 0.5 / rows;  // titles above, the colour bar below
  const double row = 1.3 * one_height;
  const double grid_height = (rows - 1) * row + one_height;
  // Columns spread over a 16:9 image, and never closer than the wings allow.
  const double column = std::max(1.12 * one_width, 0.5 * (16.0 / 9.0) * (1.06 + top_room + bottom_room) * grid_height);

  Scene scene;
  for (std::size_t k = 0; k < count; ++k) {
    const Vec3 offset = static_cast<double>(k % 2) * column * view.right - static_cast<double>(k / 2) * row * view.up;
    add_mode_shape(scene, model, modes[k], exaggeration, 0.0, offset);
    const Vec3 title_at = offset + 0.5 * (one.right_lo + one.right_hi) * view.right + one.up_hi * view.up;
    scene.labels.push_back({title_at, mode_title(k, modes[k]), style::text, {0, -6}});
  }
  frame_camera(scene, view, geometry_extent(scene, view), top_room, bottom_room);
  scene.colour_bars = {deflection_bar()};
  scene.labels.push_back({scene.camera.target + 0.5 * scene.camera.visible_extent.y() * view.up,
                          "First " + std::to_string(count) + " natural modes (cf. Fig. 3); peak deflection drawn " +
                              format("%.0f mm", exaggeration * 1e3),
                          style::text,
                          {0, 20}});
  return scene;
}

}  // namespace flapsim::scene
