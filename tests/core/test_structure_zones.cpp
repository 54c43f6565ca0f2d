// Corrugation by region and root springs: zone factors act on their own term and elements only, the
// wing-wide factor stays the default (the same K to the bit), root springs release and hold the root
// rotations, and the zone definitions' checks. Closed forms: Gere & Timoshenko, Mechanics of Materials
// (cantilever under an end load, by the unit-load method for a stepped EI); Saint-Venant torsion.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "core/case/input/wing_model_file.hpp"
#include "core/common/errors.hpp"
#include "core/io/shipped_data.hpp"
#include "core/model/zone_definitions.hpp"
#include "core/structure/fe_model.hpp"
#include "core/structure/mesh_refinement.hpp"
#include "core/structure/modal_analysis.hpp"
#include "core/structure/static_solver.hpp"
#include "tests/core/test_structure_models.hpp"

using namespace flapsim;

namespace {

const Material kSteel = test::isotropic(2.0e11, 0.3, 7800.0);
const BeamSection kTube = test::tube(0.015, 0.02);
constexpr double kLength = 1.0;

const WingModel& moth() {
  static const WingModel model = load_wing_model(asset_path("moth/model.toml"));
  return model;
}

// The moth with its six venation zones, none setting a factor (assets/moth/venation_zones.toml).
const WingModel& venation_zoned_moth() {
  static const WingModel model = load_wing_model(asset_path("moth/venation_zones.toml"));
  return model;
}

StructureOptions paper_options(std::optional<double> factor = 1.0) {
  StructureOptions o;
  o.stiffness_factor = factor;
  return o;
}

// A cantilever along y whose elements from `split` on form zone 1 and the others zone 0.
WingModel two_zone_cantilever(int elements, int split, const StiffnessZone& inner, const StiffnessZone& outer) {
  WingModel wing = test::cantilever(elements, kLength, kTube, kSteel);
  wing.stiffness_zones = {inner, outer};
  for (int k = 0; k < elements; ++k) wing.elements[k].zone = k < split ? 0 : 1;
  return wing;
}

StiffnessZone zone(const char* name, std::optional<double> bending, std::optional<double> torsion,
                   std::optional<double> plate = std::nullopt) {
  return {name, {bending, torsion, plate}};
}

}  // namespace

// The single wing-wide factor stays the default: the moth with every element in one zone whose factors
// are 300 (the model's own), or in zones that set nothing, assembles the same K as without zones, to the
// bit, and so the same modes; for both skins and both dof sets.
TEST(StructureZones, WingWideZoneGivesTodaysStiffnessExactly) {
  for (SkinModel skin : {SkinModel::Membrane, SkinModel::Plate}) {
    for (DofSet dofs : {DofSet::Paper, DofSet::Full}) {
      StructureOptions o;
      o.skin = skin;
      o.dofs = dofs;
      WingModel everywhere = moth(), unset = venation_zoned_moth();
      everywhere.stiffness_zones = {zone("whole wing", 300.0, 300.0, 300.0)};
      for (auto& e : everywhere.elements) e.zone = 0;
      const FeModel today = assemble_fe_model(moth(), o);
      for (const WingModel& zoned : {everywhere, unset}) {
        const FeModel fe = assemble_fe_model(zoned, o);
        EXPECT_EQ(SparseMatrix(fe.K - today.K).norm(), 0.0);
        EXPECT_EQ(SparseMatrix(fe.M - today.M).norm(), 0.0);
        const auto a = modal_analysis(fe, {.modes = 4}), b = modal_analysis(today, {.modes = 4});
        for (int k = 0; k < 4; ++k) EXPECT_EQ(a[k].frequency_hz, b[k].frequency_hz);
      }
    }
  }
}

// Bending and torsion factors by zone on a cantilever stepped at a = 0.4 L: under a tip load P the unit-load
// method gives w = P [L^3 - (L - a)^3] / (3 f1 EI) + P (L - a)^3 / (3 f2 EI), and under a tip torque T the
// twist T a / (g1 GJ) + T (L - a) / (g2 GJ), both exact for Hermite and linear elements with the step at a
// node. Tolerance: rounding, 1e-10 relative.
TEST(StructureZones, ZoneFactorsScaleTheirOwnTermAndElements) {
  const double f1 = 40, f2 = 300, g1 = 7, g2 = 900, a = 0.4, P = 2.0, T = 0.5;
  const double EI = kSteel.E1 * kTube.I_bend, GJ = kSteel.E1 / (2 * (1 + kSteel.nu12)) * kTube.J;
  const WingModel wing = two_zone_cantilever(10, 4, zone("inner", f1, g1), zone("outer", f2, g2));
  const auto bent = test::tip_response(wing, paper_options(), Dof::W, P);
  const double b = kLength - a;
  const double w = P * (std::pow(kLength, 3) - std::pow(b, 3)) / (3 * f1 * EI) + P * std::pow(b, 3) / (3 * f2 * EI);
  EXPECT_NEAR(bent[2], w, 1e-10 * w);
  const auto twisted = test::tip_response(wing, paper_options(), Dof::ThetaY, T);  // the beam axis is y
  const double twist = T * a / (g1 * GJ) + T * b / (g2 * GJ);
  EXPECT_NEAR(twisted[4], twist, 1e-10 * twist);
}

// A zone that sets only its torsion factor keeps the wing-wide factor (here 25) for bending.
TEST(StructureZones, UnsetZoneFactorIsTheWingWideFactor) {
  const double P = 1.0, EI = kSteel.E1 * kTube.I_bend;
  const WingModel wing = two_zone_cantilever(6, 3, zone("inner", std::nullopt, 5.0), zone("outer", std::nullopt, 9.0));
  const auto bent = test::tip_response(wing, paper_options(25.0), Dof::W, P);
  const double w = P * std::pow(kLength, 3) / (3 * 25.0 * EI);
  EXPECT_NEAR(bent[2], w, 1e-10 * w);
}

// Plate bending by zone: a simply supported square plate (test_structure_plate.cpp) whose whole skin is a
// zone with plate factor 9 vibrates at exactly 3 times the frequencies of factor 1 (omega ~ sqrt D),
// while the zone's beam factors have nothing to act on. Tolerance 1e-9 (the eigensolver's).
TEST(StructureZones, PlateFactorByZone) {
  WingModel wing = test::plate(8, 8, 1.0, 1.0, 0.01, 0.01, test::isotropic(7e10, 0.3, 2700), false);
  std::vector<std::pair<int, Dof>> edge;
  for (std::size_t n = 0; n < wing.nodes.size(); ++n) {
    const Vec2& p = wing.nodes[n].xy;
    if (p.x() < 1e-12 || p.y() < 1e-12 || p.x() > 1 - 1e-12 || p.y() > 1 - 1e-12)
      edge.emplace_back(static_cast<int>(n), Dof::W);
  }
  StructureOptions o = paper_options();
  o.skin = SkinModel::Plate;
  const auto plain = modal_analysis(assemble_fe_model(wing, o, DofMap(wing, DofSet::Paper, Support::Free, edge)), {.modes = 3});
  wing.stiffness_zones = {zone("skin", 1000.0, 1000.0, 9.0)};
  for (auto& e : wing.elements) e.zone = 0;
  const auto zoned = modal_analysis(assemble_fe_model(wing, o, DofMap(wing, DofSet::Paper, Support::Free, edge)), {.modes = 3});
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(zoned[k].frequency_hz, 3 * plain[k].frequency_hz, 1e-9 * zoned[k].frequency_hz);
}

// A root spring k on the clamped node of a cantilever lets the root turn: tip deflection PL^3/3EI + PL^2/k
// under a tip load, twist TL/GJ + T/k under a tip torque (the spring acts on theta_x and theta_y).
// Tolerance: rounding, 1e-10 relative.
TEST(StructureZones, RootSpringAddsRootRotation) {
  const double k = 3e4, P = 2.0, T = 0.5;
  const double EI = kSteel.E1 * kTube.I_bend, GJ = kSteel.E1 / (2 * (1 + kSteel.nu12)) * kTube.J;
  WingModel wing = test::cantilever(5, kLength, kTube, kSteel);
  wing.nodes[0].root_spring = k;
  for (DofSet dofs : {DofSet::Paper, DofSet::Full}) {
    StructureOptions o = paper_options();
    o.dofs = dofs;
    const auto bent = test::tip_response(wing, o, Dof::W, P);
    const double w = P * std::pow(kLength, 3) / (3 * EI) + P * kLength * kLength / k;
    EXPECT_NEAR(bent[2], w, 1e-10 * w);
    const auto twisted = test::tip_response(wing, o, Dof::ThetaY, T);
    const double twist = T * kLength / GJ + T / k;
    EXPECT_NEAR(twisted[4], twist, 1e-10 * twist);
  }
}

// Which freedoms a root spring releases: theta_x and theta_y of its clamped node on both dof sets; w (and
// u, v, theta_z on the full set) stay fixed; a free model ignores the spring (every node is free anyway).
TEST(StructureZones, RootSpringReleasesTheRootRotationsOnly) {
  WingModel wing = test::cantilever(3, kLength, kTube, kSteel);
  wing.nodes[0].root_spring = 1.0;
  for (DofSet set : {DofSet::Paper, DofSet::Full}) {
    const DofMap dofs(wing, set);
    EXPECT_TRUE(dofs.supported(0));
    EXPECT_GE(dofs.index(0, Dof::ThetaX), 0);
    EXPECT_GE(dofs.index(0, Dof::ThetaY), 0);
    for (Dof d : {Dof::U, Dof::V, Dof::W, Dof::ThetaZ}) EXPECT_EQ(dofs.index(0, d), -1) << dof_name(d);
  }
  const FeModel free_model = assemble_fe_model(wing, paper_options(), Support::Free);
  EXPECT_EQ(free_rigid_motions(free_model).size(), 3u);
}

// Bad zones and springs stop with one line naming the zone, element or node.
TEST(StructureZones, BadZonesAndSpringsAreInputErrors) {
  WingModel wing = test::cantilever(3, kLength, kTube, kSteel);
  wing.elements[1].zone = 2;
  EXPECT_EQ(test::input_error_of([&] { assemble_fe_model(wing, paper_options()); }),
            "cantilever: element 2 names stiffness zone 2, but the model has 0 zones");
  wing.elements[1].zone = 0;
  wing.stiffness_zones = {zone("soft", -1.0, std::nullopt)};
  EXPECT_EQ(test::input_error_of([&] { assemble_fe_model(wing, paper_options()); }),
            "cantilever: stiffness zone 'soft': beam bending factor must be positive, got -1");
  wing.stiffness_zones = {zone("soft", 2.0, std::nullopt)};
  wing.nodes[2].root_spring = 5.0;
  EXPECT_EQ(test::input_error_of([&] { assemble_fe_model(wing, paper_options()); }),
            "cantilever: node 3 has a root spring but is not clamped (springs hold root nodes)");
  wing.nodes[2].root_spring.reset();
  wing.nodes[0].root_spring = 0.0;
  EXPECT_EQ(test::input_error_of([&] { assemble_fe_model(wing, paper_options()); }),
            "cantilever: node 1: root spring must be positive, got 0 N m/rad");
}

// The moth's venation zones, read from its file, partition its elements (each in exactly one zone: 13 + 27
// + 4 + 16 veins, 60 + 17 skin elements); an unknown id or an element named twice is an error naming the
// zone (zones given in code; the files' errors: WingModelLoader).
TEST(StructureZones, MothZonesPartitionTheWing) {
  const WingModel& zoned = venation_zoned_moth();
  ASSERT_EQ(zoned.stiffness_zones.size(), 6u);
  std::map<std::string, int> count;
  for (const auto& e : zoned.elements) {
    ASSERT_GE(e.zone, 0) << "element " << e.id;
    const std::string& name = zoned.stiffness_zones[e.zone].name;
    ++count[name];
    EXPECT_EQ(e.is_beam(), name.find("field") == std::string::npos) << "element " << e.id;
  }
  EXPECT_EQ(count, (std::map<std::string, int>{{"leading_edge_veins", 13}, {"forewing_veins", 27}, {"anal_vein", 4},
                                               {"hindwing_veins", 16}, {"forewing_field", 60}, {"hindwing_field", 17}}));
  EXPECT_EQ(test::input_error_of([&] { with_stiffness_zones(moth(), {{{"tip", {}}, {6, 999}}}); }),
            moth().source.string() + ": stiffness zone 'tip': no element has id 999");
  EXPECT_EQ(test::input_error_of([&] { with_stiffness_zones(moth(), {{{"a", {}}, {6}}, {{"b", {}}, {5, 6}}}); }),
            moth().source.string() + ": stiffness zone 'b': element 6 is already in zone 'a' (zones may not overlap)");
}

// Refinement keeps each element's zone (its children inherit it) and the springs of the original root
// nodes; new root-chord nodes are rigid.
TEST(StructureZones, RefinementKeepsZonesAndSprings) {
  WingModel wing = venation_zoned_moth();
  for (auto& node : wing.nodes)
    if (node.clamped) node.root_spring = 0.01;
  const WingModel fine = refine_wing_model(wing, 2);
  std::map<std::string, int> count;
  for (const auto& e : fine.elements) ++count[fine.stiffness_zones[e.zone].name];
  EXPECT_EQ(count, (std::map<std::string, int>{{"leading_edge_veins", 26}, {"forewing_veins", 54}, {"anal_vein", 8},
                                               {"hindwing_veins", 32}, {"forewing_field", 240}, {"hindwing_field", 68}}));
  int sprung = 0, clamped = 0;
  for (const auto& node : fine.nodes) {
    clamped += node.clamped;
    sprung += node.root_spring.has_value();
  }
  EXPECT_EQ(sprung, 9);
  EXPECT_GT(clamped, 9);
}
