#include "core/scene/wing_scene.hpp"

#include <algorithm>
#include <array>
#include <initializer_list>
#include <cstdio>
#include <stdexcept>

#include "core/aero/structure_positions.hpp"
#include "core/common/errors.hpp"

namespace flapsim::scene {
namespace {

namespace style {
constexpr Colour plain_wing{0.80f, 0.78f, 0.70f, 1.0f};  // no field
constexpr Colour wireframe{0.25f, 0.25f, 0.25f, 0.45f};
constexpr Colour body{0.55f, 0.45f, 0.35f, 1.0f};
constexpr Colour annotation{0.15f, 0.15f, 0.15f, 1.0f};
constexpr Colour freestream{0.00f, 0.45f, 0.70f, 1.0f};
// Veins and nodes thin and translucent, so the field on the wing reads beneath them.
constexpr Colour vein{0.30f, 0.17f, 0.05f, 0.55f};
constexpr Colour node{0.05f, 0.05f, 0.05f, 0.5f};
constexpr float wireframe_px = 1.0f;
constexpr float vein_px = 1.0f;
constexpr float node_px = 2.0f;  // small: 61 nodes a wing crowd a wing seen from afar
constexpr float wake_px = 1.5f;
constexpr float arrow_px = 2.0f;
constexpr float wake_surface_alpha = 0.45f;  // a sheet behind a sheet still shows
constexpr double particle_radius = 0.35;  // of the core sigma: cores overlap (1.5 spacings), balls stay apart
}  // namespace style

// The value at fraction q of the sorted values (nearest rank); `values` is reordered.
double quantile(std::vector<double>& values, double q) {
  const auto k = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1) + 0.5);
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

std::string format(const char* fmt, double value) {
  char text[64];
  std::snprintf(text, sizeof text, fmt, value);
  return text;
}

// A (rows+1) x (cols+1) grid of nodes, row-major: node (i, j) at i (cols+1) + j.
struct Grid {
  const std::vector<Vec3>& nodes;
  int rows, cols;
  const Vec3& at(int i, int j) const { return nodes[static_cast<std::size_t>(i) * (cols + 1) + j]; }
};

// Each edge of the grid once: cols (rows+1) along the rows, then rows (cols+1) across them. colour(i0,
// j0, i1, j1) gets the cells on either side of the edge (-1 or rows/cols where there is none).
template <class EdgeColour>
void add_grid_edges(Scene& scene, const Grid& g, float width_px, EdgeColour colour) {
  for (int i = 0; i <= g.rows; ++i)
    for (int j = 0; j < g.cols; ++j) scene.segments.push_back({g.at(i, j), g.at(i, j + 1), colour(i - 1, j, i, j), width_px});
  for (int i = 0; i < g.rows; ++i)
    for (int j = 0; j <= g.cols; ++j) scene.segments.push_back({g.at(i, j), g.at(i + 1, j), colour(i, j - 1, i, j), width_px});
}

// Corner normals: the mean of the adjacent panels' diagonal cross products, for smooth shading.
std::vector<Vec3> corner_normals(const Grid& g) {
  std::vector<Vec3> n(g.nodes.size(), Vec3::Zero());
  for (int i = 0; i < g.rows; ++i)
    for (int j = 0; j < g.cols; ++j) {
      const Vec3 panel = (g.at(i + 1, j + 1) - g.at(i, j)).cross(g.at(i, j + 1) - g.at(i + 1, j));
      for (auto [a, b] : std::initializer_list<std::pair<int, int>>{{i, j}, {i + 1, j}, {i, j + 1}, {i + 1, j + 1}})
        n[static_cast<std::size_t>(a) * (g.cols + 1) + b] += panel;
    }
  for (Vec3& v : n) v = v.norm() > 0 ? Vec3(v.normalized()) : Vec3(0, 0, 1);
  return n;
}

// Two triangles per panel, (i, j) (i+1, j) (i+1, j+1) and (i, j) (i+1, j+1) (i, j+1), smooth normals.
template <class CornerColour>
void add_surface(Scene& scene, const Grid& g, CornerColour colour) {
  const std::vector<Vec3> normals = corner_normals(g);
  auto vertex = [&](int i, int j, int pi, int pj) {
    return Vertex{g.at(i, j), normals[static_cast<std::size_t>(i) * (g.cols + 1) + j], colour(i, j, pi, pj)};
  };
  for (int i = 0; i < g.rows; ++i)
    for (int j = 0; j < g.cols; ++j)
      for (const auto& [ci, cj] : std::initializer_list<std::pair<int, int>>{
               {i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j}, {i + 1, j + 1}, {i, j + 1}})
        scene.triangles.push_back(vertex(ci, cj, i, j));
}

void add_wing(Scene& scene, const WingSnapshot& wing, const WingSceneOptions& options, const ColourMap& field_map) {
  const Grid g{wing.corners, wing.n_chord, wing.n_span};
  const std::vector<double> values = field_values(wing, options.field);
  const int panel_cols = wing.n_span;
  add_surface(scene, g, [&](int i, int j, int pi, int pj) {
    switch (options.field) {
      case WingField::None: return style::plain_wing;
      case WingField::Deflection: return field_map(values[static_cast<std::size_t>(i) * (g.cols + 1) + j]);
      default: return field_map(values[static_cast<std::size_t>(pi) * panel_cols + pj]);
    }
  });
  if (options.wireframe)
    add_grid_edges(scene, g, style::wireframe_px, [](int, int, int, int) { return style::wireframe; });
}

void add_structure(Scene& scene, const WingSnapshot& wing, const WingSceneOptions& options) {
  const std::vector<Vec3> at = structure_positions(wing);
  if (at.empty()) return;
  if (options.veins)
    for (const auto& [a, b] : wing.structure->veins) scene.segments.push_back({at[a], at[b], style::vein, style::vein_px});
  if (options.nodes)
    for (const Vec3& p : at) scene.points.push_back({p, style::node, style::node_px, Marker::Disc});
}

void add_wake(Scene& scene, const WingSnapshot& wing, const WingSceneOptions& options, const ColourMap& wake_map) {
  if (wing.wake_rows == 0) return;
  const Grid g{wing.wake_nodes, wing.wake_rows, wing.n_span};
  auto ring = [&](int i, int j) { return wing.wake_circulation[static_cast<std::size_t>(i) * wing.n_span + j]; };
  auto inside = [&](int i, int j) { return i >= 0 && i < g.rows && j >= 0 && j < g.cols; };
  if (options.wake_style == WakeStyle::Lines)
    add_grid_edges(scene, g, style::wake_px, [&](int i0, int j0, int i1, int j1) {
      double sum = 0;
      int n = 0;
      for (auto [i, j] : std::initializer_list<std::pair<int, int>>{{i0, j0}, {i1, j1}})
        if (inside(i, j)) sum += ring(i, j), ++n;
      return wake_map(sum / n);
    });
  else
    add_surface(scene, g, [&](int, int, int pi, int pj) { return wake_map(ring(pi, pj)).with_alpha(style::wake_surface_alpha); });
}

bool has_images(const AeroSnapshot& snapshot) {
  return std::any_of(snapshot.wings.begin(), snapshot.wings.end(), [](const WingSnapshot& w) { return w.image; });
}

void add_particles(Scene& scene, const AeroSnapshot& snapshot, const ColourMap& map) {
  for (const bool images : {false, true}) {
    if (images && !has_images(snapshot)) break;
    const ParticleField f = images ? mirror_images(snapshot.particles) : snapshot.particles;
    const std::vector<double> omega = core_vorticity(f);
    for (int p = 0; p < f.size(); ++p)
      scene.spheres.push_back({f.position(p), static_cast<float>(style::particle_radius * f.sigma[p]), map(omega[p])});
  }
}

ColourMap particle_map(const WingSceneScales& scales) { return ColourMap::bright(0, scales.particle_vorticity); }

// A slim ellipsoid along x around the root chord of the first wing: 2.5 root chords long, a quarter of
// one thick; between the wings of a pair, beside the root (-y) of a single wing.
void add_body(Scene& scene, const AeroSnapshot& snapshot) {
  const WingSnapshot& w = snapshot.wings.front();
  const Grid g{w.corners, w.n_chord, w.n_span};
  const double root_chord = (g.at(w.n_chord, 0) - g.at(0, 0)).norm();
  const double a = 1.25 * root_chord, b = 0.25 * root_chord;
  const bool pair = snapshot.wings.size() > 1;
  const Vec3 centre = 0.5 * (g.at(0, 0) + g.at(w.n_chord, 0)) + Vec3(0.1 * root_chord, pair ? 0.0 : -b, 0);
  constexpr int kAround = 24, kAlong = 12;
  std::vector<Vec3> nodes;  // (kAlong+1) x (kAround+1), pole to pole
  for (int i = 0; i <= kAlong; ++i)
    for (int j = 0; j <= kAround; ++j) {
      const double u = M_PI * i / kAlong, v = 2 * M_PI * j / kAround;
      nodes.push_back(centre + Vec3(-a * std::cos(u), b * std::sin(u) * std::cos(v), b * std::sin(u) * std::sin(v)));
    }
  add_surface(scene, Grid{nodes, kAlong, kAround}, [](int, int, int, int) { return style::body; });
}

double semispan(const WingSnapshot& w) {
  const Grid g{w.corners, w.n_chord, w.n_span};
  return (g.at(0, w.n_span) - g.at(0, 0)).norm();
}

// An x, y, z triad ahead of the root and the freestream arrow ahead of the right wing's mid-span; returns
// their segments' ends and labels' anchors, which the camera frames too.
Framing add_annotations(Scene& scene, const AeroSnapshot& snapshot, const WingSceneOptions& options) {
  const std::size_t first_segment = scene.segments.size(), first_label = scene.labels.size();
  const WingSnapshot& w = snapshot.wings.front();
  const double s = semispan(w);
  const Vec3 root = w.corners.front();
  if (options.axes) {
    const Vec3 origin = root - Vec3(0.5 * s, 0, 0);
    const double length = 0.2 * s;
    const std::array<std::pair<Vec3, const char*>, 3> axes = {{{Vec3::UnitX(), "x"}, {Vec3::UnitY(), "y"}, {Vec3::UnitZ(), "z"}}};
    for (const auto& [axis, name] : axes) {
      add_arrow(scene, origin, origin + length * axis, style::annotation, 1.5f, Vec3::UnitX().cross(axis) + 0.5 * Vec3::UnitZ());
      scene.labels.push_back({origin + length * axis, name, style::annotation, {0, -2}});
    }
  }
  const double speed = options.freestream.norm();
  if (options.freestream_arrow && speed > 0) {
    const Vec3 direction = options.freestream / speed;
    const Vec3 start = root + Vec3(-1.0 * s, 0.5 * s, 0);
    add_arrow(scene, start, start + 0.4 * s * direction, style::freestream, style::arrow_px);
    scene.labels.push_back({start, format("U = %.3g m/s", speed), style::freestream, {0, -4}});
  }
  Framing f;
  for (std::size_t k = first_segment; k < scene.segments.size(); ++k) f.add(scene.segments[k].from), f.add(scene.segments[k].to);
  for (std::size_t k = first_label; k < scene.labels.size(); ++k) f.add(scene.labels[k].anchor);
  return f;
}

}  // namespace

namespace {

std::vector<LegendEntry> legend(const WingSceneOptions& options, const WingSceneScales& scales, bool structure,
                                bool particles) {
  using K = LegendEntry::Kind;
  std::vector<LegendEntry> entries;
  if (options.field == WingField::None) entries.push_back({K::Fill, "wing", style::plain_wing, 0, Marker::Disc});
  if (structure && options.veins) entries.push_back({K::Line, "veins", style::vein, style::vein_px, Marker::Disc});
  if (structure && options.nodes) entries.push_back({K::Point, "structural nodes", style::node, style::node_px, Marker::Disc});
  const ColourMap wake = ColourMap::diverging(scales.wake);
  if (options.wake) {
    const K kind = options.wake_style == WakeStyle::Lines ? K::Line : K::Fill;
    entries.push_back({kind, format("wake circulation −%.3g m²/s", scales.wake), wake(-scales.wake), style::wake_px,
                       Marker::Disc});
    entries.push_back({kind, format("wake circulation +%.3g m²/s", scales.wake), wake(scales.wake), style::wake_px,
                       Marker::Disc});
  }
  if (particles) {
    const ColourMap map = particle_map(scales);
    entries.push_back({K::Point, "particle |ω| 0", map(0), 6, Marker::Disc});
    entries.push_back({K::Point, format("particle |ω| %.3g 1/s", scales.particle_vorticity),
                       map(scales.particle_vorticity), 6, Marker::Disc});
  }
  if (options.body) entries.push_back({K::Fill, "body", style::body, 0, Marker::Disc});
  return entries;
}

}  // namespace

std::vector<double> field_values(const WingSnapshot& wing, WingField field) {
  switch (field) {
    case WingField::DeltaCp: return wing.delta_cp;
    case WingField::Circulation: return wing.circulation;
    case WingField::Deflection: {
      const std::size_t corners = static_cast<std::size_t>(wing.n_chord + 1) * (wing.n_span + 1);
      std::vector<double> mm(corners, 0.0);
      for (std::size_t k = 0; k < wing.deflection.size() && k < corners; ++k) mm[k] = 1e3 * wing.deflection[k];
      return mm;
    }
    case WingField::None: return {};
  }
  return {};
}

std::string field_title(WingField field) {
  switch (field) {
    case WingField::DeltaCp: return "ΔCp (lower − upper)";
    case WingField::Circulation: return "circulation Γ (m²/s)";
    case WingField::Deflection: return "deflection (mm)";
    case WingField::None: return "";
  }
  return "";
}

void WingSceneScaler::add(const AeroSnapshot& snapshot) {
  any_ = true;
  wake_magnitudes_.clear();
  wake_nodes_.clear();
  for (const WingSnapshot& w : snapshot.wings) {
    const std::vector<double> v = field_values(w, field_);
    field_values_.insert(field_values_.end(), v.begin(), v.end());
    for (double g : w.wake_circulation) wake_magnitudes_.push_back(std::abs(g));
    const Grid g{w.corners, w.n_chord, w.n_span};
    for (int i = 0; i <= w.n_chord; ++i)
      for (int j = 0; j <= w.n_span; ++j)
        if (i == 0 || i == w.n_chord || j == 0 || j == w.n_span) wings_.add(g.at(i, j));
    wake_nodes_.insert(wake_nodes_.end(), w.wake_nodes.begin(), w.wake_nodes.end());
  }
  const ParticleField& f = snapshot.particles;
  for (int p = 0; p < f.size(); ++p) wake_nodes_.push_back(f.position(p));
  if (has_images(snapshot))
    for (int p = 0; p < f.size(); ++p) wake_nodes_.emplace_back(f.x[p], -f.y[p], f.z[p]);
  particle_vorticity_ = core_vorticity(f);
}

WingSceneScales WingSceneScaler::scales() const {
  if (!any_) throw std::logic_error("WingSceneScaler::scales: no frame added");
  WingSceneScales s;
  s.framing = wings_;
  if (!wake_nodes_.empty()) {
    std::array<std::vector<double>, 3> axes;
    for (const Vec3& p : wake_nodes_)
      for (int a = 0; a < 3; ++a) axes[a].push_back(p[a]);
    Vec3 lo, hi;
    for (int a = 0; a < 3; ++a) lo[a] = quantile(axes[a], 0.25), hi[a] = quantile(axes[a], 0.75);
    for (const Vec3& p : wake_nodes_)
      if ((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all()) s.framing.add(p);
  }
  std::vector<double> field = field_values_, wake = wake_magnitudes_;
  if (!field.empty()) s.field = {quantile(field, 0.01), quantile(field, 0.99)};
  if (!wake.empty()) s.wake = quantile(wake, 0.99);
  if (!(s.wake > 0)) s.wake = 1;
  std::vector<double> omega = particle_vorticity_;
  if (!omega.empty()) s.particle_vorticity = quantile(omega, 0.98);
  if (!(s.particle_vorticity > 0)) s.particle_vorticity = 1;
  return s;
}

Scene wing_scene(const AeroSnapshot& snapshot, const WingSceneOptions& options, const WingSceneScales& scales) {
  if (snapshot.wings.empty()) throw std::invalid_argument("wing_scene: the snapshot has no wings");
  Scene scene;
  const ColourMap field_map = ColourMap::for_range(scales.field);
  const ColourMap wake_map = ColourMap::diverging(scales.wake);
  for (const WingSnapshot& w : snapshot.wings) add_wing(scene, w, options, field_map);
  for (const WingSnapshot& w : snapshot.wings) add_structure(scene, w, options);
  if (options.wake)
    for (const WingSnapshot& w : snapshot.wings) add_wake(scene, w, options, wake_map);
  const bool particles = options.particles && snapshot.particles.size() > 0;
  if (particles) add_particles(scene, snapshot, particle_map(scales));
  if (options.body) add_body(scene, snapshot);
  Framing framing = scales.framing;
  framing.add(add_annotations(scene, snapshot, options));

  if (options.field != WingField::None) scene.colour_bars.push_back(field_map.bar(field_title(options.field)));
  else if (particles) scene.colour_bars.push_back(particle_map(scales).bar("particle vorticity |ω| (1/s)"));
  const bool wake_bar = options.wake && (options.wake_style == WakeStyle::Surfaces || scene.colour_bars.empty());
  if (wake_bar) scene.colour_bars.push_back(wake_map.bar("wake circulation Γ (m²/s)"));
  scene.time = snapshot.time;
  Viewport viewport;
  if (options.panel) {
    Panel panel = *options.panel;
    panel.rows.push_back({"time (step)", format("%.4f s", snapshot.time) + " (" + std::to_string(snapshot.step) + ")"});
    const bool structure = std::any_of(snapshot.wings.begin(), snapshot.wings.end(),
                                       [](const WingSnapshot& w) { return w.structure != nullptr; });
    const std::vector<LegendEntry> entries = legend(options, scales, structure, particles);
    panel.legend.insert(panel.legend.end(), entries.begin(), entries.end());
    viewport.right = kViewShareBesidePanel;  // the panel takes the rest
    if (panel.plot) {
      const double strip = std::min(0.5, kPlotStripPx * ui_scale(options.width_px, options.height_px) / options.height_px);
      viewport.bottom = 1 - strip;
      scene.plot_area = Viewport{0, viewport.bottom, viewport.right, 1};
    }
    scene.panel = std::move(panel);
  }
  if (options.viewport) viewport = *options.viewport;
  const double aspect = static_cast<double>(options.width_px) / options.height_px;
  scene.camera = orbit_camera(options.camera, framing, aspect, viewport);
  return scene;
}

}  // namespace flapsim::scene
