// The loads through a case file: [loads] reaches the solver and summary.json, suction.csv holds each strip's
// leading-edge suction, and a plunging plate run from a case file gives Garrick's mean thrust.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/aero/classical_theory.hpp"
#include "core/case/case_run.hpp"
#include "core/io/csv_table.hpp"
#include "tests/core/test_case_files.hpp"

namespace flapsim {
namespace {

// A nearly 2-D plate (span 1e4 chords, symmetric) plunging z = h0 sin(2 pi f t), h0 = c / 10, at reduced
// frequency k = omega b / U (U = 1, c = 0.1 m, b = c / 2, so f = 10 k / pi; the span, 1000 m, is the longest
// a case may give): the large-aspect-ratio limit of
// ValidationUnsteady's heave, 40 steps a cycle, `cycles` cycles; summary.json's means cover the last.
std::string plunge_case(double k, const std::string& loads, int cycles = 4) {
  return R"(
[flow]
speed = 1.0
[wing]
span = 1000.0
chord = 0.1
symmetric = true
[lattice]
chordwise = 12
spanwise = 6
spacing_spanwise = "cosine"
[loads]
)" + loads + R"(
[motion]
kind = "heave"
frequency_hz = )" + std::to_string(10 * k / M_PI) + R"(
amplitude = 0.01
[wake]
model = "prescribed"
[time]
steps_per_cycle = 40
cycles = )" + std::to_string(cycles) + "\n";
}

struct RunFiles {
  nlohmann::json summary;
  CsvTable forces;
  std::optional<CsvTable> suction;  // written only when the loads compute it
};

RunFiles run_case(const std::string& text) {
  testing::ScratchDir dir;
  const auto file = dir.write("plunge.toml", text);
  {
    StagedOutput out(dir.path() / "run");
    CaseRunOptions options;
    options.snapshots = false;
    CaseRun(load_case(file)).run(out, options);
    out.commit();
  }
  RunFiles r{nlohmann::json::parse(std::ifstream(dir.path() / "run/summary.json")),
             CsvTable::read((dir.path() / "run/forces.csv").string()), std::nullopt};
  if (std::filesystem::exists(dir.path() / "run/suction.csv"))
    r.suction = CsvTable::read((dir.path() / "run/suction.csv").string());
  return r;
}

TEST(CaseLoads, TheLoadsKeysReachTheSolver) {
  const auto config = [](const std::string& loads) {
    const CaseSpec spec = parse_case(plunge_case(0.5, loads), "/cases/plunge.toml");
    return aero_config(spec, build_case_model(spec));
  };
  const AeroConfig plain = config("");
  EXPECT_EQ(plain.loads, LoadsModel::pressure);
  EXPECT_FALSE(plain.leading_edge.has_value());  // the model's own
  const AeroConfig vortex = config("model = \"vortex\"\nleading_edge = \"polhamus\"");
  EXPECT_EQ(vortex.loads, LoadsModel::vortex);
  EXPECT_EQ(vortex.leading_edge, LeadingEdge::polhamus);
}

TEST(CaseLoads, GarrickMeanThrustFromACaseFile) {
  // Garrick (1936, NACA Report 567), with leading-edge suction: C_T = pi k^2 (h0/b)^2 (F^2 + G^2). The vortex
  // loads carry the suction: within 5 % for k = 0.25 to 1 (12 chordwise panels; docs/aero.md). The pressure
  // loads of a flat plunging plate are normal to it: no thrust (to round-off).
  // Propulsive efficiency below 1: thrust power T U under the power done on the air.
  for (double k : {0.25, 0.5, 1.0}) {
    const RunFiles vortex = run_case(plunge_case(k, "model = \"vortex\""));
    const RunFiles pressure = run_case(plunge_case(k, ""));
    const double qS = 0.5 * 1.225 * 1.0 * 1.0 * 100.0;
    const double ct = garrick_plunge_thrust(k, 0.1 / 0.5);
    const double thrust = -vortex.summary["mean"]["Fx"].get<double>() / qS;
    EXPECT_NEAR(thrust / ct, 1.0, 0.05) << "k = " << k;
    EXPECT_NEAR(pressure.summary["mean"]["Fx"].get<double>() / qS / ct, 0.0, 1e-12) << "k = " << k;
    EXPECT_LT(thrust, pressure.summary["mean"]["power"].get<double>() / qS) << "k = " << k;
    EXPECT_EQ(vortex.summary["loads"]["model"], "vortex");
    EXPECT_EQ(vortex.summary["loads"]["leading_edge"], "attached");
    EXPECT_EQ(pressure.summary["loads"]["model"], "pressure");
    EXPECT_EQ(pressure.summary["loads"]["leading_edge"], "none");
  }
}

TEST(CaseLoads, SuctionCsvHoldsEveryStripAndCarriesTheThrust) {
  // A plunging flat plate's panel forces are normal to it but for the suction, which lies along it (in x):
  // at every step the strips' Sx add up to forces.csv's Fx (both wings, 10 digits written).
  const RunFiles r = run_case(plunge_case(0.5, "model = \"vortex\"", 1));
  ASSERT_TRUE(r.suction.has_value());
  const CsvTable& suction = *r.suction;
  const std::size_t steps = r.forces.rows(), strips = 6;
  ASSERT_EQ(steps, 41u);
  ASSERT_EQ(suction.rows(), steps * 2 * strips);  // the right wing and its mirror image
  std::map<long, double> sum, sum_abs;
  for (std::size_t row = 0; row < suction.rows(); ++row) {
    const double sx = suction.number(row, "Sx");
    sum[suction.integer(row, "step")] += sx;
    sum_abs[suction.integer(row, "step")] += std::abs(sx);
    EXPECT_GT(suction.number(row, "y"), 0.0);  // in each wing's own axes
    EXPECT_LT(suction.number(row, "y"), 500.0);
  }
  for (std::size_t row = 0; row < steps; ++row) {
    const long step = r.forces.integer(row, "step");
    const double fx = r.forces.number(row, "Fx");
    EXPECT_NEAR(sum[step], fx, 2e-9 * (sum_abs[step] + std::abs(fx))) << "step " << step;
  }
  EXPECT_EQ(suction.text(0, "wing"), "right");
  const auto outputs = r.summary["outputs"];
  EXPECT_NE(std::find(outputs.begin(), outputs.end(), "suction.csv"), outputs.end());
  EXPECT_FALSE(run_case(plunge_case(0.5, "", 1)).suction.has_value());  // pressure loads compute none
}

TEST(CaseLoads, VortexLoadsWithTheParticleWake) {
  // The vortex loads take the particles' velocity at every bound segment: a short plate (4 chords, 4 x 4
  // panels) plunging at k = 0.5, its lattice wake two rows long and the rest particles, gives a finite
  // thrust at every step and a mean thrust over the last of 2 cycles; the pressure loads none (to round-off).
  std::string text = plunge_case(0.5, "model = \"vortex\"", 2);
  const auto edit = [&](const std::string& from, const std::string& to) { text.replace(text.find(from), from.size(), to); };
  edit("span = 1000.0", "span = 0.4");
  edit("chordwise = 12\nspanwise = 6", "chordwise = 4\nspanwise = 4");
  edit("steps_per_cycle = 40", "steps_per_cycle = 16");
  edit("model = \"prescribed\"", "model = \"particles\"\nlattice_rows = 2");
  const RunFiles r = run_case(text);
  ASSERT_EQ(r.forces.rows(), 33u);
  for (std::size_t row = 0; row < r.forces.rows(); ++row)
    for (const char* column : {"Fx", "Fz", "power"}) EXPECT_TRUE(std::isfinite(r.forces.number(row, column))) << row;
  EXPECT_GT(r.summary["particle_wake"]["particles"].get<int>(), 0);
  EXPECT_EQ(r.summary["loads"]["model"], "vortex");
  const double qS = 0.5 * 1.225 * 0.4 * 0.1;
  EXPECT_GT(-r.summary["mean"]["Fx"].get<double>() / qS, 0.0);
  text.replace(text.find("model = \"vortex\""), 16, "");
  EXPECT_NEAR(run_case(text).summary["mean"]["Fx"].get<double>() / qS, 0.0, 1e-12);
}

}  // namespace
}  // namespace flapsim
