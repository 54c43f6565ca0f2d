// DIR/summary.json: what was run, how long it took, and the mean and rms of every force column over the
// last cycle (docs/outputs.md lists the fields).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/output/force_row.hpp"
#include "core/output/particle_wake_report.hpp"
#include "core/output/wing_beat.hpp"
#include "core/output/wings_csv.hpp"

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
  std::string loads_model;   // kLoadsModelNames (core/aero/aero_config.hpp)
  std::string leading_edge;  // kLeadingEdgeNames, resolved (the model's own when the case gives none)
  double speed = 0;       // U of [flow], m/s
  std::optional<double> frequency_hz;       // f of the motion; none for a fixed wing
  std::optional<double> reduced_frequency;  // k = pi f c / U, c = mean_chord; none for a fixed wing or hover
  double mean_chord = 0;                    // c = area / span of one wing, m
  double dynamic_pressure = 0;  // q_ref = 0.5 rho U_ref^2 of the coefficients, Pa
  double reference_area = 0;    // S, planform area of all wings, m^2
  WindAxes axes;                // of the freestream
  std::vector<std::string> warnings;
  std::vector<std::string> outputs;  // the files written into the output directory
  std::vector<ForceRow> rows;  // the steps done
  std::vector<std::string> wing_names;               // the rows of wings.csv at a step (wing_rows())
  std::vector<std::vector<WingForceRow>> wing_rows;  // per step done: one row per wing, in wing_names' order
  std::optional<WingBeatSummary> wing_beat;  // root-angle motions: the last wing beat (core/output/wing_beat.hpp)
  std::optional<ParticleWakeReport> particle_wake;  // wake model particles (core/output/particle_wake_report.hpp)
};

// Rows [first, rows) the statistics cover: the last round(period / dt) rows (all if fewer), or only the
// last row when the motion has no period.
std::size_t statistics_window_start(std::size_t rows, double period, double dt);

// The "units" block: the unit of every number field of the summary by name ("Fx": "N", "work": "J").
nlohmann::ordered_json summary_units();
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
