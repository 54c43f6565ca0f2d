// VTK export (core/output/vtk_export.hpp, vtp_file.hpp): the files are parsed back as ParaView would read
// them (Kitware, "VTK File Formats": Piece counts, DataArray contents, connectivity and offsets), for a
// hand-made snapshot with known values and for a small case run converted from its snapshots.bin.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <numeric>
#include <regex>
#include <sstream>

#include "core/case/case_run.hpp"
#include "core/output/aero_frames.hpp"
#include "core/output/vtk_export.hpp"
#include "tests/core/test_case_files.hpp"
#include "tests/support/handmade_wing_model.hpp"

namespace flapsim {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The XML part of a file: everything before a binary file's raw AppendedData.
std::string xml_of(const std::string& file_text) { return file_text.substr(0, file_text.find("<AppendedData")); }

// The integer attribute `name` of the file's Piece element.
int piece_count(const std::string& file_text, const std::string& name) {
  const std::string xml = xml_of(file_text);
  std::smatch m;
  EXPECT_TRUE(std::regex_search(xml, m, std::regex("<Piece[^>]* " + name + "=\"([0-9]+)\""))) << name;
  return m.empty() ? -1 : std::stoi(m[1]);
}

// A value of type T at byte `at` of the appended data, as the file stores it (little-endian, as this machine).
template <class T>
T raw(const std::string& bytes, std::size_t at) {
  T v;
  EXPECT_LE(at + sizeof v, bytes.size());
  std::memcpy(&v, bytes.data() + std::min(at, bytes.size() - sizeof v), sizeof v);
  return v;
}

// The values of one DataArray element (its start tag `tag`), read as ParaView does: the text of an ASCII
// array, or for format="appended" the UInt64 byte count at `offset` of the data after AppendedData's '_'
// and then the values of the array's type.
std::vector<double> array_values(const std::string& file_text, const std::string& tag, const std::string& ascii_text) {
  std::vector<double> values;
  if (tag.find("format=\"ascii\"") != std::string::npos) {
    std::istringstream numbers(ascii_text);
    const bool float32 = tag.find("\"Float32\"") != std::string::npos;  // read into a float, as ParaView stores it
    for (double v; numbers >> v;) values.push_back(float32 ? static_cast<double>(static_cast<float>(v)) : v);
    return values;
  }
  std::smatch m;
  EXPECT_TRUE(std::regex_search(tag, m, std::regex("format=\"appended\" offset=\"([0-9]+)\""))) << tag;
  EXPECT_NE(file_text.find("header_type=\"UInt64\""), std::string::npos);
  const std::string marker = "<AppendedData encoding=\"raw\">";
  const std::size_t block = file_text.find('_', file_text.find(marker)) + 1;
  const std::size_t at = block + std::stoull(m[1]);
  const auto bytes = raw<std::uint64_t>(file_text, at);
  const auto read = [&](auto type) {
    for (std::size_t k = 0; k < bytes / sizeof type; ++k)
      values.push_back(static_cast<double>(raw<decltype(type)>(file_text, at + 8 + k * sizeof type)));
  };
  if (tag.find("\"Float32\"") != std::string::npos)
    read(float{});
  else if (tag.find("\"Float64\"") != std::string::npos)
    read(double{});
  else if (tag.find("\"Int32\"") != std::string::npos)
    read(std::int32_t{});
  else
    ADD_FAILURE() << "unknown type in " << tag;
  return values;
}

// The numbers of the DataArray named `name` inside element `parent` (Points has an unnamed array: "").
std::vector<double> data_array(const std::string& file_text, const std::string& parent, const std::string& name) {
  const std::string xml = xml_of(file_text);
  auto block_start = xml.find("<" + parent + ">");
  if (block_start == std::string::npos) block_start = xml.find("<" + parent + " ");  // with attributes
  const auto block_end = xml.find("</" + parent + ">");
  EXPECT_NE(block_start, std::string::npos) << parent;
  if (block_start == std::string::npos) return {};
  const std::string block = xml.substr(block_start, block_end - block_start);
  // An ASCII array <DataArray ...>text</DataArray> or an appended one <DataArray .../>.
  const std::string named = name.empty() ? "" : "[^>]* Name=\"" + name + "\"";
  const std::regex array("(<DataArray" + named + "[^>]*?)(/>|>([^<]*)</DataArray>)");
  std::smatch m;
  EXPECT_TRUE(std::regex_search(block, m, array)) << parent << " " << name;
  if (m.empty()) return {};
  return array_values(file_text, m[1].str(), m[3].str());
}

// A flat 2 x 3 right wing in the plane z = 0.01 (corner (i, j) at x = 0.1 i, y = 0.2 j) with a 2-row wake,
// and its mirror image.
AeroSnapshot flat_pair() {
  AeroSnapshot s;
  s.time = 0.25;
  s.step = 7;
  for (const bool image : {false, true}) {
    WingSnapshot w;
    w.name = image ? "left" : "right";
    w.image = image;
    w.n_chord = 2, w.n_span = 3, w.wake_rows = 2;
    const double side = image ? -1 : 1;
    for (int i = 0; i <= 2; ++i)
      for (int j = 0; j <= 3; ++j) w.corners.emplace_back(0.1 * i, side * 0.2 * j, 0.01);
    for (int p = 0; p < 6; ++p) {
      w.circulation.push_back(0.5 + 0.25 * p);
      w.delta_cp.push_back(image ? -1.5 * p : 1.5 * p);
    }
    for (int i = 0; i <= 2; ++i)
      for (int j = 0; j <= 3; ++j) w.wake_nodes.emplace_back(0.2 + 0.05 * i, side * 0.2 * j, 0.0);
    for (int p = 0; p < 6; ++p) w.wake_circulation.push_back(-0.125 * p);
    s.wings.push_back(w);
  }
  return s;
}

TEST(VtkExport, WingSurfacesHoldEveryPanelWithItsFields) {
  testing::ScratchDir dir;
  write_vtp(wing_surfaces(flat_pair()), dir.path() / "wings.vtp");
  const std::string xml = read_text(dir.path() / "wings.vtp");
  EXPECT_EQ(piece_count(xml, "NumberOfPoints"), 2 * 12);
  EXPECT_EQ(piece_count(xml, "NumberOfPolys"), 2 * 6);
  EXPECT_EQ(piece_count(xml, "NumberOfLines"), 0);

  const std::vector<double> delta_cp = data_array(xml, "CellData", "delta_cp");
  ASSERT_EQ(delta_cp.size(), 12u);
  EXPECT_EQ(delta_cp[5], 7.5);    // right wing, panel 5
  EXPECT_EQ(delta_cp[11], -7.5);  // its image
  const std::vector<double> circulation = data_array(xml, "CellData", "circulation");
  ASSERT_EQ(circulation.size(), 12u);
  EXPECT_EQ(circulation[3], 1.25);
  EXPECT_EQ(xml.find("deflection"), std::string::npos);  // both wings rigid
  const std::vector<double> wing = data_array(xml, "CellData", "wing");
  EXPECT_EQ(wing, (std::vector<double>{0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1}));

  const std::vector<double> points = data_array(xml, "Points", "");
  ASSERT_EQ(points.size(), 24u * 3);
  EXPECT_EQ(points[3 * 23 + 1], -0.2 * 3);  // the image's last corner, trailing edge tip: doubles read back exactly

  const std::vector<double> connectivity = data_array(xml, "Polys", "connectivity");
  const std::vector<double> offsets = data_array(xml, "Polys", "offsets");
  ASSERT_EQ(connectivity.size(), 12u * 4);
  ASSERT_EQ(offsets.size(), 12u);
  EXPECT_EQ(offsets.back(), 48);
  // Panel (0, 0) of the right wing: corners (0,0), (1,0), (1,1), (0,1) of the 3 x 4 corner grid; the image's
  // first panel starts at point 12.
  EXPECT_EQ(std::vector<double>(connectivity.begin(), connectivity.begin() + 4), (std::vector<double>{0, 4, 5, 1}));
  EXPECT_EQ(connectivity[24], 12);
  // Counter-clockwise about +z on the right wing (the dorsal side), as vtk_export.hpp states.
  auto corner = [&](int n) { return Vec3(points[3 * n], points[3 * n + 1], points[3 * n + 2]); };
  const Vec3 normal = (corner(4) - corner(0)).cross(corner(5) - corner(0));
  EXPECT_GT(normal.z(), 0);
}

// Given the dynamic pressure, each panel's loads: flat 0.1 x 0.2 m panels (area 0.02 m^2) whose normal is
// +z on both wings (the image's quads wind the other way, the upper side stays up), delta_p = delta_cp q
// and the force delta_p area normal.
TEST(VtkExport, PanelLoadsFollowFromDeltaCpAndTheCorners) {
  testing::ScratchDir dir;
  write_vtp(wing_surfaces(flat_pair(), 2.0), dir.path() / "wings.vtp");
  const std::string file = read_text(dir.path() / "wings.vtp");
  const std::vector<double> delta_p = data_array(file, "CellData", "delta_p"), area = data_array(file, "CellData", "area"),
                            normal = data_array(file, "CellData", "normal"), force = data_array(file, "CellData", "force");
  ASSERT_EQ(delta_p.size(), 12u);
  ASSERT_EQ(force.size(), 36u);
  for (int c = 0; c < 12; ++c) {
    const double expected_dp = (c < 6 ? 1.5 : -1.5) * (c % 6) * 2.0;
    EXPECT_FLOAT_EQ(delta_p[c], expected_dp) << c;
    EXPECT_FLOAT_EQ(area[c], 0.02f) << c;
    EXPECT_EQ(normal[3 * c], 0.0);
    EXPECT_EQ(normal[3 * c + 1], 0.0);
    EXPECT_EQ(normal[3 * c + 2], 1.0) << c;
    EXPECT_FLOAT_EQ(force[3 * c + 2], expected_dp * 0.02) << c;
  }
  // Without the dynamic pressure (snapshots written before it), no loads.
  write_vtp(wing_surfaces(flat_pair()), dir.path() / "plain.vtp");
  EXPECT_EQ(read_text(dir.path() / "plain.vtp").find("delta_p"), std::string::npos);
}

// Binary (appended raw data) is the default; ASCII holds the same numbers as text.
TEST(VtkExport, AsciiAndBinaryFilesHoldTheSameNumbers) {
  testing::ScratchDir dir;
  AeroSnapshot s = flat_pair();
  s.wings[0].circulation[2] = 1.0 / 3.0;  // not a short decimal
  write_vtp(wing_surfaces(s, 9.8), dir.path() / "binary.vtp");
  write_vtp(wing_surfaces(s, 9.8), dir.path() / "ascii.vtp", VtkEncoding::Ascii);
  const std::string binary = read_text(dir.path() / "binary.vtp"), ascii = read_text(dir.path() / "ascii.vtp");
  EXPECT_NE(binary.find("<AppendedData encoding=\"raw\">"), std::string::npos);
  EXPECT_EQ(ascii.find("AppendedData"), std::string::npos);
  EXPECT_EQ(ascii.find("format=\"appended\""), std::string::npos);
  for (const char* name : {"delta_cp", "circulation", "wing", "delta_p", "area", "normal", "force"})
    EXPECT_EQ(data_array(binary, "CellData", name), data_array(ascii, "CellData", name)) << name;
  EXPECT_EQ(data_array(binary, "Points", ""), data_array(ascii, "Points", ""));
  EXPECT_EQ(data_array(binary, "Polys", "connectivity"), data_array(ascii, "Polys", "connectivity"));
  EXPECT_EQ(data_array(binary, "Polys", "offsets"), data_array(ascii, "Polys", "offsets"));
  EXPECT_EQ(data_array(binary, "CellData", "circulation")[2], double(1.0f / 3.0f));  // Float32, as in the file
}

// ParaView takes a file's time from its field data TimeValue: every file of a step holds it.
TEST(VtkExport, EveryFileOfAStepHoldsItsTime) {
  AeroSnapshot s = flat_pair();
  auto structure = std::make_shared<WingStructure>();
  structure->nodes = {Vec3(0, 0, 0), Vec3(0.1, 0.2, 0)};
  structure->veins = {{0, 1}};
  s.wings[0].structure = structure;
  s.particles.add(Vec3(0.5, 0.25, 0.125), Vec3(0, 2e-6, 0), 0.01);
  testing::ScratchDir dir;
  write_vtp(wing_surfaces(s), dir.path() / "wings.vtp");
  write_vtp(wake_lattices(s), dir.path() / "wake.vtp", VtkEncoding::Ascii);
  write_vtp(wing_structures(s), dir.path() / "veins.vtp");
  write_vtp(particle_points(s), dir.path() / "particles.vtp");
  for (const char* file : {"wings.vtp", "wake.vtp", "veins.vtp", "particles.vtp"})
    EXPECT_EQ(data_array(read_text(dir.path() / file), "FieldData", "TimeValue"), std::vector<double>{0.25}) << file;
}

TEST(VtkExport, DeflectionIsPointDataAndZeroOnARigidWing) {
  AeroSnapshot s = flat_pair();
  for (int n = 0; n < 12; ++n) s.wings[0].deflection.push_back(0.001 * n);
  testing::ScratchDir dir;
  write_vtp(wing_surfaces(s), dir.path() / "wings.vtp");
  const std::vector<double> deflection = data_array(read_text(dir.path() / "wings.vtp"), "PointData", "deflection");
  ASSERT_EQ(deflection.size(), 24u);
  EXPECT_FLOAT_EQ(deflection[11], 0.011f);
  EXPECT_EQ(std::count(deflection.begin() + 12, deflection.end(), 0.0), 12);  // the image given none
}

TEST(VtkExport, WakeLatticesHoldEveryRowWithItsAge) {
  testing::ScratchDir dir;
  write_vtp(wake_lattices(flat_pair()), dir.path() / "wake.vtp");
  const std::string xml = read_text(dir.path() / "wake.vtp");
  EXPECT_EQ(piece_count(xml, "NumberOfPoints"), 2 * 12);
  EXPECT_EQ(piece_count(xml, "NumberOfPolys"), 2 * 6);
  const std::vector<double> circulation = data_array(xml, "CellData", "circulation");
  ASSERT_EQ(circulation.size(), 12u);
  EXPECT_EQ(circulation[5], -0.625);
  EXPECT_EQ(data_array(xml, "CellData", "wake_row"), (std::vector<double>{0, 0, 0, 1, 1, 1, 0, 0, 0, 1, 1, 1}));
}

TEST(VtkExport, AWakeOfNoRowsIsAnEmptyPiece) {
  AeroSnapshot s = flat_pair();
  for (WingSnapshot& w : s.wings) {
    w.wake_rows = 0;
    w.wake_nodes.resize(4);
    w.wake_circulation.clear();
  }
  testing::ScratchDir dir;
  write_vtp(wake_lattices(s), dir.path() / "wake.vtp");
  const std::string xml = read_text(dir.path() / "wake.vtp");
  EXPECT_EQ(piece_count(xml, "NumberOfPoints"), 8);  // the shed rows only
  EXPECT_EQ(piece_count(xml, "NumberOfPolys"), 0);
}

TEST(VtkExport, StructureHoldsNodesBeamsAndSkin) {
  using C = test_support::HandmadeWingCounts;
  testing::ScratchDir dir;
  write_vtp(structure_mesh(test_support::handmade_wing_model()), dir.path() / "structure.vtp");
  const std::string xml = read_text(dir.path() / "structure.vtp");
  EXPECT_EQ(piece_count(xml, "NumberOfPoints"), C::nodes);
  EXPECT_EQ(piece_count(xml, "NumberOfVerts"), C::nodes);
  EXPECT_EQ(piece_count(xml, "NumberOfLines"), C::beams);
  EXPECT_EQ(piece_count(xml, "NumberOfPolys"), C::quads + C::triangles);
  const std::vector<double> clamped = data_array(xml, "CellData", "clamped");
  ASSERT_EQ(clamped.size(), std::size_t(C::nodes + C::beams + C::quads + C::triangles));
  EXPECT_EQ(std::count(clamped.begin(), clamped.end(), 1.0), C::clamped);
  EXPECT_EQ(data_array(xml, "Polys", "offsets").back(), 4 * C::quads + 3 * C::triangles);
}

// The veins file: the nodes where the scene draws them (rest + displacement, placed in {i}), the veins as
// lines between them, the displacement as point data; a wing without a structure adds nothing.
TEST(VtkExport, WingStructuresAreDeflectedNodesAndVeins) {
  AeroSnapshot s = flat_pair();
  EXPECT_TRUE(wing_structures(s).points.empty());
  auto structure = std::make_shared<WingStructure>();
  structure->nodes = {Vec3(0, 0, 0), Vec3(0.1, 0.2, 0), Vec3(0.05, 0.4, 0)};
  structure->veins = {{0, 1}, {1, 2}};
  s.wings[0].structure = structure;
  s.wings[0].placement.origin = Vec3(1, 0, 0);
  s.wings[0].node_displacement = {Vec3(0, 0, 0), Vec3(0, 0, 0.01), Vec3(0.001, 0, 0.02)};
  testing::ScratchDir dir;
  write_vtp(wing_structures(s), dir.path() / "veins.vtp");
  const std::string xml = read_text(dir.path() / "veins.vtp");
  EXPECT_EQ(piece_count(xml, "NumberOfPoints"), 3);
  EXPECT_EQ(piece_count(xml, "NumberOfVerts"), 3);
  EXPECT_EQ(piece_count(xml, "NumberOfLines"), 2);
  const std::vector<double> points = data_array(xml, "Points", "");
  const std::vector<double> expected = {1, 0, 0, 1.1, 0.2, 0.01, 1.051, 0.4, 0.02};
  ASSERT_EQ(points.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) EXPECT_NEAR(points[k], expected[k], 1e-12) << k;
  const std::vector<float> displacement = {0, 0, 0, 0, 0, 0.01f, 0.001f, 0, 0.02f};  // Float32 in the file
  EXPECT_EQ(data_array(xml, "PointData", "displacement"), std::vector<double>(displacement.begin(), displacement.end()));
  EXPECT_EQ(data_array(xml, "Lines", "connectivity"), (std::vector<double>{0, 1, 1, 2}));
  EXPECT_EQ(data_array(xml, "CellData", "wing"), (std::vector<double>(5, 0.0)));
}

TEST(VtkExport, ArraysOfTheWrongLengthAreRefused) {
  AeroSnapshot s = flat_pair();
  s.wings[1].delta_cp.pop_back();
  testing::ScratchDir dir;
  EXPECT_THROW(write_vtp(wing_surfaces(s), dir.path() / "bad.vtp"), std::invalid_argument);
}

TEST(VtkExport, ParticlesAreVerticesWithTheirImages) {
  AeroSnapshot s = flat_pair();
  EXPECT_TRUE(particle_points(s).points.empty());
  s.particles.add(Vec3(0.5, 0.25, 0.125), Vec3(0, 2e-6, 0), 0.01);
  s.particles.add(Vec3(0.75, 0.5, -0.125), Vec3(3e-6, 0, 4e-6), 0.02);
  const PolyData d = particle_points(s);
  ASSERT_EQ(d.points.size(), 4u);  // the pair's two particles, then their mirror images
  EXPECT_EQ(d.verts, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(d.points[3], Vec3(0.75, -0.5, -0.125));
  ASSERT_EQ(d.point_data.size(), 4u);
  EXPECT_EQ(d.point_data[0].name, "alpha");
  // The image of alpha is -M alpha (a reflection reverses the rotation): (-ax, ay, -az).
  EXPECT_EQ(d.point_data[0].values, (std::vector<double>{0, 2e-6, 0, 3e-6, 0, 4e-6, 0, 2e-6, 0, -3e-6, 0, -4e-6}));
  EXPECT_EQ(d.point_data[1].values, (std::vector<double>{0.01, 0.02, 0.01, 0.02}));
  // omega: a Gaussian blob's peak vorticity |alpha| / ((2 pi)^(3/2) sigma^3) (gaussian_blob.hpp's zeta(0)).
  const double peak = 5e-6 / (std::pow(2 * M_PI, 1.5) * 0.02 * 0.02 * 0.02);
  EXPECT_NEAR(d.point_data[2].values[1], peak, 1e-12 * peak);
  EXPECT_NEAR(d.point_data[2].values[3], peak, 1e-12 * peak);
  EXPECT_EQ(d.point_data[3].values, (std::vector<double>{0, 0, 1, 1}));
  testing::ScratchDir dir;
  write_vtp(d, dir.path() / "p.vtp");  // binary, as a run writes them
  const std::string file = read_text(dir.path() / "p.vtp");
  EXPECT_EQ(piece_count(file, "NumberOfVerts"), 4);
  const auto as_float32 = [](std::vector<double> v) {
    for (double& x : v) x = static_cast<float>(x);
    return v;
  };
  for (const auto& [k, name] : {std::pair{0, "alpha"}, {1, "sigma"}, {2, "omega"}})
    EXPECT_EQ(data_array(file, "PointData", name), as_float32(d.point_data[k].values)) << name;
  EXPECT_EQ(data_array(file, "Points", "")[11], double(-0.125f));  // the last image's z
}

// A small fixed case: a rectangular pair, 3 x 4 panels, prescribed wake, 5 steps.
const char* kCase = R"(
name = "vtk"
[flow]
speed = 4.0
alpha_deg = 5.0
[wing]
span = 0.6
chord = 0.1
symmetric = true
[lattice]
chordwise = 3
spanwise = 4
[wake]
model = "prescribed"
[time]
dt = 0.002
steps = 5
)";

TEST(VtkExport, ARunBecomesAFramePerStepAndATimeIndex) {
  testing::ScratchDir dir;
  const fs::path run_dir = dir.path() / "run";
  {
    CaseRun run(parse_case(kCase, (dir.path() / "vtk.toml").string()));
    StagedOutput out(run_dir);
    ASSERT_EQ(run.run(out, {}).status, "ok");
    out.commit();
  }
  EXPECT_EQ(export_run_vtk(run_dir), 5);

  const std::string pvd = read_text(run_dir / "vtk" / "run.pvd");
  const std::regex dataset("<DataSet timestep=\"([^\"]+)\" group=\"\" part=\"([01])\" file=\"([^\"]+)\"/>");
  std::vector<double> times;
  int entries = 0;
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), dataset); it != std::sregex_iterator(); ++it, ++entries) {
    const int step = entries / 2;
    const std::string number = std::string(4, '0') + std::to_string(step);
    EXPECT_EQ((*it)[3].str(), ((*it)[2] == "0" ? "frame_" : "wake_") + number + ".vtp");
    EXPECT_TRUE(fs::exists(run_dir / "vtk" / (*it)[3].str())) << (*it)[3];
    if ((*it)[2] == "0") times.push_back(std::stod((*it)[1]));
  }
  EXPECT_EQ(entries, 10);
  EXPECT_FALSE(fs::exists(run_dir / "vtk" / "veins_00000.vtp"));  // the case has no structure
  ASSERT_EQ(times.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(times[k], 0.002 * k, 1e-15);  // t = step dt

  // Step 3: the wing pair's 2 x (4 x 5) corners and 2 x 12 panels, and the three rows shed so far.
  const SnapshotReader reader(run_dir / "snapshots.bin");
  const AeroSnapshot step3 = aero_snapshot(reader.frame(3), reader.metadata());
  const std::string wings = read_text(run_dir / "vtk" / "frame_00003.vtp");
  EXPECT_EQ(piece_count(wings, "NumberOfPoints"), 2 * 20);
  EXPECT_EQ(piece_count(wings, "NumberOfPolys"), 2 * 12);
  const std::vector<double> circulation = data_array(wings, "CellData", "circulation");
  ASSERT_EQ(circulation.size(), 24u);
  EXPECT_NE(circulation[0], 0.0);
  EXPECT_FLOAT_EQ(circulation[0], step3.wings[0].circulation[0]);
  EXPECT_FLOAT_EQ(circulation[23], step3.wings[1].circulation[11]);
  // The panel loads add up to the step's force (Float32 in the file: to 1e-5 of its size), the areas to the
  // planform's 2 x 0.3 m x 0.1 m; delta_p = delta_cp q with q = 0.5 rho U^2 = 0.5 x 1.225 x 4^2 = 9.8 Pa.
  const std::vector<double> force = data_array(wings, "CellData", "force"), area = data_array(wings, "CellData", "area");
  const std::vector<double> delta_p = data_array(wings, "CellData", "delta_p"), delta_cp = data_array(wings, "CellData", "delta_cp");
  ASSERT_EQ(force.size(), 3u * 24);
  Vec3 total = Vec3::Zero();
  for (int c = 0; c < 24; ++c) total += Vec3(force[3 * c], force[3 * c + 1], force[3 * c + 2]);
  EXPECT_LT((total - step3.totals.force_i).norm(), 1e-5 * step3.totals.force_i.norm()) << total.transpose();
  EXPECT_NEAR(std::accumulate(area.begin(), area.end(), 0.0), 0.06, 1e-7);
  for (int c = 0; c < 24; ++c) EXPECT_FLOAT_EQ(delta_p[c], delta_cp[c] * 9.8) << c;
  EXPECT_NEAR(data_array(wings, "FieldData", "TimeValue").at(0), 0.006, 1e-15);
  const std::string wake = read_text(run_dir / "vtk" / "wake_00003.vtp");
  EXPECT_EQ(step3.wings[0].wake_rows, 3);
  EXPECT_EQ(piece_count(wake, "NumberOfPolys"), 2 * 3 * 4);
  EXPECT_EQ(piece_count(wake, "NumberOfPoints"), 2 * 4 * 5);
}

TEST(VtkExport, ARunDirectoryWithoutSnapshotsIsAnInputErrorAndWritesNothing) {
  testing::ScratchDir dir;
  fs::create_directories(dir.path() / "run");
  const std::string message = testing::input_error([&] { export_run_vtk(dir.path() / "run"); });
  EXPECT_NE(message.find("snapshots.bin"), std::string::npos) << message;
  EXPECT_TRUE(fs::is_empty(dir.path() / "run"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);  // no staging left
}

}  // namespace
}  // namespace flapsim
