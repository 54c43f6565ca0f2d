// The wing-beat outputs (Smith 1996, Figs. 6-8): force direction, stroke means, the switching angle, the
// CSV columns, and a coupled moth run end to end.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/case/case_run.hpp"
#include "core/io/shipped_data.hpp"
#include "core/io/staged_output.hpp"
#include "core/output/aero_frames.hpp"
#include "core/output/snapshot_file.hpp"
#include "core/output/wing_beat.hpp"
#include "tests/core/test_case_files.hpp"

namespace flapsim {
namespace {

using testing::ScratchDir;

WingBeatRow row(int step, double phi_rate, const Vec3& aero) {
  WingBeatRow r;
  r.step = step;
  r.t = 0.001 * step;
  r.phi_rate = phi_rate;
  r.aero = aero;
  return r;
}

// Directions measured from forward horizontal (-x, thrust) towards +z (docs/outputs.md).
TEST(WingBeat, ForceDirectionFromForwardTowardsUp) {
  EXPECT_DOUBLE_EQ(force_direction_deg(Vec3(-1, 0, 0)), 0.0);
  EXPECT_DOUBLE_EQ(force_direction_deg(Vec3(0, 0, 2)), 90.0);
  EXPECT_DOUBLE_EQ(force_direction_deg(Vec3(1, 5, 1)), 135.0);  // y is out of the x-z plane
  EXPECT_DOUBLE_EQ(force_direction_deg(Vec3(0, 0, -1)), -90.0);
}

// Four downstroke rows lifting straight up, six upstroke rows pushing down and aft: the means, directions
// and the angle between them follow by hand.
TEST(WingBeat, StrokeMeansAndSwitchingAngle) {
  std::vector<WingBeatRow> rows{row(0, +1, Vec3(9, 0, 9))};  // before the beat: left out
  for (int k = 1; k <= 4; ++k) rows.push_back(row(k, -1, Vec3(0, 0, 1)));
  for (int k = 5; k <= 10; ++k) rows.push_back(row(k, +1, Vec3(0.5, 0, -0.5)));
  rows[3].converged = false;
  const WingBeatSummary s = summarize_wing_beat(rows, 1, 0.25);
  EXPECT_EQ(s.first_step, 1);
  EXPECT_EQ(s.last_step, 10);
  EXPECT_EQ(s.downstroke.steps, 4);
  EXPECT_EQ(s.upstroke.steps, 6);
  EXPECT_DOUBLE_EQ(s.downstroke.vertical, 1.0);
  EXPECT_DOUBLE_EQ(s.downstroke.direction_deg, 90.0);
  EXPECT_DOUBLE_EQ(s.upstroke.horizontal, 0.5);
  EXPECT_DOUBLE_EQ(s.upstroke.direction_deg, -135.0);
  EXPECT_DOUBLE_EQ(s.switching_angle_deg, 135.0);  // 90 - (-135) = 225, the other way round 135
  EXPECT_DOUBLE_EQ(s.beat.vertical, (4 * 1.0 - 6 * 0.5) / 10);
  EXPECT_DOUBLE_EQ(s.upstroke.magnitude, std::sqrt(0.5));
  EXPECT_DOUBLE_EQ(s.peak_magnitude, 1.0);
  EXPECT_DOUBLE_EQ(s.work, 0.25);
  EXPECT_EQ(s.nonconverged_steps, 1);
  EXPECT_FALSE(s.inertial);
}

TEST(WingBeat, CsvColumns) {
  ScratchDir dir;
  const auto file = dir.path() / "wing_beat.csv";
  {
    WingBeatCsvWriter w(file);
    WingBeatRow r = row(3, -2, Vec3(-1, 0, 1));
    r.phi = M_PI / 4;
    r.iterations = 5;
    w.write(r);
    r.inertial = Vec3(1, 2, 3);
    r.converged = false;
    w.write(r);
  }
  std::ifstream in(file);
  std::string header, first, second;
  std::getline(in, header);
  std::getline(in, first);
  std::getline(in, second);
  EXPECT_EQ(header, "step,t,phi_deg,stroke,F_vertical,F_horizontal,F_magnitude,F_direction_deg,Fi_x,Fi_y,Fi_z,"
                    "tip_deflection,iterations,converged");
  // Floats as floats (1.0, not 1), each in its shortest exact form: |(-1, 1)| = sqrt(2) = 1.4142135623730951.
  EXPECT_EQ(first, "3,0.003,45.0,down,1.0,-1.0,1.4142135623730951,45.0,,,,0.0,5,1");
  EXPECT_EQ(second, "3,0.003,45.0,down,1.0,-1.0,1.4142135623730951,45.0,1.0,2.0,3.0,0.0,5,0");
}

// A coarse three-beat free moth run: every step converges, the wing deflects (a few mm at most for a
// 5 cm wing), the snapshots carry the deflection, and the inertial force averages out over the last beat
// (the mean of m a_cg over a period of a periodic motion is zero: momentum returns to its start; 1e-6
// of the peak leaves room for the harmonics the 20 samples alias).
TEST(WingBeat, FreeMothRunConvergesAndReportsTheBeat) {
  ScratchDir dir;
  std::ifstream in(asset_path("cases/manduca_free.toml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string spec_text = text.str();
  const auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = spec_text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    spec_text.replace(at, from.size(), to);
  };
  replace("chordwise = 6", "chordwise = 3");
  replace("spanwise = 12", "spanwise = 6");
  replace("steps_per_cycle = 40", "steps_per_cycle = 20");
  CaseRun run(parse_case(spec_text, asset_path("cases/manduca_free.toml")));
  StagedOutput out(dir.path() / "out");
  const RunSummary summary = run.run(out, {});
  ASSERT_EQ(summary.status, "ok") << summary.error;
  ASSERT_TRUE(summary.wing_beat);
  const WingBeatSummary& beat = *summary.wing_beat;
  EXPECT_EQ(beat.nonconverged_steps, 0);
  EXPECT_EQ(beat.last_step - beat.first_step + 1, 20);
  EXPECT_GE(beat.coupling_iterations, 2 * 20);  // every step iterates at least once past its first solve
  EXPECT_GT(beat.downstroke.vertical, 0.0);     // Smith 1996, Fig. 6: the downstroke lifts
  ASSERT_TRUE(beat.inertial);
  EXPECT_GT(beat.inertial_peak, 0.0);
  EXPECT_LT(std::abs(beat.inertial->vertical), 1e-6 * beat.inertial_peak);
  EXPECT_LT(std::abs(beat.inertial->horizontal), 1e-6 * beat.inertial_peak);
  out.commit();
  const SnapshotReader reader(dir.path() / "out" / "snapshots.bin");
  const AeroSnapshot last = aero_snapshot(reader.frame(reader.frames() - 1), reader.metadata());
  ASSERT_EQ(last.wings.front().deflection.size(), std::size_t{4 * 7});
  double largest = 0;
  for (double w : last.wings.front().deflection) largest = std::max(largest, std::abs(w));
  EXPECT_GT(largest, 1e-5);
  EXPECT_LT(largest, 5e-3);
  EXPECT_EQ(last.wings.back().deflection, last.wings.front().deflection);  // the mirror image

  // The structural nodes' translation (u, v, w) in {a}: none at the clamped root, only w on the paper's
  // freedoms, its largest |w| the tip_deflection of the step's wing_beat.csv row.
  const WingSnapshot& right = last.wings.front();
  ASSERT_TRUE(right.structure);
  ASSERT_EQ(right.node_displacement.size(), right.structure->nodes.size());
  EXPECT_EQ(right.node_displacement[0], Vec3::Zero());  // nodes 1 and 2 of assets/moth/nodes.csv: the root
  EXPECT_EQ(right.node_displacement[1], Vec3::Zero());
  double largest_w = 0;
  for (const Vec3& d : right.node_displacement) {
    EXPECT_EQ(d.head<2>(), Vec2::Zero());
    largest_w = std::max(largest_w, std::abs(d.z()));
  }
  std::ifstream beat_csv(dir.path() / "out" / "wing_beat.csv");
  std::string line, last_row;
  while (std::getline(beat_csv, line)) last_row = line;
  std::stringstream cells(last_row);
  std::string cell;
  for (int column = 0; column <= 11; ++column) std::getline(cells, cell, ',');  // tip_deflection
  EXPECT_NEAR(largest_w, std::stod(cell), 1e-6 * std::stod(cell));              // float32 in the snapshot
  EXPECT_EQ(last.wings.back().node_displacement, right.node_displacement);
}

}  // namespace
}  // namespace flapsim
