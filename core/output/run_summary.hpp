// DIR/summary.json: what was run, how long it took, and the mean and rms of every force column over the
// last cycle (docs/outputs.md lists the fields).
#pragma once

#include <optional>

#include "core/output/wing_beat.hpp"

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/output/force_row.hpp"
#include "core/output/particle_wake_report.hpp"

namespace flapsim {

struct RunSummary {
  std::string case_name;
  std::filesystem::path case_file;
  std::string status = "ok";  // "ok", "numerical_error" or "interrupted"
  std::string error;          // why it is not "ok": the NumericalError's message, or the signal and step
  int signal = 0;             // "interrupted": the signal that stopped the run
  double wall_time_s = 0;
  int threads = 1;
  int steps = 0;          // asked for
  double dt = 0;          // s
  double period = 0;      // s of the motion; infinity for a fixed wing
  double dynamic_pressure = 0;  // q_ref = 0.5 rho U_ref^2 of the coefficients, Pa
  double reference_area = 0;    // S, planform area of all wings, m^2
  WindAxes axes;                // of the freestream
  std::vector<std::string> warnings;
  std::vector<std::string> outputs;  // the files written into the output directory
  std::vector<ForceRow> rows;  // the steps done
  std::optional<WingBeatSummary> wing_beat;  // root-angle motions: the last wing beat (core/output/wing_beat.hpp)
  std::optional<ParticleWakeReport> particle_wake;  // wake model particles (core/output/particle_wake_report.hpp)
};

// Rows [first, rows) the statistics cover: the last round(period / dt) rows (all if fewer), or only the
// last row when the motion has no period.
std::size_t statistics_window_start(std::size_t rows, double period, double dt);

nlohmann::ordered_json summary_json(const RunSummary& run);  // fields in the order docs/outputs.md shows
void write_summary_json(const std::filesystem::path& file, const RunSummary& run);

// What a finished run's summary.json says of the run: where it came from and how it ended.
struct RunRecord {
  std::string case_name;
  std::filesystem::path case_file;  // as the run was given it (relative to where it was run)
  std::string status;               // RunSummary::status
  int steps_completed = 0;
};
// Throws InputError naming the file when it is missing, not JSON, or lacks these fields.
RunRecord read_run_record(const std::filesystem::path& summary_json_file);

}  // namespace flapsim
