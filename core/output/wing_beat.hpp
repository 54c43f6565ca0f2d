// The flapping-wing view of a run (Smith 1996, Figs. 6-8): per step, the vertical and horizontal
// aerodynamic force, the resultant's magnitude and direction, the inertial force and the coupling's work;
// over the last wing beat, the means of the downstroke and upstroke and the angle between their
// directions (the "switching pattern"). DIR/wing_beat.csv and summary.json's "wing_beat" (docs/outputs.md).
#pragma once

#include <array>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/common/types.hpp"

namespace flapsim {

struct WingBeatRow {
  static constexpr std::size_t kColumns = 14;
  static constexpr std::array<std::string_view, kColumns> kHeader = {
      "step",     "t",    "phi_deg", "stroke", "F_vertical",     "F_horizontal", "F_magnitude", "F_direction_deg",
      "Fi_x",     "Fi_y", "Fi_z",    "tip_deflection", "iterations", "converged"};
  static constexpr std::size_t kStroke = 3;                    // the column that holds a name, "down" or "up"
  static constexpr std::array<std::size_t, 3> kIntegers = {0, 12, 13};  // step, iterations, converged

  int step = 0;
  double t = 0;                     // s
  double phi = 0, phi_rate = 0;     // flap angle (rad) and rate (rad/s): phi_rate < 0 is the downstroke
  Vec3 aero = Vec3::Zero();         // aerodynamic force on all wings, {i}, N
  std::optional<Vec3> inertial;     // inertial (d'Alembert) force on all wings, {i}, N; with a structure
  double tip_deflection = 0;        // largest |w| of the structural nodes, m (free wing)
  int iterations = 0;               // coupling solves made this step (free wing; 1 otherwise)
  bool converged = true;

  // The columns of wing_beat.csv in header order: stroke 1 on the downstroke (phi_rate < 0), 0 on the
  // upstroke; Fi_x, Fi_y, Fi_z NaN without a structure (empty fields in the file); converged 1 or 0.
  std::array<double, kColumns> columns() const;
};

const char* stroke_name(bool downstroke);  // "down" or "up"
// The unit of every number of summary.json's "wing_beat" by field name ("work": "J").
std::vector<std::pair<std::string, std::string>> wing_beat_units();

// Vertical = z_i component, horizontal = x_i (positive aft: drag); the direction of a force in the x-z
// plane is measured from forward horizontal (-x_i, thrust) towards vertical (+z_i): 90 deg is straight up.
double force_direction_deg(const Vec3& force);

struct StrokeMeans {
  int steps = 0;
  double vertical = 0, horizontal = 0;  // mean force components, N
  double magnitude = 0;                 // mean of |F| in the x-z plane, N
  double direction_deg = 0;             // direction of the mean force
};

struct WingBeatSummary {
  int first_step = 0, last_step = 0;  // the last wing beat
  StrokeMeans beat, downstroke, upstroke;
  double switching_angle_deg = 0;     // between the downstroke's and the upstroke's mean directions
  double peak_magnitude = 0;          // largest |F| in the x-z plane over the beat, N
  double work = 0;                    // aerodynamic work done on the air over the beat, J
  std::optional<StrokeMeans> inertial;  // the inertial force's means over the beat (with a structure)
  double inertial_peak = 0;           // N
  int coupling_iterations = 0;        // solves in the beat
  int nonconverged_steps = 0;         // in the whole run
};

// Rows [first, rows) are the last beat (core/output/run_summary.hpp's window).
WingBeatSummary summarize_wing_beat(const std::vector<WingBeatRow>& rows, std::size_t first, double work);
nlohmann::ordered_json wing_beat_json(const WingBeatSummary& s);

class WingBeatCsvWriter {
 public:
  // Header: WingBeatRow::kHeader; Fi_x,Fi_y,Fi_z empty without a structure; floats as csv_float() writes them.
  explicit WingBeatCsvWriter(const std::filesystem::path& file);
  ~WingBeatCsvWriter();
  WingBeatCsvWriter(const WingBeatCsvWriter&) = delete;
  WingBeatCsvWriter& operator=(const WingBeatCsvWriter&) = delete;
  void write(const WingBeatRow& row);

 private:
  std::filesystem::path file_;
  std::FILE* out_ = nullptr;
};

}  // namespace flapsim
