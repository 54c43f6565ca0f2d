#include "core/scene/mesh_figure.hpp"

#include <cstdio>

#include "core/common/errors.hpp"

namespace flapsim::scene {
namespace {

Vec3 at(const Vec2& xy, const Vec3& offset) { return Vec3(xy.x(), xy.y(), 0.0) + offset; }

const BeamSection& beam_section(const WingModel& model, const StructElement& e) {
  if (e.section < 0 || e.section >= static_cast<int>(model.beam_sections.size()))
    throw InputError(model.source.string(), e.source_line,
                     "element " + std::to_string(e.id) + " names beam section " + std::to_string(e.section) +
                         ", which the model does not have");
  return model.beam_sections[e.section];
}

std::string format(const char* fmt, double value) {
  char text[64];
  std::snprintf(text, sizeof text, fmt, value);
  return text;
}

// An arrow from `from` to `to` with a head of two short segments, and its name at the tip.
void add_named_arrow(Scene& scene, const Vec3& from, const Vec3& to, const std::string& name, const Vec2& name_offset_px) {
  add_arrow(scene, from, to, mesh_style::annotation, 1.5f);
  scene.labels.push_back({to, name, mesh_style::annotation, name_offset_px});
}

// A horizontal (spanwise) bar of `length` starting at `start`, with end ticks and its length above it.
void add_scale_bar(Scene& scene, const Vec3& start, double length, const std::string& text) {
  const Vec3 end = start + Vec3(0, length, 0);
  const Vec3 tick(0.08 * length, 0, 0);
  scene.segments.push_back({start, end, mesh_style::annotation, 2.0f});
  scene.segments.push_back({start - tick, start + tick, mesh_style::annotation, 1.5f});
  scene.segments.push_back({end - tick, end + tick, mesh_style::annotation, 1.5f});
  scene.labels.push_back({0.5 * (start + end) - tick, text, mesh_style::annotation, {0, -2}});
}

std::vector<LegendEntry> mesh_legend() {
  using K = LegendEntry::Kind;
  using namespace mesh_style;
  return {
      {K::Fill, "skin element", skin, 0, Marker::Disc},
      {K::Line, "leading-edge vein (type 1)", leading_edge_vein, leading_edge_vein_px, Marker::Disc},
      {K::Line, "other vein (type 2)", other_vein, other_vein_px, Marker::Disc},
      {K::Point, "free node (3 dof)", free_node, free_node_px, Marker::Disc},
      {K::Point, "clamped root node", clamped_node, clamped_node_px, Marker::Square},
      {K::Line, "planform outline", outline, outline_px, Marker::Disc},
      {K::Fill, "lattice panel", panel_fill, 0, Marker::Disc},
      {K::Point, "control point (3/4 chord)", control_point, control_point_px, Marker::Disc},
  };
}

}  // namespace

void add_structure(Scene& scene, const WingModel& model, const Vec3& offset) {
  using namespace mesh_style;
  for (const StructElement& e : model.elements) {
    if (e.shape == ElementShape::Beam2) continue;
    const Vec3 a = at(model.nodes[e.nodes[0]].xy, offset), b = at(model.nodes[e.nodes[1]].xy, offset),
               c = at(model.nodes[e.nodes[2]].xy, offset);
    if (e.shape == ElementShape::Tri3)
      add_triangle(scene, a, b, c, skin);
    else
      add_quad(scene, a, b, c, at(model.nodes[e.nodes[3]].xy, offset), skin);
  }
  const auto& outline_points = model.planform ? model.planform->outline() : std::vector<Vec2>{};
  for (std::size_t k = 0; k < outline_points.size(); ++k)
    scene.segments.push_back({at(outline_points[k], offset), at(outline_points[(k + 1) % outline_points.size()], offset),
                              outline, outline_px});
  for (const StructElement& e : model.elements) {
    if (e.shape != ElementShape::Beam2) continue;
    const bool leading_edge = beam_section(model, e).vein_type == 1;
    scene.segments.push_back({at(model.nodes[e.nodes[0]].xy, offset), at(model.nodes[e.nodes[1]].xy, offset),
                              leading_edge ? leading_edge_vein : other_vein,
                              leading_edge ? leading_edge_vein_px : other_vein_px});
  }
  for (const StructNode& n : model.nodes)
    scene.points.push_back({at(n.xy, offset), n.clamped ? clamped_node : free_node,
                            n.clamped ? clamped_node_px : free_node_px, n.clamped ? Marker::Square : Marker::Disc});
}

void add_lattice(Scene& scene, const Lattice& lattice, const Vec3& offset) {
  using namespace mesh_style;
  auto corner = [&](int i, int j) { return Vec3(lattice.corners[lattice.node(i, j)] + offset); };
  for (int i = 0; i < lattice.n_chord; ++i)
    for (int j = 0; j < lattice.n_span; ++j)
      add_quad(scene, corner(i, j), corner(i + 1, j), corner(i + 1, j + 1), corner(i, j + 1), panel_fill);
  for (int j = 0; j <= lattice.n_span; ++j)
    for (int i = 0; i < lattice.n_chord; ++i)
      scene.segments.push_back({corner(i, j), corner(i + 1, j), panel_edge, panel_edge_px});
  for (int i = 0; i <= lattice.n_chord; ++i)
    for (int j = 0; j < lattice.n_span; ++j)
      scene.segments.push_back({corner(i, j), corner(i, j + 1), panel_edge, panel_edge_px});
  for (const Vec3& p : lattice.control_points) scene.points.push_back({p + offset, control_point, control_point_px, Marker::Disc});
}

std::vector<std::pair<std::string, std::string>> mesh_figure_rows(const WingModel& model, const Lattice& lattice,
                                                                  std::optional<double> mass_kg) {
  int clamped = 0, beams = 0, quads = 0, triangles = 0;
  for (const StructNode& n : model.nodes) clamped += n.clamped ? 1 : 0;
  for (const StructElement& e : model.elements) {
    beams += e.shape == ElementShape::Beam2 ? 1 : 0;
    quads += e.shape == ElementShape::Quad4 ? 1 : 0;
    triangles += e.shape == ElementShape::Tri3 ? 1 : 0;
  }
  const int free_nodes = static_cast<int>(model.nodes.size()) - clamped;
  const std::string n = std::to_string(model.nodes.size());
  return {
      {"nodes", n + " (" + std::to_string(clamped) + " clamped)"},
      {"beam elements", std::to_string(beams)},
      {"skin elements", std::to_string(quads + triangles) + " (" + std::to_string(quads) + " quad, " +
                            std::to_string(triangles) + " tri)"},
      {"dof", std::to_string(3 * free_nodes) + " (3 per free node)"},
      {"planform area", model.planform ? format("%.1f mm\u00b2", model.planform->area() * 1e6) : "no outline"},
      {"wing radius", format("%.2f mm", model.span() * 1e3)},
      {"mass", mass_kg ? format("%.2f mg", *mass_kg * 1e6) : "not computed"},
      {"lattice", std::to_string(lattice.n_chord) + " x " + std::to_string(lattice.n_span) + " panels"},
  };
}

Scene mesh_figure_scene(const WingModel& model, const Lattice& lattice, std::optional<double> mass_kg) {
  Scene scene;
  add_structure(scene, model, Vec3::Zero());
  const Bounds structure = scene_bounds(scene);
  Bounds lattice_only;
  for (const Vec3& c : lattice.corners) lattice_only.add(c);
  const double chord = structure.size().x(), span = structure.size().y();
  const double gap = 0.3 * chord;  // room for the lattice's title
  const Vec3 lattice_offset(structure.hi.x() + gap - lattice_only.lo.x(), 0, 0);
  add_lattice(scene, lattice, lattice_offset);

  const double mid_span = structure.centre().y();
  scene.labels.push_back({Vec3(structure.lo.x(), mid_span, 0), "structural model", mesh_style::annotation, {0, -8}});
  scene.labels.push_back({Vec3(lattice_offset.x() + lattice_only.lo.x(), mid_span, 0), "aerodynamic lattice",
                          mesh_style::annotation, {0, -8}});
  const double arrow = 0.1 * span;
  const Vec3 axes_origin(structure.lo.x(), structure.lo.y() - 2.0 * arrow, 0);
  add_named_arrow(scene, axes_origin, axes_origin + Vec3(arrow, 0, 0), "x", {0, 16});
  add_named_arrow(scene, axes_origin, axes_origin + Vec3(0, arrow, 0), "y", {0, 16});
  const double bar = 0.01;  // 10 mm
  add_scale_bar(scene, Vec3(lattice_offset.x() + lattice_only.hi.x() + 0.6 * gap, structure.hi.y() - bar, 0), bar,
                "10 mm");

  const Bounds all = scene_bounds(scene);
  scene.camera.projection = Projection::Orthographic;
  scene.camera.target = all.centre();
  scene.camera.eye = all.centre() + Vec3(0, 0, 1);
  scene.camera.up = Vec3(-1, 0, 0);  // x (aft) down the image, y (span) to the right
  scene.camera.visible_extent = Vec2(1.08 * all.size().y(), 1.08 * all.size().x() + 0.1 * chord);
  scene.camera.viewport = {0.0, 0.0, 0.56, 1.0};  // the panel takes the rest
  scene.panel = Panel{"Wing model: " + model.name, mesh_figure_rows(model, lattice, mass_kg), mesh_legend(), std::nullopt};
  return scene;
}

}  // namespace flapsim::scene
