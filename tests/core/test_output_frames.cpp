// snapshots.bin frames of an AeroSnapshot: every array the renderer reads comes back as it was written
// (float32 geometry to float precision, float64 loads exactly).
#include <gtest/gtest.h>

#include <memory>

#include "core/output/aero_frames.hpp"
#include "test_case_files.hpp"

namespace flapsim {
namespace {

WingSnapshot wing(int n_chord, int n_span, int wake_rows, bool image, double offset) {
  WingSnapshot w;
  w.name = image ? "right (mirror)" : "right";
  w.image = image;
  w.n_chord = n_chord, w.n_span = n_span, w.wake_rows = wake_rows;
  for (int n = 0; n < (n_chord + 1) * (n_span + 1); ++n) w.corners.emplace_back(0.25 * n, offset, -0.5 * n);
  for (int p = 0; p < n_chord * n_span; ++p) w.circulation.push_back(0.125 * p), w.delta_cp.push_back(-0.5 * p);
  for (int n = 0; n < (wake_rows + 1) * (n_span + 1); ++n) w.wake_nodes.emplace_back(1.0 + n, offset, 0.0);
  for (int p = 0; p < wake_rows * n_span; ++p) w.wake_circulation.push_back(2.0 - p);
  w.loads.force_i = Vec3(0.1, offset / 3, 1.0 / 7);
  w.loads.moment_i = Vec3(-1e-7, 2e-7, 1.0 / 3);
  w.loads.power = 0.3;
  return w;
}

AeroSnapshot snapshot() {
  AeroSnapshot s;
  s.step = 4;
  s.time = 0.0625;
  s.wings = {wing(2, 3, 4, false, 1.0), wing(2, 3, 4, true, -1.0)};
  s.totals.force_i = Vec3(0.2, 0, 2.0 / 7);
  s.totals.moment_i = Vec3(0, 4e-7, 0);
  s.totals.lift = 2.0 / 7, s.totals.drag = 0.2, s.totals.side = 0;
  s.totals.CL = 0.9, s.totals.CD = 0.05, s.totals.CY = 0;
  s.totals.power = 0.6;
  return s;
}

TEST(AeroFrames, MetadataNamesEveryWing) {
  const auto m = aero_frames_metadata(snapshot(), "tiny", 0.015625, 12);
  EXPECT_EQ(m["case"], "tiny");
  EXPECT_EQ(m["steps"], 12);
  ASSERT_EQ(m["wings"].size(), 2u);
  EXPECT_EQ(m["wings"][1]["image"], true);
  EXPECT_EQ(m["wings"][1]["n_span"], 3);
}

TEST(AeroFrames, ArraysHaveTheDocumentedShapes) {
  const SnapshotFrame f = aero_frame(snapshot());
  EXPECT_EQ(f.step, 4);
  EXPECT_EQ(f.find("wing1.corners")->dims, (std::vector<std::uint32_t>{3, 4, 3}));
  EXPECT_EQ(f.find("wing0.circulation")->dims, (std::vector<std::uint32_t>{2, 3}));
  EXPECT_EQ(f.find("wing0.wake_nodes")->dims, (std::vector<std::uint32_t>{5, 4, 3}));
  EXPECT_EQ(f.find("wing0.wake_circulation")->dims, (std::vector<std::uint32_t>{4, 3}));
  EXPECT_EQ(f.find("wing0.force")->type, SnapshotType::Float64);
  EXPECT_EQ(f.find("wing0.corners")->type, SnapshotType::Float32);
  EXPECT_EQ(f.find("coefficients")->values, (std::vector<double>{0.9, 0.05, 0}));
}

TEST(AeroFrames, SnapshotRoundTripsThroughTheFile) {
  testing::ScratchDir dir;
  const AeroSnapshot in = snapshot();
  {
    SnapshotWriter w(dir.path() / "s.bin", aero_frames_metadata(in, "tiny", 0.015625, 12));
    w.write(aero_frame(in));
  }
  const SnapshotReader r(dir.path() / "s.bin");
  const AeroSnapshot out = aero_snapshot(r.frame(0), r.metadata());
  EXPECT_EQ(out.step, 4);
  EXPECT_DOUBLE_EQ(out.time, 0.0625);
  ASSERT_EQ(out.wings.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const WingSnapshot &a = in.wings[k], &b = out.wings[k];
    EXPECT_EQ(b.name, a.name);
    EXPECT_EQ(b.image, a.image);
    EXPECT_EQ(b.wake_rows, 4);
    ASSERT_EQ(b.corners.size(), a.corners.size());
    for (std::size_t n = 0; n < a.corners.size(); ++n) EXPECT_EQ(b.corners[n], a.corners[n]);  // exact in float32
    EXPECT_EQ(b.circulation, a.circulation);
    EXPECT_EQ(b.delta_cp, a.delta_cp);
    EXPECT_EQ(b.wake_nodes, a.wake_nodes);
    EXPECT_EQ(b.wake_circulation, a.wake_circulation);
    EXPECT_EQ(b.loads.force_i, a.loads.force_i);  // float64: every bit
    EXPECT_EQ(b.loads.moment_i, a.loads.moment_i);
    EXPECT_EQ(b.loads.power, a.loads.power);
  }
  EXPECT_EQ(out.totals.force_i, in.totals.force_i);
  EXPECT_EQ(out.totals.lift, in.totals.lift);
  EXPECT_EQ(out.totals.CL, in.totals.CL);
  EXPECT_EQ(out.totals.power, in.totals.power);
}

TEST(AeroFrames, ParticlesRoundTripAndAreAbsentWithoutAny) {
  AeroSnapshot in = snapshot();
  EXPECT_EQ(aero_frame(in).find("particles.sigma"), nullptr);  // the lattice wakes write no particle arrays
  in.particles.add(Vec3(0.5, 0.25, -1.0), Vec3(1e-6, -2e-6, 0.5e-6), 0.004);
  in.particles.add(Vec3(1.5, -0.75, 2.0), Vec3(0, 0, -3e-6), 0.008);
  const SnapshotFrame f = aero_frame(in);
  EXPECT_EQ(f.find("particles.position")->dims, (std::vector<std::uint32_t>{2, 3}));
  EXPECT_EQ(f.find("particles.alpha")->dims, (std::vector<std::uint32_t>{2, 3}));
  EXPECT_EQ(f.find("particles.sigma")->dims, (std::vector<std::uint32_t>{2}));
  const AeroSnapshot out = aero_snapshot(f, aero_frames_metadata(in, "tiny", 0.015625, 12));
  ASSERT_EQ(out.particles.size(), 2);
  EXPECT_EQ(out.particles.x, in.particles.x);  // exact in float32
  EXPECT_EQ(out.particles.z, in.particles.z);
  EXPECT_EQ(out.particles.az, in.particles.az);
  for (int p = 0; p < 2; ++p) {
    EXPECT_FLOAT_EQ(out.particles.ax[p], in.particles.ax[p]);
    EXPECT_FLOAT_EQ(out.particles.ay[p], in.particles.ay[p]);
    EXPECT_FLOAT_EQ(out.particles.sigma[p], in.particles.sigma[p]);
  }
}

// The right wing and its image with a two-node, one-vein structure, the right wing displaced and placed.
AeroSnapshot with_structure() {
  AeroSnapshot s = snapshot();
  auto structure = std::make_shared<WingStructure>();
  structure->nodes = {Vec3(0.001, 0, 0), Vec3(0.002, 0.05, 0)};
  structure->veins = {{0, 1}};
  for (WingSnapshot& w : s.wings) w.structure = structure;
  s.wings[0].node_displacement = {Vec3::Zero(), Vec3(0.25, -0.5, 0.125)};  // exact in float32
  s.wings[0].placement.T_ia = Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  s.wings[0].placement.origin = Vec3(0.1, 1.0 / 3, -0.2);
  return s;
}

TEST(AeroFrames, StructureAndNodeDisplacementRoundTrip) {
  const AeroSnapshot in = with_structure();
  const nlohmann::json metadata = aero_frames_metadata(in, "tiny", 0.015625, 12);
  const SnapshotFrame f = aero_frame(in);
  EXPECT_EQ(f.find("wing0.node_displacement")->dims, (std::vector<std::uint32_t>{2, 3}));
  EXPECT_EQ(f.find("wing0.placement")->dims, (std::vector<std::uint32_t>{4, 3}));
  EXPECT_FALSE(f.find("wing1.node_displacement"));  // the image at rest: no array
  const AeroSnapshot out = aero_snapshot(f, metadata);
  const WingSnapshot &a = in.wings[0], &b = out.wings[0];
  ASSERT_TRUE(b.structure);
  EXPECT_EQ(b.structure->nodes, a.structure->nodes);
  EXPECT_EQ(b.structure->veins, a.structure->veins);
  EXPECT_EQ(b.node_displacement, a.node_displacement);
  EXPECT_EQ(b.placement.T_ia, a.placement.T_ia);  // float64: every bit
  EXPECT_EQ(b.placement.origin, a.placement.origin);
  ASSERT_TRUE(out.wings[1].structure);
  EXPECT_TRUE(out.wings[1].node_displacement.empty());
}

// A file from before the structure and placement arrays still reads: no structure, identity placement.
TEST(AeroFrames, FilesWithoutStructureStillRead) {
  const AeroSnapshot in = snapshot();
  SnapshotFrame f = aero_frame(in);
  std::erase_if(f.arrays, [](const SnapshotArray& a) { return a.name.ends_with(".placement"); });
  const AeroSnapshot out = aero_snapshot(f, aero_frames_metadata(in, "tiny", 0.1, 1));
  for (const WingSnapshot& w : out.wings) {
    EXPECT_FALSE(w.structure);
    EXPECT_TRUE(w.node_displacement.empty());
    EXPECT_EQ(w.placement.T_ia, Mat3::Identity());
  }
  // With a structure in the metadata the placement is needed to draw it: its absence is named.
  const AeroSnapshot s = with_structure();
  SnapshotFrame g = aero_frame(s);
  std::erase_if(g.arrays, [](const SnapshotArray& a) { return a.name == "wing1.placement"; });
  EXPECT_EQ(testing::input_error([&] { aero_snapshot(g, aero_frames_metadata(s, "tiny", 0.1, 1)); }),
            "snapshot step 4: missing array 'wing1.placement'");
}

TEST(AeroFrames, AVeinOutsideTheNodesIsNamed) {
  const AeroSnapshot s = with_structure();
  nlohmann::json metadata = aero_frames_metadata(s, "tiny", 0.1, 1);
  metadata["wings"][0]["structure"]["veins"][0][1] = 2;
  EXPECT_EQ(testing::input_error([&] { aero_snapshot(aero_frame(s), metadata); }),
            "snapshot metadata, wing 0: a vein names node 2 of 2");
}

TEST(AeroFrames, MissingArrayIsNamed) {
  AeroSnapshot in = snapshot();
  SnapshotFrame f = aero_frame(in);
  f.arrays.erase(f.arrays.begin() + 2);  // wing0.delta_cp
  const std::string m = testing::input_error([&] { aero_snapshot(f, aero_frames_metadata(in, "tiny", 0.1, 1)); });
  EXPECT_EQ(m, "snapshot step 4: missing array 'wing0.delta_cp'");
}

}  // namespace
}  // namespace flapsim
