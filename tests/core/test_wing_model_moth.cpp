// The shipped Manduca sexta model (assets/moth): the skin tiles the wing, the veins hold every free node
// and reach the root, the outline and the mass properties match Table 2 of Smith (1996), and the moth
// planform makes a sound aerodynamic lattice.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/case/input/wing_model_file.hpp"
#include "core/geometry/lattice.hpp"
#include "core/io/csv_table.hpp"
#include "core/io/shipped_data.hpp"
#include "core/model/mass_properties.hpp"
#include "core/model/skin_calibration.hpp"
#include "core/model/vein_network.hpp"

using namespace flapsim;

namespace {

const WingModel& moth() {
  static const WingModel model = load_wing_model(asset_path("moth/model.toml"));
  return model;
}

// A value of assets/moth/table2.csv (a copy of the paper's Table 2).
double table2(const std::string& quantity) {
  static const CsvTable table = CsvTable::read(asset_path("moth/table2.csv").string());
  for (std::size_t r = 0; r < table.rows(); ++r)
    if (table.text(r, "quantity") == quantity) return table.number(r, "value");
  ADD_FAILURE() << "no " << quantity << " in table2.csv";
  return NAN;
}

double relative_error(double value, double reference) { return std::abs(value - reference) / std::abs(reference); }

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

std::vector<Vec2> corners(const WingModel& m, const StructElement& e) {
  std::vector<Vec2> p;
  for (int k = 0; k < e.node_count(); ++k) p.push_back(m.nodes[e.nodes[k]].xy);
  return p;
}

double polygon_area(const std::vector<Vec2>& p) {
  double a = 0;
  for (std::size_t k = 0; k < p.size(); ++k) a += cross(p[k], p[(k + 1) % p.size()]);
  return 0.5 * a;
}

// Convex polygons overlap when no edge normal separates them by more than `tol` (touching does not count).
bool interiors_overlap(const std::vector<Vec2>& a, const std::vector<Vec2>& b, double tol) {
  for (const auto* poly : {&a, &b}) {
    for (std::size_t k = 0; k < poly->size(); ++k) {
      const Vec2 edge = (*poly)[(k + 1) % poly->size()] - (*poly)[k];
      const Vec2 axis = Vec2(edge.y(), -edge.x()).normalized();
      double lo_a = INFINITY, hi_a = -INFINITY, lo_b = INFINITY, hi_b = -INFINITY;
      for (const Vec2& p : a) lo_a = std::min(lo_a, p.dot(axis)), hi_a = std::max(hi_a, p.dot(axis));
      for (const Vec2& p : b) lo_b = std::min(lo_b, p.dot(axis)), hi_b = std::max(hi_b, p.dot(axis));
      if (std::min(hi_a, hi_b) - std::max(lo_a, lo_b) <= tol) return false;
    }
  }
  return true;
}

using Edge = std::pair<int, int>;
Edge edge(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

// Skin edges used by exactly one skin element: the outer boundary of the structural mesh.
std::map<Edge, int> boundary_edges(const WingModel& m) {
  std::map<Edge, int> uses;
  for (const auto& e : m.elements)
    if (!e.is_beam())
      for (int k = 0; k < e.node_count(); ++k) ++uses[edge(e.nodes[k], e.nodes[(k + 1) % e.node_count()])];
  std::map<Edge, int> boundary;
  for (const auto& [ed, n] : uses)
    if (n == 1) boundary[ed] = 1;
  return boundary;
}

}  // namespace

TEST(MothModel, LoadsWithTheDocumentedCounts) {
  const WingModel& m = moth();
  int clamped = 0, beams = 0, leading = 0, tris = 0, quads = 0;
  for (const auto& n : m.nodes) clamped += n.clamped;
  for (const auto& e : m.elements) {
    beams += e.is_beam();
    leading += e.is_beam() && m.beam_sections[e.section].vein_type == 1;
    tris += e.shape == ElementShape::Tri3;
    quads += e.shape == ElementShape::Quad4;
  }
  // Table 1 has 64 nodes; 14, 23 and 49 are dropped (assets/moth/README.md). Its 9 root nodes are clamped.
  EXPECT_EQ(m.nodes.size(), 61u);
  EXPECT_EQ(clamped, 9);
  for (int dropped : {14, 23, 49}) EXPECT_EQ(m.node_index(dropped), -1);
  EXPECT_EQ(beams, 60);
  EXPECT_EQ(leading, 13);  // costa 6, subcosta 4, radius 3
  EXPECT_EQ(tris, 63);
  EXPECT_EQ(quads, 14);
  EXPECT_EQ(m.out_of_plane_stiffness_factor, table2("corrugation_bending_stiffness_factor"));
}

TEST(MothModel, RootChordIsClampedAndFreeNodesAreNot) {
  for (const auto& n : moth().nodes) EXPECT_EQ(n.clamped, n.xy.y() == 0.0) << "node " << n.id;
}

TEST(MothModel, SkinTilesTheWingWithoutGapsOrOverlaps) {
  const WingModel& m = moth();
  // The boundary edges form one closed loop; its area equals the sum of the skin areas (no gap, no hole)...
  const auto boundary = boundary_edges(m);
  std::map<int, std::vector<int>> next;
  for (const auto& [ed, _] : boundary) next[ed.first].push_back(ed.second), next[ed.second].push_back(ed.first);
  for (const auto& [node, nb] : next) ASSERT_EQ(nb.size(), 2u) << "boundary not a simple loop at node " << m.nodes[node].id;
  std::vector<int> loop{next.begin()->first};
  for (int prev = -1, cur = loop[0];;) {
    const int nxt = next[cur][0] != prev ? next[cur][0] : next[cur][1];
    if (nxt == loop[0]) break;
    loop.push_back(nxt), prev = cur, cur = nxt;
  }
  ASSERT_EQ(loop.size(), boundary.size()) << "the boundary is more than one loop";
  std::vector<Vec2> outline;
  for (int i : loop) outline.push_back(m.nodes[i].xy);
  double skin_area = 0;
  for (const auto& e : m.elements)
    if (!e.is_beam()) {
      const double a = polygon_area(corners(m, e));
      EXPECT_GT(a, 0) << "element " << e.id << " is not counter-clockwise";
      skin_area += a;
    }
  const double enclosed = std::abs(polygon_area(outline));
  EXPECT_NEAR(skin_area, enclosed, 1e-12 * enclosed);
  // ... and no two skin elements overlap.
  const double tol = 1e-9 * m.span();
  for (std::size_t i = 0; i < m.elements.size(); ++i)
    for (std::size_t j = i + 1; j < m.elements.size(); ++j)
      if (!m.elements[i].is_beam() && !m.elements[j].is_beam()) {
        EXPECT_FALSE(interiors_overlap(corners(m, m.elements[i]), corners(m, m.elements[j]), tol))
            << "elements " << m.elements[i].id << " and " << m.elements[j].id << " overlap";
      }
  // The aerodynamic outline is that same boundary.
  EXPECT_NEAR(m.planform->area(), enclosed, 1e-12 * enclosed);
}

TEST(MothModel, VeinsRunAlongSkinEdges) {
  // The skin lies between the veins: every vein is an edge of a skin element.
  const WingModel& m = moth();
  std::set<Edge> skin_edges;
  for (const auto& e : m.elements)
    if (!e.is_beam())
      for (int k = 0; k < e.node_count(); ++k) skin_edges.insert(edge(e.nodes[k], e.nodes[(k + 1) % e.node_count()]));
  for (const auto& e : m.elements)
    if (e.is_beam()) {
      EXPECT_TRUE(skin_edges.count(edge(e.nodes[0], e.nodes[1]))) << "beam " << e.id;
    }
}

TEST(MothModel, EveryFreeNodeLiesOnAVeinConnectedToTheRoot) {
  // The paper's freedoms (w, theta_x, theta_y; membrane skin without out-of-plane stiffness) need both,
  // or the stiffness matrix is singular.
  const WingModel& m = moth();
  EXPECT_TRUE(free_nodes_off_veins(m).empty());
  EXPECT_TRUE(beams_detached_from_root(m).empty());
  // Each check sees a cut: without its vein R5 (33-7), margin node 7 lies on no vein...
  auto without = [&m](int n1, int n2) {
    WingModel cut = m;
    const int a = m.node_index(n1), b = m.node_index(n2);
    std::erase_if(cut.elements, [a, b](const StructElement& e) {
      return e.is_beam() && ((e.nodes[0] == a && e.nodes[1] == b) || (e.nodes[0] == b && e.nodes[1] == a));
    });
    EXPECT_EQ(cut.elements.size(), m.elements.size() - 1);
    return cut;
  };
  const WingModel no_r5 = without(33, 7);
  const auto off = free_nodes_off_veins(no_r5);
  ASSERT_EQ(off.size(), 1u);
  EXPECT_EQ(no_r5.nodes[off[0]].id, 7);
  // ... and without the hindwing anal stem (47-64), the veins 64-48 and 64-50 float free.
  const WingModel no_stem = without(47, 64);
  const auto detached = beams_detached_from_root(no_stem);
  ASSERT_EQ(detached.size(), 2u);
  for (int k : detached) EXPECT_EQ(no_stem.nodes[no_stem.elements[k].nodes[0]].id, 64);
}

TEST(MothModel, LeadingEdgeVeinsRunFromRootToTip) {
  // The costa (type 1) joins root node 1 to the tip node 6 along the leading edge.
  const WingModel& m = moth();
  std::map<int, std::vector<int>> costa;
  for (const auto& e : m.elements)
    if (e.is_beam() && e.note.rfind("C ", 0) == 0) {
      EXPECT_EQ(m.beam_sections[e.section].vein_type, 1);
      costa[e.nodes[0]].push_back(e.nodes[1]);
    }
  int node = m.node_index(1), steps = 0;
  double y = 0;
  while (costa.count(node) && steps < 100) {
    node = costa[node][0], ++steps;
    EXPECT_GT(m.nodes[node].xy.y(), y);  // spanwise outward at every step
    y = m.nodes[node].xy.y();
  }
  EXPECT_EQ(m.nodes[node].id, 6);
}

TEST(MothModel, OutlineMatchesTable2AreaAndRadius) {
  const Planform& p = *moth().planform;
  // Wing radius r_w = y of the tip node 6 (0.0561941 m) vs Table 2's 5.619e-2 m: 7e-5 apart (rounding).
  EXPECT_LT(relative_error(p.span(), table2("wing_radius")), 1e-4);
  // Area through the margin nodes: 9.8774e-4 m^2 vs Table 2's S = 9.828e-4 m^2, +0.50 %.
  EXPECT_LT(relative_error(p.area(), table2("wing_area")), 0.006);
}

TEST(MothModel, LatticeOnTheMothPlanform) {
  const Planform& p = *moth().planform;
  for (Spacing s : {Spacing::Uniform, Spacing::Cosine}) {
    for (int n : {6, 12, 24, 48}) {
      const Lattice lat = make_lattice(p, {n, 2 * n, s, s});
      // Straight panel edges between span stations cut across the outline's corners: a second-order area
      // error, within 4 % (6/n)^2 (measured: 2.7 % at 6 x 12 cosine, 3.4e-4 at 48 x 96 cosine).
      double sum = 0;
      for (double a : lat.areas) sum += a;
      EXPECT_LT(relative_error(sum, p.area()), 0.04 * std::pow(6.0 / n, 2)) << n << " x " << 2 * n;
      // Between two span stations the lattice's trailing edge is straight; where the outline has a concave
      // corner there (the steep hindwing margin at nodes 64 and 48 by the root, the notch at nodes 20 and 17)
      // it runs outside the outline, and a control point a quarter of a last panel ahead of it can too. Such
      // a control point must lie in that gap, and be one of few (measured: at most 1 in 72 at 6 x 12).
      int outside = 0;
      for (int i = 0; i < lat.n_chord; ++i)
        for (int j = 0; j < lat.n_span; ++j) {
          const int k = lat.panel(i, j);
          EXPECT_NEAR(lat.normals[k].norm(), 1.0, 1e-14);
          EXPECT_GT(lat.normals[k].z(), 0.999);
          const Vec3& c = lat.control_points[k];
          ASSERT_TRUE(c.y() > 0 && c.y() < p.span()) << "panel " << k;
          if (p.contains(c.head<2>())) continue;
          ++outside;
          const double lattice_te = 0.5 * (lat.corners[lat.node(lat.n_chord, j)].x() + lat.corners[lat.node(lat.n_chord, j + 1)].x());
          EXPECT_GT(c.x(), p.trailing_edge_x(c.y())) << "panel " << k << " is outside, but not behind the trailing edge";
          EXPECT_LT(c.x(), lattice_te) << "panel " << k;
        }
      EXPECT_LE(outside, std::max(1, lat.panels() / 50)) << n << " x " << 2 * n;
    }
  }
}

TEST(MothModel, MassPropertiesMatchTable2) {
  // Smith (1996) Table 2: M_w = 39.743 mg, cg = 2.36e-2 m, r_g = 2.696e-2 m; within 1 %.
  const MassProperties p = mass_properties(moth());
  EXPECT_LT(relative_error(p.mass, table2("wing_mass")), 0.01) << p.mass;
  EXPECT_LT(relative_error(p.centre_of_mass_y, table2("center_of_mass_radius")), 0.01) << p.centre_of_mass_y;
  EXPECT_LT(relative_error(p.radius_of_gyration, table2("radius_of_gyration")), 0.01) << p.radius_of_gyration;
  // The veins keep Table 2's sections: their mass is a small, fixed share.
  EXPECT_GT(p.vein_mass, 0.05 * p.mass);
  EXPECT_LT(p.vein_mass, 0.15 * p.mass);
}

TEST(MothModel, ShippedSkinProfileIsTheCalibrationResult) {
  // Reproducibility of sections.toml: recalibrating to Table 2 gives the shipped knot thicknesses (to the
  // 0.001 um they are written with). After a mesh edit, this test prints the new values.
  const WingModel& m = moth();
  const SkinSection& skin = m.skin_sections.at(0);
  const MassTargets targets{table2("wing_mass"), table2("center_of_mass_radius"), table2("radius_of_gyration")};
  const auto t = calibrate_skin_profile(m, 0, skin.profile_fraction, targets);
  ASSERT_EQ(t.size(), skin.profile_thickness.size());
  for (std::size_t k = 0; k < t.size(); ++k)
    EXPECT_NEAR(skin.profile_thickness[k], t[k], 0.0005e-6) << "knot " << skin.profile_fraction[k] << ": " << t[k] * 1e6 << " um";
}
