// `flapsim sweep`'s work (core/case/sweep_job.hpp) on a tiny case: the same files whatever the number of
// cases at once, each case what a run of the case with its values gives, a re-run that runs nothing, a
// resumed sweep, and the bad inputs of issue 17 (a bad value, a directory of another sweep) refused with
// nothing written or lost.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/case/case_run.hpp"
#include "core/case/sweep_job.hpp"
#include "tests/core/test_case_files.hpp"

namespace flapsim {
namespace {

namespace fs = std::filesystem;
using testing::input_error;

// A rectangular pair, 3 x 2 panels, a prescribed wake, 4 steps: milliseconds a case.
const char* kCase = R"(name = "tiny"
[flow]
speed = 4.0
alpha_deg = 5.0
[wing]
span = 0.6
chord = 0.1
symmetric = true
[lattice]
chordwise = 3
spanwise = 2
[wake]
model = "prescribed"
[time]
dt = 0.002
steps = 4
)";

const char* kSweep = R"(case = "tiny.toml"
[vary]
flow.speed = [4.0, 5.0, 6.0]
lattice.spanwise = [2, 3]
)";

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class SweepJobTest : public ::testing::Test {
 protected:
  SweepJobTest() {
    dir_.write("tiny.toml", kCase);
    sweep_file_ = dir_.write("sweep.toml", kSweep);
  }
  SweepResult sweep(const std::string& out, int jobs) const {
    SweepJob job;
    job.sweep_file = sweep_file_;
    job.output_dir = dir_.path() / out;
    job.jobs = jobs;
    return run_sweep(job);
  }
  const fs::path& dir() const { return dir_.path(); }
  const fs::path& sweep_file() const { return sweep_file_; }

 private:
  testing::ScratchDir dir_;
  fs::path sweep_file_;
};

TEST_F(SweepJobTest, TheFilesDoNotDependOnTheCasesRunAtOnce) {
  const SweepResult one = sweep("one", 1), three = sweep("three", 3);
  EXPECT_EQ(one.ran, 6);
  EXPECT_EQ(three.ran, 6);
  EXPECT_EQ(one.skipped, 0);
  const std::string table = read_text(dir() / "one" / "sweep.csv");
  EXPECT_EQ(table, read_text(dir() / "three" / "sweep.csv"));
  for (int c = 0; c < 6; ++c)
    EXPECT_EQ(read_text(dir() / "one" / "cases" / sweep_case_name(c) / "forces.csv"),
              read_text(dir() / "three" / "cases" / sweep_case_name(c) / "forces.csv")) << c;
  std::istringstream lines(table);
  std::string header, first;
  std::getline(lines, header);
  std::getline(lines, first);
  EXPECT_EQ(header.rfind("case,flow.speed,lattice.spanwise,status,speed,frequency,reduced_frequency,mean_Fx,", 0), 0u)
      << header;
  EXPECT_EQ(first.rfind("000,4,2,ok,4.0,,,", 0), 0u) << first;  // a fixed wing: no frequency
  ASSERT_EQ(one.rows.size(), 6u);
  EXPECT_EQ(one.rows[3].values, (std::vector<std::string>{"5", "3"}));
}

// Case 003 is the case run on its own with flow.speed = 5 and lattice.spanwise = 3, on one thread.
TEST_F(SweepJobTest, ACaseIsTheRunOfTheCaseWithItsValues) {
  const SweepResult result = sweep("out", 2);
  CaseRun run(load_case(dir() / "tiny.toml", toml::table{{"flow.speed", 5.0}, {"lattice.spanwise", 3}}));
  {
    StagedOutput out(dir() / "alone");
    CaseRunOptions options;
    options.snapshots = false;
    run.run(out, options);
    out.commit();
  }
  EXPECT_EQ(read_text(dir() / "out" / "cases" / "003" / "forces.csv"), read_text(dir() / "alone" / "forces.csv"));
  const auto summary = nlohmann::json::parse(read_text(dir() / "alone" / "summary.json"));
  const std::vector<std::string> columns = sweep_output_columns();
  const SweepRow& row = result.rows[3];
  const auto column = [&](const std::string& name) {
    return row.outputs[std::find(columns.begin(), columns.end(), name) - columns.begin()];
  };
  EXPECT_EQ(column("speed"), 5.0);
  EXPECT_EQ(column("mean_Fz"), summary["mean"]["Fz"].get<double>());
  EXPECT_EQ(column("rms_CL"), summary["rms"]["CL"].get<double>());
  EXPECT_NE(column("mean_Fz"), 0.0);
}

TEST_F(SweepJobTest, ARerunRunsNothingAndAnUnfinishedSweepResumes) {
  sweep("out", 2);
  const std::string table = read_text(dir() / "out" / "sweep.csv");
  const SweepResult again = sweep("out", 2);
  EXPECT_EQ(again.ran, 0);
  EXPECT_EQ(again.skipped, 6);
  EXPECT_EQ(read_text(dir() / "out" / "sweep.csv"), table);
  // As a sweep stopped before cases 002 and 005 had ended leaves it: no directory of theirs.
  fs::remove_all(dir() / "out" / "cases" / "002");
  fs::remove_all(dir() / "out" / "cases" / "005");
  const SweepResult resumed = sweep("out", 2);
  EXPECT_EQ(resumed.ran, 2);
  EXPECT_EQ(resumed.skipped, 4);
  EXPECT_EQ(read_text(dir() / "out" / "sweep.csv"), table);
}

TEST_F(SweepJobTest, ADirectoryOfAnotherSweepOrOfOtherFilesIsRefusedUntouched) {
  sweep("out", 1);
  const std::string table = read_text(dir() / "out" / "sweep.csv");
  std::string other = kSweep;
  other.replace(other.find("6.0"), 3, "7.0");
  std::ofstream(sweep_file()) << other;
  EXPECT_EQ(input_error([&] { sweep("out", 1); }),
            (dir() / "out" / "sweep.json").string() + ": holds another sweep (its case file, mode or [vary] differ): "
            "give another -o DIR, or remove this one to start again");
  EXPECT_EQ(read_text(dir() / "out" / "sweep.csv"), table);
  EXPECT_TRUE(fs::exists(dir() / "out" / "cases" / "005" / "summary.json"));
  std::ofstream(dir() / "tiny.toml", std::ios::app) << "# edited\n";  // the case changed: another sweep too
  std::ofstream(sweep_file()) << kSweep;
  EXPECT_NE(input_error([&] { sweep("out", 1); }).find("holds another sweep"), std::string::npos);
  fs::create_directories(dir() / "run");
  std::ofstream(dir() / "run" / "forces.csv") << "step\n";
  EXPECT_EQ(input_error([&] { sweep("run", 1); }),
            (dir() / "run").string() + ": holds files but no sweep.json: give an empty or new directory to -o");
}

TEST_F(SweepJobTest, ABadValueNamesTheSweepAndTheCaseAndWritesNothing) {
  std::ofstream(sweep_file()) << "case = \"tiny.toml\"\n[vary]\nflow.speed = [4.0, -1.0]\n";
  EXPECT_EQ(input_error([&] { sweep("out", 1); }),
            sweep_file().string() + ":3: [vary]: case 001 (flow.speed = -1): " + (dir() / "tiny.toml").string() +
                ": override flow.speed: expected a number in [0, 10000] (m/s; 0: hover), got -1");
  std::ofstream(sweep_file()) << "case = \"tiny.toml\"\n[vary]\nflow.sped = [4.0]\n";
  EXPECT_NE(input_error([&] { sweep("out", 1); }).find("override flow.sped: unknown key 'sped' (did you mean 'speed'?)"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(dir() / "out"));
}

// mode = "refine" over the lattice's chordwise count (docs/sweeps.md): the three levels' rows, then the
// order and the extrapolated value of each mean by Richardson's formulas, written out here again.
TEST_F(SweepJobTest, ARefineSweepEndsWithTheOrderAndTheExtrapolatedMeans) {
  std::ofstream(sweep_file()) << "case = \"tiny.toml\"\nmode = \"refine\"\n[vary]\nlattice.chordwise = [2, 4, 8]\n";
  const SweepResult result = sweep("out", 2);
  ASSERT_EQ(result.rows.size(), 3u);
  ASSERT_EQ(result.richardson.size(), 2u);
  std::istringstream table(read_text(dir() / "out" / "sweep.csv"));
  std::vector<std::string> lines;
  for (std::string line; std::getline(table, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 6u);
  EXPECT_EQ(lines[4].rfind("order,,richardson,,,,", 0), 0u) << lines[4];  // speed, frequency, k: no order
  EXPECT_EQ(lines[5].rfind("extrapolated,,richardson,,,,", 0), 0u) << lines[5];
  const std::vector<std::string> columns = sweep_output_columns();
  const std::size_t cl = std::find(columns.begin(), columns.end(), "mean_CL") - columns.begin();
  const double f3 = result.rows[0].outputs[cl], f2 = result.rows[1].outputs[cl], f1 = result.rows[2].outputs[cl];
  const double p = std::log((f3 - f2) / (f2 - f1)) / std::log(2.0);
  EXPECT_TRUE(std::isfinite(p)) << f1 << " " << f2 << " " << f3;
  EXPECT_DOUBLE_EQ(result.richardson[0].outputs[cl], p);
  EXPECT_DOUBLE_EQ(result.richardson[1].outputs[cl], f1 + (f1 - f2) / (std::pow(2.0, p) - 1.0));
  const std::size_t rms = std::find(columns.begin(), columns.end(), "rms_CL") - columns.begin();
  EXPECT_TRUE(std::isnan(result.richardson[0].outputs[rms]));  // means only
}

// Halving dt of a case whose length is a number of steps would end the finer levels earlier.
TEST_F(SweepJobTest, ARefineSweepOfLevelsEndingAtDifferentTimesIsRefused) {
  std::ofstream(sweep_file()) << "case = \"tiny.toml\"\nmode = \"refine\"\n[vary]\ntime.dt = [0.002, 0.001, 0.0005]\n";
  EXPECT_EQ(input_error([&] { sweep("out", 1); }),
            sweep_file().string() + ":4: [vary] time.dt: the levels end at different times (0.006 s, 0.003 s): give "
                                    "the case's length in time.cycles, not time.steps");
  EXPECT_FALSE(fs::exists(dir() / "out"));
}

}  // namespace
}  // namespace flapsim
