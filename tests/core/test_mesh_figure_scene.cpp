// The wing model figure's draw data, without GL: counts equal the model's elements and the lattice's
// panels, bounds equal the planform's, colours follow the vein type and the node's fixity.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "core/common/errors.hpp"
#include "core/geometry/lattice.hpp"
#include "core/scene/mesh_figure.hpp"
#include "tests/support/handmade_wing_model.hpp"

using namespace flapsim;
using namespace flapsim::scene;
using flapsim::test_support::HandmadeWingCounts;
using flapsim::test_support::handmade_wing_model;

namespace {

int count_segments(const Scene& s, const Colour& colour) {
  return static_cast<int>(std::count_if(s.segments.begin(), s.segments.end(),
                                        [&](const Segment& g) { return g.colour == colour; }));
}

void expect_bounds(const Bounds& b, double x0, double y0, double x1, double y1) {
  ASSERT_FALSE(b.empty());
  EXPECT_DOUBLE_EQ(b.lo.x(), x0);
  EXPECT_DOUBLE_EQ(b.lo.y(), y0);
  EXPECT_DOUBLE_EQ(b.hi.x(), x1);
  EXPECT_DOUBLE_EQ(b.hi.y(), y1);
  EXPECT_DOUBLE_EQ(b.lo.z(), 0.0);
  EXPECT_DOUBLE_EQ(b.hi.z(), 0.0);
}

}  // namespace

TEST(MeshFigureScene, StructureCountsEqualTheModelsElementsAndNodes) {
  using C = HandmadeWingCounts;
  const WingModel model = handmade_wing_model();
  Scene s;
  add_structure(s, model, Vec3::Zero());
  EXPECT_EQ(s.triangle_count(), std::size_t(2 * C::quads + C::triangles));
  const int outline_edges = static_cast<int>(model.planform->outline().size());
  EXPECT_EQ(static_cast<int>(s.segments.size()), C::beams + outline_edges);
  EXPECT_EQ(static_cast<int>(s.points.size()), C::nodes);
}

TEST(MeshFigureScene, VeinsAreColouredByTypeAndClampedNodesStandOut) {
  using C = HandmadeWingCounts;
  const WingModel model = handmade_wing_model();
  Scene s;
  add_structure(s, model, Vec3::Zero());
  EXPECT_EQ(count_segments(s, mesh_style::leading_edge_vein), C::leading_edge_beams);
  EXPECT_EQ(count_segments(s, mesh_style::other_vein), C::beams - C::leading_edge_beams);
  for (const Segment& g : s.segments)
    if (g.colour == mesh_style::leading_edge_vein) {  // the leading edge is x = 0 on the rectangle
      EXPECT_DOUBLE_EQ(g.from.x(), 0.0);
      EXPECT_DOUBLE_EQ(g.to.x(), 0.0);
    }
  int clamped = 0;
  for (const Point& p : s.points) {
    const bool at_root = p.position.y() == 0.0;
    EXPECT_EQ(p.marker == Marker::Square, at_root);
    EXPECT_EQ(p.colour == mesh_style::clamped_node, at_root);
    clamped += at_root ? 1 : 0;
  }
  EXPECT_EQ(clamped, C::clamped);
  EXPECT_NE(mesh_style::leading_edge_vein, mesh_style::other_vein);
}

TEST(MeshFigureScene, StructureBoundsAreThePlanformsAndFollowTheOffset) {
  using C = HandmadeWingCounts;
  const WingModel model = handmade_wing_model();
  Scene s;
  add_structure(s, model, Vec3(0.1, -0.2, 0));
  expect_bounds(triangle_bounds(s), 0.1, -0.2, 0.1 + C::chord, -0.2 + C::span);
  expect_bounds(segment_bounds(s), 0.1, -0.2, 0.1 + C::chord, -0.2 + C::span);
}

TEST(MeshFigureScene, LatticeCountsEqualThePanels) {
  const Lattice lat = make_lattice(Planform::rectangle(0.05, 0.02), {3, 7});
  Scene s;
  add_lattice(s, lat, Vec3::Zero());
  EXPECT_EQ(s.triangle_count(), std::size_t(2 * 21));
  EXPECT_EQ(s.segments.size(), std::size_t(3 * 8 + 7 * 4));  // n_chord (n_span + 1) + n_span (n_chord + 1)
  EXPECT_EQ(s.points.size(), std::size_t(21));
  EXPECT_EQ(count_segments(s, mesh_style::panel_edge), 52);
  expect_bounds(triangle_bounds(s), 0, 0, 0.02, 0.05);
  // Control points at three-quarter chord of each panel: x = (i + 3/4) c / 3.
  std::set<double> x;
  for (const Point& p : s.points) x.insert(p.position.x());
  ASSERT_EQ(x.size(), 3u);
  auto it = x.begin();
  for (int i = 0; i < 3; ++i, ++it) EXPECT_NEAR(*it, (i + 0.75) * 0.02 / 3, 1e-15);
}

TEST(MeshFigureScene, FigurePutsTheLatticeBelowTheStructureWithoutOverlap) {
  const WingModel model = handmade_wing_model();
  const Lattice lat = make_lattice(*model.planform, {4, 8});
  const Scene s = mesh_figure_scene(model, lat, std::nullopt);
  Bounds structure, lattice;
  for (const Vertex& v : s.triangles) (v.colour == mesh_style::skin ? structure : lattice).add(v.position);
  EXPECT_GT(lattice.lo.x(), structure.hi.x());                    // further aft: lower in the image
  EXPECT_DOUBLE_EQ(lattice.size().x(), structure.size().x());     // the same planform, same scale
  EXPECT_DOUBLE_EQ(lattice.lo.y(), structure.lo.y());
  // The camera looks down -z with x down the image and y to the right, and sees everything.
  EXPECT_EQ(s.camera.projection, Projection::Orthographic);
  EXPECT_TRUE((s.camera.target - s.camera.eye).normalized().isApprox(Vec3(0, 0, -1)));
  EXPECT_TRUE(s.camera.up.isApprox(Vec3(-1, 0, 0)));
  const Bounds all = scene_bounds(s);
  EXPECT_GE(s.camera.visible_extent.x(), all.size().y());
  EXPECT_GE(s.camera.visible_extent.y(), all.size().x());
  ASSERT_TRUE(s.panel.has_value());
  EXPECT_EQ(s.panel->legend.size(), 8u);
}

TEST(MeshFigureScene, PanelRowsGiveTheModelsFigures) {
  const WingModel model = handmade_wing_model();
  const Lattice lat = make_lattice(*model.planform, {4, 8});
  const auto rows = mesh_figure_rows(model, lat, 3.974e-5);
  auto value = [&](const std::string& name) {
    for (const auto& [n, v] : rows)
      if (n == name) return v;
    return std::string("(missing)");
  };
  EXPECT_EQ(value("nodes"), "15 (3 clamped)");
  EXPECT_EQ(value("beam elements"), "20");
  EXPECT_EQ(value("skin elements"), "9 (7 quad, 2 tri)");
  EXPECT_EQ(value("dof"), "36 (3 per free node)");  // 12 free nodes x (w, theta_x, theta_y)
  EXPECT_EQ(value("planform area"), "1000.0 mm\u00b2");
  EXPECT_EQ(value("wing radius"), "50.00 mm");
  EXPECT_EQ(value("mass"), "39.74 mg");
  EXPECT_EQ(value("lattice"), "4 x 8 panels");
  EXPECT_EQ(mesh_figure_rows(model, lat, std::nullopt)[6].second, "not computed");
}

TEST(MeshFigureScene, BeamWithAnUnknownSectionIsAnInputError) {
  WingModel model = handmade_wing_model();
  model.elements.front().section = 7;
  Scene s;
  EXPECT_THROW(add_structure(s, model, Vec3::Zero()), InputError);
}
