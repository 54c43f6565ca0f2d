// load_wing_model on a small valid model, and one bad file at a time: each must stop with one line naming
// the file, the line and the problem.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <unistd.h>

#include "core/case/input/wing_model_file.hpp"
#include "core/common/errors.hpp"
#include "core/structure/modal_analysis.hpp"
#include "tests/core/test_structure_models.hpp"

using namespace flapsim;
namespace fs = std::filesystem;

namespace {

// A 10 mm x 20 mm wing: root chord 1-2 clamped, three veins round a quad of skin. Line numbers of each file
// are the comments' (the tests below rely on them).
const std::map<std::string, std::string> kValidModel = {
    {"model.toml",
     "name = \"test wing\"\n"            // 1
     "nodes = \"nodes.csv\"\n"           // 2
     "elements = \"elements.csv\"\n"     // 3
     "sections = \"sections.toml\"\n"    // 4
     "materials = \"materials.toml\"\n"  // 5
     "outline = \"outline.csv\"\n"},     // 6
    {"materials.toml",
     "[cuticle]\n"               // 1
     "E1_Pa = 1e10\n"            // 2
     "E2_Pa = 1e10\n"            // 3
     "nu12 = 0.3\n"              // 4
     "G12_Pa = 3.8e9\n"          // 5
     "density_kg_m3 = 1200\n"},  // 6
    {"sections.toml",
     "[beam.vein]\n"               // 1
     "material = \"cuticle\"\n"    // 2
     "vein_type = 2\n"             // 3
     "inner_radius_m = 60e-6\n"    // 4
     "outer_radius_m = 70e-6\n"    // 5
     "\n"                          // 6
     "[skin.membrane]\n"           // 7
     "material = \"cuticle\"\n"    // 8
     "thickness_root_m = 55e-6\n"  // 9
     "thickness_tip_m = 33e-6\n"},  // 10
    {"nodes.csv",
     "id,x_m,y_m,clamped\n"  // 1
     "1,0.0,0.0,1\n"         // 2
     "2,0.01,0.0,1\n"        // 3
     "3,0.0,0.02,0\n"        // 4
     "4,0.01,0.02,0\n"},     // 5
    {"elements.csv",
     "id,shape,n1,n2,n3,n4,section\n"  // 1
     "1,beam,1,3,,,vein\n"             // 2
     "2,beam,2,4,,,vein\n"             // 3
     "3,beam,3,4,,,vein\n"             // 4
     "4,quad,1,2,4,3,membrane\n"},     // 5
    {"outline.csv",
     "x_m,y_m\n"
     "0,0\n"
     "0.01,0\n"
     "0.01,0.02\n"
     "0,0.02\n"},
};

class WingModelLoader : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("flapsim_wing_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::create_directories(dir_);
    for (const auto& [name, text] : kValidModel) write(name, text);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write(const std::string& name, const std::string& text) const { std::ofstream(dir_ / name) << text; }
  // Replaces line `line` (1-based) of a file of the valid model.
  void replace_line(const std::string& name, int line, const std::string& text) const {
    std::string all = kValidModel.at(name), out;
    int n = 1;
    for (std::size_t start = 0; start < all.size(); ++n) {
      const std::size_t end = all.find('\n', start);
      out += (n == line ? text : all.substr(start, end - start)) + "\n";
      start = end + 1;
    }
    write(name, out);
  }
  void append(const std::string& name, const std::string& text) const { write(name, kValidModel.at(name) + text); }
  WingModel load() const { return load_wing_model(dir_ / "model.toml"); }

  // The load fails with one line "<dir>/<file>:<line>: ..." (no ":<line>" when line is 0) holding `problem`.
  void expect_error(const std::string& file, int line, const std::string& problem) const {
    try {
      load();
      ADD_FAILURE() << "no error; expected " << file << ":" << line << ": " << problem;
    } catch (const InputError& e) {
      const std::string message = e.what();
      const std::string where = (dir_ / file).string() + (line > 0 ? ":" + std::to_string(line) : "") + ": ";
      EXPECT_EQ(message.rfind(where, 0), 0u) << message << "\n  expected to start with " << where;
      EXPECT_NE(message.find(problem), std::string::npos) << message << "\n  expected to hold: " << problem;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }

  fs::path dir_;
};

}  // namespace

TEST_F(WingModelLoader, LoadsTheValidModel) {
  const WingModel m = load();
  EXPECT_EQ(m.name, "test wing");
  ASSERT_EQ(m.nodes.size(), 4u);
  ASSERT_EQ(m.elements.size(), 4u);
  EXPECT_TRUE(m.nodes[0].clamped && m.nodes[1].clamped && !m.nodes[2].clamped);
  EXPECT_EQ(m.nodes[3].source_line, 5);
  EXPECT_EQ(m.node_index(3), 2);
  EXPECT_EQ(m.elements[3].shape, ElementShape::Quad4);
  EXPECT_EQ(m.elements[3].source_line, 5);
  EXPECT_EQ(m.out_of_plane_stiffness_factor, 1.0);  // not given: no stiffening
  EXPECT_EQ(m.skin, SkinModel::Membrane);          // not given: the paper's
  EXPECT_TRUE(m.stiffness_zones.empty());
  EXPECT_FALSE(m.nodes[0].root_spring.has_value());
  // Tube r_i = 60 um, r_o = 70 um: A = pi (r_o^2 - r_i^2), J = pi/2 (r_o^4 - r_i^4), I = J / 2.
  const BeamSection& vein = m.beam_sections.at(0);
  EXPECT_NEAR(vein.area, M_PI * (49e-10 - 36e-10), 1e-22);
  EXPECT_NEAR(vein.J, M_PI / 2 * (2401e-20 - 1296e-20), 1e-30);
  EXPECT_NEAR(vein.I_bend, vein.J / 2, 1e-30);
  EXPECT_EQ(m.materials.at(vein.material).density, 1200.0);
  const SkinSection& skin = m.skin_sections.at(0);
  EXPECT_DOUBLE_EQ(skin.thickness(0.01, m.span()), 44e-6);  // half span: (55 + 33) / 2 um
  EXPECT_DOUBLE_EQ(m.planform->area(), 0.01 * 0.02);
}

TEST_F(WingModelLoader, StoresSkinNodesCounterClockwise) {
  replace_line("elements.csv", 5, "4,quad,1,3,4,2,membrane");  // clockwise in the file
  const WingModel m = load();
  const auto& e = m.elements[3];
  const std::array<int, 4> ccw{m.node_index(1), m.node_index(2), m.node_index(4), m.node_index(3)};
  EXPECT_EQ(e.nodes, ccw);
}

TEST_F(WingModelLoader, ReadsSectionConstantsAndProfiles) {
  write("sections.toml",
        "[beam.vein]\nmaterial = \"cuticle\"\nvein_type = 1\narea_m2 = 1.225e-8\npolar_moment_m4 = 8.625e-17\n"
        "[skin.membrane]\nmaterial = \"cuticle\"\nprofile_span_fraction = [0.0, 0.5, 1.0]\n"
        "profile_thickness_m = [20e-6, 40e-6, 10e-6]\n");
  append("model.toml", "out_of_plane_stiffness_factor = 300\nskin = \"plate\"\n");
  const WingModel m = load();
  EXPECT_EQ(m.beam_sections[0].vein_type, 1);
  EXPECT_EQ(m.beam_sections[0].area, 1.225e-8);
  EXPECT_EQ(m.beam_sections[0].I_bend, 0.5 * 8.625e-17);  // round section: half the polar moment
  EXPECT_EQ(m.out_of_plane_stiffness_factor, 300.0);
  EXPECT_EQ(m.skin, SkinModel::Plate);
  const SkinSection& s = m.skin_sections[0];
  const double span = m.span();
  EXPECT_DOUBLE_EQ(s.thickness(0.25 * span, span), 30e-6);
  EXPECT_DOUBLE_EQ(s.thickness(0.75 * span, span), 25e-6);
  EXPECT_EQ(s.thickness_root, 20e-6);
  EXPECT_EQ(s.thickness_tip, 10e-6);
}

TEST_F(WingModelLoader, MissingModelFile) {
  fs::remove(dir_ / "model.toml");
  expect_error("model.toml", 0, "no such file");
}

TEST_F(WingModelLoader, MissingNamedFile) {
  replace_line("model.toml", 2, "nodes = \"absent.csv\"");
  expect_error("absent.csv", 0, "no such file");
}

TEST_F(WingModelLoader, MissingKey) {
  replace_line("model.toml", 2, "");
  expect_error("model.toml", 1, "nodes: missing");
}

TEST_F(WingModelLoader, TomlSyntaxError) {
  replace_line("sections.toml", 3, "vein_type = ");
  expect_error("sections.toml", 3, "");
}

TEST_F(WingModelLoader, UnknownKey) {
  replace_line("sections.toml", 4, "inner_radius = 60e-6");
  expect_error("sections.toml", 4, "[beam.vein] unknown key 'inner_radius' (did you mean 'inner_radius_m'?)");
}

TEST_F(WingModelLoader, UnknownNodeInElement) {
  replace_line("elements.csv", 3, "2,beam,2,99,,,vein");
  expect_error("elements.csv", 3, "node 99 is not defined in");
}

TEST_F(WingModelLoader, DuplicateNodeId) {
  replace_line("nodes.csv", 5, "3,0.01,0.02,0");
  expect_error("nodes.csv", 5, "duplicate node id 3 (first on line 4)");
}

TEST_F(WingModelLoader, DuplicateElementId) {
  replace_line("elements.csv", 4, "2,beam,3,4,,,vein");
  expect_error("elements.csv", 4, "duplicate element id 2 (first on line 3)");
}

TEST_F(WingModelLoader, NonNumericCoordinate) {
  replace_line("nodes.csv", 4, "3,abc,0.02,0");
  expect_error("nodes.csv", 4, "column 'x_m': expected a number, got 'abc'");
}

TEST_F(WingModelLoader, NonNumericNodeOfElement) {
  replace_line("elements.csv", 2, "1,beam,1,three,,,vein");
  expect_error("elements.csv", 2, "column 'n2': expected an integer in [0, 999999999], got 'three'");
}

TEST_F(WingModelLoader, BadClampedFlag) {
  replace_line("nodes.csv", 2, "1,0.0,0.0,yes");
  expect_error("nodes.csv", 2, "column 'clamped': expected 0 or 1");
}

TEST_F(WingModelLoader, UnknownShape) {
  replace_line("elements.csv", 5, "4,hex,1,2,4,3,membrane");
  expect_error("elements.csv", 5, "expected beam, tri or quad, got 'hex'");
}

TEST_F(WingModelLoader, RepeatedNodeInElement) {
  replace_line("elements.csv", 5, "4,quad,1,2,4,1,membrane");
  expect_error("elements.csv", 5, "node 1 appears twice in element 4");
}

TEST_F(WingModelLoader, TooManyNodesForTheShape) {
  replace_line("elements.csv", 5, "4,tri,1,2,4,3,membrane");
  expect_error("elements.csv", 5, "a tri has 3 nodes (n1..n3), column 'n4' must be empty");
}

TEST_F(WingModelLoader, TooFewNodesForTheShape) {
  replace_line("elements.csv", 5, "4,quad,1,2,4,,membrane");
  expect_error("elements.csv", 5, "a quad has 4 nodes (n1..n4), column 'n4' is empty");
}

TEST_F(WingModelLoader, UnknownSection) {
  replace_line("elements.csv", 2, "1,beam,1,3,,,tube");
  expect_error("elements.csv", 2, "unknown section 'tube'");
}

TEST_F(WingModelLoader, SectionOfTheWrongKind) {
  replace_line("elements.csv", 2, "1,beam,1,3,,,membrane");
  expect_error("elements.csv", 2, "section 'membrane' is a skin section");
}

TEST_F(WingModelLoader, UnknownMaterial) {
  replace_line("sections.toml", 2, "material = \"chitin\"");
  expect_error("sections.toml", 2, "[beam.vein] material: unknown material 'chitin'");
}

TEST_F(WingModelLoader, ZeroLengthBeam) {
  append("nodes.csv", "5,0.01,0.02,0\n");           // line 6: on top of node 4
  append("elements.csv", "5,beam,4,5,,,vein\n");   // line 6
  expect_error("elements.csv", 6, "beam 5 has zero length");
}

TEST_F(WingModelLoader, ZeroAreaSkin) {
  append("nodes.csv", "5,0.005,0.0,1\n");              // line 6: on the root chord between 1 and 2
  append("elements.csv", "5,tri,1,5,2,,membrane\n");  // line 6: all three on y = 0
  expect_error("elements.csv", 6, "skin element 5 has zero area");
}

TEST_F(WingModelLoader, NonConvexQuad) {
  replace_line("nodes.csv", 4, "3,0.008,0.004,0");  // node 3 pulled inside the quad 1-2-4-3
  expect_error("elements.csv", 5, "quad 4 is not convex");
}

TEST_F(WingModelLoader, ZeroThickness) {
  replace_line("sections.toml", 9, "thickness_root_m = 0");
  expect_error("sections.toml", 9, "[skin.membrane] thickness_root_m: expected a number in [1e-12, 1] (m), got 0");
}

TEST_F(WingModelLoader, NegativeProfileThickness) {
  write("sections.toml", "[beam.vein]\nmaterial = \"cuticle\"\nvein_type = 2\ninner_radius_m = 60e-6\n"
                         "outer_radius_m = 70e-6\n\n[skin.membrane]\nmaterial = \"cuticle\"\n"
                         "profile_span_fraction = [0.0, 1.0]\nprofile_thickness_m = [30e-6, -1e-6]\n");
  expect_error("sections.toml", 10, "profile_thickness_m: expected thicknesses in [1e-12, 1] m, got -1e-06");
}

TEST_F(WingModelLoader, ProfileKnotsOutOfOrder) {
  write("sections.toml", "[beam.vein]\nmaterial = \"cuticle\"\nvein_type = 2\ninner_radius_m = 60e-6\n"
                         "outer_radius_m = 70e-6\n\n[skin.membrane]\nmaterial = \"cuticle\"\n"
                         "profile_span_fraction = [0.0, 0.6, 0.4, 1.0]\nprofile_thickness_m = [3e-5, 3e-5, 3e-5, 3e-5]\n");
  expect_error("sections.toml", 9, "expected increasing knots");
}

TEST_F(WingModelLoader, NegativeRadius) {
  replace_line("sections.toml", 5, "outer_radius_m = -70e-6");
  expect_error("sections.toml", 5, "[beam.vein] outer_radius_m: expected a number in [0, 1] (m), got -7e-05");
}

TEST_F(WingModelLoader, InnerRadiusBeyondOuter) {
  replace_line("sections.toml", 4, "inner_radius_m = 80e-6");
  expect_error("sections.toml", 5, "expected an outer radius larger than the inner radius");
}

TEST_F(WingModelLoader, TubeAndConstantsTogether) {
  replace_line("sections.toml", 3, "vein_type = 2\narea_m2 = 1e-9");
  expect_error("sections.toml", 4, "not both");
}

TEST_F(WingModelLoader, BadVeinType) {
  replace_line("sections.toml", 3, "vein_type = 3");
  expect_error("sections.toml", 3, "expected 1 (leading edge) or 2 (other vein), got 3");
}

TEST_F(WingModelLoader, ZeroModulus) {
  replace_line("materials.toml", 2, "E1_Pa = 0");
  expect_error("materials.toml", 2, "[cuticle] E1_Pa: expected a number in [1, 1e+13] (Pa), got 0");
}

TEST_F(WingModelLoader, NegativeShearModulus) {
  replace_line("materials.toml", 5, "G12_Pa = -3.8e9");
  expect_error("materials.toml", 5, "[cuticle] G12_Pa: expected a number in [1, 1e+13] (Pa), got -3.8e+09");
}

TEST_F(WingModelLoader, ZeroDensity) {
  replace_line("materials.toml", 6, "density_kg_m3 = 0");
  expect_error("materials.toml", 6, "[cuticle] density_kg_m3: expected a number in [0.001, 100000] (kg/m^3), got 0");
}

TEST_F(WingModelLoader, PoissonRatioOutOfRange) {
  replace_line("materials.toml", 4, "nu12 = 1.2");
  expect_error("materials.toml", 4, "[cuticle] nu12: expected |nu12| < sqrt(E1 / E2)");
}

TEST_F(WingModelLoader, SelfIntersectingOutline) {
  write("outline.csv", "x_m,y_m\n0,0\n0.01,0\n0,0.02\n0.01,0.02\n");  // a bow tie
  expect_error("outline.csv", 5, "planform outline intersects itself (edge 2 crosses edge 4)");
}

// The format requires every span station to cross the outline exactly twice: here the leading edge comes
// down from the tip to y = 4 mm and goes back up to y = 10 mm before it returns to the root.
TEST_F(WingModelLoader, OutlineWhoseLeadingEdgeDoublesBack) {
  write("outline.csv", "x_m,y_m\n0,0\n0.01,0\n0.01,0.02\n0,0.02\n0.001,0.004\n0.004,0.01\n");
  expect_error("outline.csv", 6, "planform outline turns back along the span at point 5 (0.001, 0.004) m");
}

// docs/wing-model-format.md, Limits: each is refused where it is written, before the model is built.
TEST_F(WingModelLoader, CountsAndValuesHaveBounds) {
  replace_line("nodes.csv", 5, "99999999999,0.01,0.02,0");
  expect_error("nodes.csv", 5, "column 'id': expected an integer in [0, 999999999], got '99999999999'");
  replace_line("nodes.csv", 5, "4,1e300,0.02,0");
  expect_error("nodes.csv", 5, "column 'x_m': expected a coordinate within +-1000 m, got 1e+300");
  write("nodes.csv", kValidModel.at("nodes.csv"));
  replace_line("materials.toml", 2, "E1_Pa = 1e300");
  expect_error("materials.toml", 2, "[cuticle] E1_Pa: expected a number in [1, 1e+13] (Pa), got 1e+300");
  write("materials.toml", kValidModel.at("materials.toml"));
  std::string many = "id,x_m,y_m,clamped\n";
  for (int k = 0; k <= 100'000; ++k) many += std::to_string(k) + ",0,0,0\n";
  write("nodes.csv", many);
  expect_error("nodes.csv", 0, "100001 nodes; a model may have at most 100000");
}

TEST_F(WingModelLoader, DeviceGivenAsAModelFile) {
  replace_line("model.toml", 2, "nodes = \"/dev/zero\"");
  try {
    load();
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/dev/zero: a character device, not a file (expected a text file)");
  }
}

TEST_F(WingModelLoader, NonNumericOutline) {
  write("outline.csv", "x_m,y_m\n0,0\n0.01,0\n0.01,tip\n0,0.02\n");
  expect_error("outline.csv", 4, "column 'y_m': expected a number, got 'tip'");
}

TEST_F(WingModelLoader, NodeUsedByNoElement) {
  append("nodes.csv", "5,0.005,0.01,0\n");  // line 6
  expect_error("nodes.csv", 6, "node 5 is used by no element");
}

TEST_F(WingModelLoader, SkinWithoutThickness) {
  write("sections.toml", "[beam.vein]\nmaterial = \"cuticle\"\nvein_type = 2\ninner_radius_m = 60e-6\n"
                         "outer_radius_m = 70e-6\n\n[skin.membrane]\nmaterial = \"cuticle\"\n");
  expect_error("sections.toml", 7, "[skin.membrane] thickness_root_m: missing: give either thickness_root_m");
}

// Phase 2 of issue 15: what the model says of its stiffness (the wing-wide factor under its new name,
// the skin, zones, root springs), an optional outline, and models the membrane cannot hold.

TEST_F(WingModelLoader, TheOldFactorNameIsAnErrorNamingTheNewOne) {
  append("model.toml", "corrugation_bending_factor = 300\n");  // line 7
  expect_error("model.toml", 7, "corrugation_bending_factor: renamed out_of_plane_stiffness_factor");
}

TEST_F(WingModelLoader, BadSkin) {
  append("model.toml", "skin = \"shell\"\n");  // line 7
  expect_error("model.toml", 7, "skin: expected one of 'membrane', 'plate', got \"shell\"");
}

// Without an outline the model is a bare structure: no planform, the span the nodes' largest y.
TEST_F(WingModelLoader, OutlineIsOptional) {
  replace_line("model.toml", 6, "");
  fs::remove(dir_ / "outline.csv");
  const WingModel m = load();
  EXPECT_FALSE(m.planform.has_value());
  EXPECT_TRUE(m.files.outline.empty());
  EXPECT_EQ(m.span(), 0.02);
}

TEST_F(WingModelLoader, ReadsRootSprings) {
  write("nodes.csv", "id,x_m,y_m,clamped,root_spring_N_m_per_rad\n1,0.0,0.0,1,0.025\n2,0.01,0.0,1,\n"
                     "3,0.0,0.02,0,\n4,0.01,0.02,0,\n");
  const WingModel m = load();
  EXPECT_EQ(m.nodes[0].root_spring, 0.025);
  EXPECT_FALSE(m.nodes[1].root_spring.has_value());  // empty: rigid
}

TEST_F(WingModelLoader, RootSpringOnAFreeNode) {
  write("nodes.csv", "id,x_m,y_m,clamped,root_spring_N_m_per_rad\n1,0.0,0.0,1,\n2,0.01,0.0,1,\n3,0.0,0.02,0,0.1\n"
                     "4,0.01,0.02,0,\n");
  expect_error("nodes.csv", 4, "column 'root_spring_N_m_per_rad': a root spring holds a clamped node, node 3 is free");
}

TEST_F(WingModelLoader, NonPositiveRootSpring) {
  write("nodes.csv", "id,x_m,y_m,clamped,root_spring_N_m_per_rad\n1,0.0,0.0,1,0\n2,0.01,0.0,1,\n3,0.0,0.02,0,\n"
                     "4,0.01,0.02,0,\n");
  expect_error("nodes.csv", 2, "column 'root_spring_N_m_per_rad': expected a positive stiffness (N m/rad), got 0");
}

// [zones.<name>] tables: each names its elements; the factors it sets are its own, the others unset.
// toml++ keeps tables by name, so the zones come in the order of their names.
TEST_F(WingModelLoader, ReadsStiffnessZones) {
  append("model.toml", "[zones.veins]\nelements = [1, 2, 3]\nbeam_bending_factor = 120\nbeam_torsion_factor = 80\n"
                       "[zones.skin]\nelements = [4]\nplate_bending_factor = 5\n");
  const WingModel m = load();
  ASSERT_EQ(m.stiffness_zones.size(), 2u);
  const StiffnessZone& skin = m.stiffness_zones[0];
  const StiffnessZone& veins = m.stiffness_zones[1];
  EXPECT_EQ(skin.name, "skin");
  EXPECT_EQ(veins.name, "veins");
  EXPECT_EQ(veins.factor(StiffnessTerm::BeamBending), 120.0);
  EXPECT_EQ(veins.factor(StiffnessTerm::BeamTorsion), 80.0);
  EXPECT_FALSE(veins.factor(StiffnessTerm::PlateBending).has_value());
  EXPECT_EQ(skin.factor(StiffnessTerm::PlateBending), 5.0);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(m.elements[k].zone, 1);
  EXPECT_EQ(m.elements[3].zone, 0);
}

TEST_F(WingModelLoader, ZoneNamingAnUnknownElement) {
  append("model.toml", "[zones.tip]\nelements = [3, 99]\n");  // lines 7-8
  expect_error("model.toml", 8, "[zones.tip] elements: no element has id 99");
}

TEST_F(WingModelLoader, OverlappingZones) {
  append("model.toml", "[zones.a]\nelements = [1, 2]\n[zones.b]\nelements = [2, 3]\n");  // b: lines 9-10
  expect_error("model.toml", 10, "[zones.b] elements: element 2 is already in zone 'a' (zones may not overlap)");
}

TEST_F(WingModelLoader, NonPositiveZoneFactor) {
  append("model.toml", "[zones.a]\nelements = [1]\nbeam_torsion_factor = -3\n");  // line 9
  expect_error("model.toml", 9, "[zones.a] beam_torsion_factor: expected a positive number (a factor), got -3");
}

TEST_F(WingModelLoader, ZoneWithoutElements) {
  append("model.toml", "[zones.a]\nelements = []\n");
  expect_error("model.toml", 8, "[zones.a] elements: expected at least one element id");
  append("model.toml", "[zones.a]\nelements = [1.5]\n");
  expect_error("model.toml", 8, "[zones.a] elements: expected element ids (integers), got 1.5");
}

TEST_F(WingModelLoader, ZoneNameForTheCommandLine) {
  append("model.toml", "[zones.\"leading edge\"]\nelements = [1]\n");
  expect_error("model.toml", 7, "leading edge: a zone name is letters, digits, '_' and '-'");
}

TEST_F(WingModelLoader, UnknownZoneKey) {
  append("model.toml", "[zones.a]\nelements = [1]\nbending_factor = 2\n");
  expect_error("model.toml", 9, "[zones.a] unknown key 'bending_factor'");
}

// A free node on no vein is a model the plate skin holds: the loader takes it; an analysis with the
// membrane skin stops naming the node's line, one with the plate skin runs.
TEST_F(WingModelLoader, FreeNodeOnNoVeinNeedsThePlateSkin) {
  write("elements.csv", "id,shape,n1,n2,n3,n4,section\n1,beam,2,4,,,vein\n4,quad,1,2,4,3,membrane\n");
  const WingModel m = load();
  StructureOptions membrane;
  const std::string error = test::input_error_of([&] { modal_analysis(assemble_fe_model(m, membrane), {.modes = 2}); });
  EXPECT_EQ(error.rfind((dir_ / "nodes.csv").string() + ":4: free node 3 lies on no vein (beam element): the membrane "
                                                          "skin gives it no out-of-plane stiffness (use the plate skin",
                        0),
            0u)
      << error;
  StructureOptions plate;
  plate.skin = SkinModel::Plate;
  EXPECT_GT(modal_analysis(assemble_fe_model(m, plate), {.modes = 2})[0].frequency_hz, 0.0);
}

TEST_F(WingModelLoader, VeinIslandNeedsThePlateSkin) {
  write("elements.csv", "id,shape,n1,n2,n3,n4,section\n1,beam,3,4,,,vein\n4,quad,1,2,4,3,membrane\n");
  const WingModel m = load();
  const std::string error =
      test::input_error_of([&] { modal_analysis(assemble_fe_model(m, StructureOptions{}), {.modes = 2}); });
  EXPECT_EQ(error.rfind((dir_ / "elements.csv").string() + ":2: beam 1 belongs to a vein network that reaches no "
                                                             "clamped node",
                        0),
            0u)
      << error;
  StructureOptions plate;
  plate.skin = SkinModel::Plate;
  EXPECT_GT(modal_analysis(assemble_fe_model(m, plate), {.modes = 2})[0].frequency_hz, 0.0);
}
