// Run outputs: wind axes and coefficients, forces.csv, summary.json statistics, snapshots.bin round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/io/csv_number.hpp"
#include "core/output/force_row.hpp"
#include "core/output/forces_csv.hpp"
#include "core/output/run_summary.hpp"
#include "core/output/snapshot_file.hpp"
#include "test_case_files.hpp"

namespace flapsim {
namespace {

using testing::ScratchDir;

TotalLoads loads(const Vec3& force, const Vec3& moment, double lift, double drag, double side, double qS,
                 double power) {
  TotalLoads l;
  l.force_i = force;
  l.moment_i = moment;
  l.lift = lift, l.drag = drag, l.side = side;
  l.CL = lift / qS, l.CD = drag / qS, l.CY = side / qS;
  l.power = power;
  return l;
}

TEST(ForceRow, ColumnsFollowTheHeader) {
  const ForceRow r{7, 0.25, loads(Vec3(1, 2, 3), Vec3(4, 5, 6), 3, 1, 2, 0.5, 8.0)};
  const auto c = r.columns();
  const std::array<double, 15> expected = {7, 0.25, 1, 2, 3, 4, 5, 6, 3, 1, 2, 6, 2, 4, 8};
  for (std::size_t i = 0; i < c.size(); ++i) EXPECT_DOUBLE_EQ(c[i], expected[i]) << ForceRow::kHeader[i];
  EXPECT_TRUE(r.finite());
  ForceRow nan = r;
  nan.loads.moment_i.y() = std::nan("");
  EXPECT_FALSE(nan.finite());
}

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ForcesCsv, HeaderIsExactAndEachRowIsOnDiskAsSoonAsWritten) {
  ScratchDir dir;
  const auto file = dir.path() / "forces.csv";
  ForcesCsvWriter writer(file);
  EXPECT_EQ(read_all(file), "step,t,Fx,Fy,Fz,Mx,My,Mz,L,D,Y,CL,CD,CY,power\n");
  writer.write({1, 0.001, loads(Vec3(0.5, 0, -1.25), Vec3::Zero(), -1.25, 0.5, 0, 1.0, 0.125)});
  EXPECT_EQ(read_all(file),
            "step,t,Fx,Fy,Fz,Mx,My,Mz,L,D,Y,CL,CD,CY,power\n"
            "1,0.001,0.5,0.0,-1.25,0.0,0.0,0.0,-1.25,0.5,0.0,-1.25,0.5,0.0,0.125\n");
}

// Every float column reads as a float (pandas gives it one dtype) and back to the same double.
TEST(CsvFloat, FloatsLookLikeFloatsAndReadBackExactly) {
  EXPECT_EQ(csv_float(0.0), "0.0");
  EXPECT_EQ(csv_float(-0.0), "-0.0");
  EXPECT_EQ(csv_float(100.0), "100.0");
  EXPECT_EQ(csv_float(0.1), "0.1");
  EXPECT_EQ(csv_float(1e-05), "1e-05");
  EXPECT_EQ(csv_float(-2.5e20), "-2.5e+20");
  for (const double v : {1.0 / 3.0, 9.127e-4, 0.01474123456789012, -123456789.125, 2.2250738585072014e-308})
    EXPECT_EQ(std::stod(csv_float(v)), v) << csv_float(v);
}

RunSummary sine_run(int rows, double period, double dt) {
  RunSummary run;
  run.case_name = "sine";
  run.case_file = "/cases/sine.toml";
  run.steps = rows;
  run.dt = dt;
  run.period = period;
  run.dynamic_pressure = 1.0;
  run.reference_area = 1.0;
  for (int k = 1; k <= rows; ++k) {
    const double t = k * dt, fz = 1 + std::sin(2 * M_PI * t / period);
    run.rows.push_back({k, t, loads(Vec3(0, 0, fz), Vec3::Zero(), fz, 0, 0, 1.0, 2.0)});
  }
  return run;
}

TEST(RunSummary, StatisticsCoverTheLastCycle) {
  EXPECT_EQ(statistics_window_start(149, 1 / 22.2, 9.127e-4), 100u);  // round(49.35) = 49 rows
  EXPECT_EQ(statistics_window_start(20, 1.0, 0.1), 10u);
  EXPECT_EQ(statistics_window_start(5, 1.0, 0.1), 0u);  // less than a cycle: all rows
  EXPECT_EQ(statistics_window_start(5, INFINITY, 0.1), 4u);  // fixed wing: the last row
}

// Fz = 1 + sin(2 pi t / T) sampled at 40 points of its last cycle: mean 1, rms sqrt(1 + 1/2) exactly
// (the discrete sums of sin and sin^2 over whole periods are 0 and n/2).
TEST(RunSummary, MeanAndRmsOfEveryColumn) {
  const auto j = summary_json(sine_run(100, 1.0, 0.025));
  EXPECT_EQ(j["case"]["name"], "sine");
  EXPECT_EQ(j["case"]["file"], "/cases/sine.toml");
  EXPECT_EQ(j["flapsim_version"], FLAPSIM_VERSION);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["steps"], 100);
  EXPECT_EQ(j["steps_completed"], 100);
  EXPECT_DOUBLE_EQ(j["dt"].get<double>(), 0.025);
  EXPECT_EQ(j["window"]["first_step"], 61);
  EXPECT_EQ(j["window"]["last_step"], 100);
  EXPECT_NEAR(j["mean"]["Fz"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(j["rms"]["Fz"].get<double>(), std::sqrt(1.5), 1e-12);
  EXPECT_NEAR(j["mean"]["CL"].get<double>(), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(j["mean"]["power"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(j["rms"]["Fx"].get<double>(), 0.0);
  EXPECT_EQ(j["mean"].size(), 13u);  // every column but step and t
  EXPECT_EQ(j["warnings"]["count"], 0);
}

TEST(RunSummary, FailedRunSaysWhy) {
  RunSummary run = sine_run(3, 1.0, 0.1);
  run.status = "numerical_error";
  run.error = "step 4: NaN in the circulation";
  run.warnings = {"less than one cycle"};
  const auto j = summary_json(run);
  EXPECT_EQ(j["status"], "numerical_error");
  EXPECT_EQ(j["error"], "step 4: NaN in the circulation");
  EXPECT_EQ(j["steps_completed"], 3);
  EXPECT_EQ(j["warnings"]["count"], 1);
}

SnapshotFrame frame(int step) {
  SnapshotFrame f;
  f.step = step;
  f.t = 0.5 * step;
  f.arrays.push_back({"vertices", SnapshotType::Float32, {2, 3}, {0, 1, 2, 3.5, 4, -5}});
  f.arrays.push_back({"force", SnapshotType::Float64, {3}, {0.1, 1.0 / 3.0, -1e-300}});
  f.arrays.push_back({"wake_rows", SnapshotType::Int32, {1}, {double(step)}});
  return f;
}

TEST(SnapshotFile, FramesRoundTrip) {
  ScratchDir dir;
  const auto file = dir.path() / "snapshots.bin";
  {
    SnapshotWriter w(file, {{"case", "test"}, {"wings", 2}});
    for (int k = 1; k <= 3; ++k) w.write(frame(k));
  }
  const SnapshotReader r(file);
  EXPECT_EQ(r.metadata()["case"], "test");
  EXPECT_EQ(r.metadata()["wings"], 2);
  ASSERT_EQ(r.frames(), 3u);
  const SnapshotFrame f = r.frame(1);
  EXPECT_EQ(f.step, 2);
  EXPECT_DOUBLE_EQ(f.t, 1.0);
  ASSERT_EQ(f.arrays.size(), 3u);
  const SnapshotArray* v = f.find("vertices");
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->dims, (std::vector<std::uint32_t>{2, 3}));
  EXPECT_EQ(v->values, (std::vector<double>{0, 1, 2, 3.5, 4, -5}));  // exact in float32
  const SnapshotArray* force = f.find("force");
  ASSERT_NE(force, nullptr);
  EXPECT_EQ(force->values, (std::vector<double>{0.1, 1.0 / 3.0, -1e-300}));  // float64 keeps every bit
  EXPECT_EQ(f.find("wake_rows")->values, (std::vector<double>{2}));
  EXPECT_EQ(f.find("nothing"), nullptr);
}

TEST(SnapshotFile, TruncatedLastFrameIsLeftOut) {
  ScratchDir dir;
  const auto file = dir.path() / "snapshots.bin";
  {
    SnapshotWriter w(file, nlohmann::json::object());
    w.write(frame(1));
    w.write(frame(2));
  }
  std::filesystem::resize_file(file, std::filesystem::file_size(file) - 5);
  const SnapshotReader r(file);
  EXPECT_EQ(r.frames(), 1u);
  EXPECT_EQ(r.frame(0).step, 1);
}

TEST(SnapshotFile, NotASnapshotFile) {
  ScratchDir dir;
  const auto file = dir.write("x.bin", "FLAPSNAQ and more bytes");
  const std::string m = testing::input_error([&] { SnapshotReader r(file); });
  EXPECT_EQ(m, file.string() + ": not a flapsim snapshot file (expected \"FLAPSNAP\" at the start)");
}

TEST(SnapshotFile, ArrayOfTheWrongSizeIsRefused) {
  ScratchDir dir;
  SnapshotWriter w(dir.path() / "s.bin", nlohmann::json::object());
  SnapshotFrame f;
  f.arrays.push_back({"bad", SnapshotType::Float32, {2, 2}, {1, 2, 3}});
  EXPECT_THROW(w.write(f), std::invalid_argument);
}

}  // namespace
}  // namespace flapsim
