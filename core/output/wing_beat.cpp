#include "core/output/wing_beat.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/common/errors.hpp"
#include "core/common/units.hpp"
#include "core/io/csv_number.hpp"

namespace flapsim {
namespace {

double in_plane_magnitude(const Vec3& f) { return std::hypot(f.x(), f.z()); }

// Means over the rows of one stroke (-1 downstroke, +1 upstroke, 0 both) of the force `force(row)`.
template <class Force>
StrokeMeans means(const std::vector<WingBeatRow>& rows, std::size_t first, int stroke, Force force) {
  StrokeMeans m;
  Vec3 sum = Vec3::Zero();
  double magnitude = 0;
  for (std::size_t r = first; r < rows.size(); ++r) {
    const int sign = rows[r].phi_rate < 0 ? -1 : +1;  // -1: downstroke
    if (stroke != 0 && sign != stroke) continue;
    const Vec3 f = force(rows[r]);
    sum += f;
    magnitude += in_plane_magnitude(f);
    ++m.steps;
  }
  if (m.steps == 0) return m;
  const Vec3 mean = sum / m.steps;
  m.vertical = mean.z();
  m.horizontal = mean.x();
  m.magnitude = magnitude / m.steps;
  m.direction_deg = force_direction_deg(mean);
  return m;
}

}  // namespace

double force_direction_deg(const Vec3& f) { return std::atan2(f.z(), -f.x()) * kDegPerRad; }

std::array<double, WingBeatRow::kColumns> WingBeatRow::columns() const {
  const Vec3 fi = inertial.value_or(Vec3::Constant(std::numeric_limits<double>::quiet_NaN()));
  return {static_cast<double>(step), t, phi * kDegPerRad, phi_rate < 0 ? 1.0 : 0.0, aero.z(), aero.x(),
          in_plane_magnitude(aero), force_direction_deg(aero), fi.x(), fi.y(), fi.z(), tip_deflection,
          static_cast<double>(iterations), converged ? 1.0 : 0.0};
}

const char* stroke_name(bool downstroke) { return downstroke ? "down" : "up"; }

std::vector<std::pair<std::string, std::string>> wing_beat_units() {
  return {{"vertical", "N"}, {"horizontal", "N"}, {"magnitude", "N"}, {"direction_deg", "deg"},
          {"switching_angle_deg", "deg"}, {"peak_magnitude", "N"}, {"work", "J"}, {"peak", "N"}};
}

WingBeatSummary summarize_wing_beat(const std::vector<WingBeatRow>& rows, std::size_t first, double work) {
  WingBeatSummary s;
  for (const auto& r : rows) s.nonconverged_steps += r.converged ? 0 : 1;
  if (first >= rows.size()) return s;
  s.first_step = rows[first].step;
  s.last_step = rows.back().step;
  const auto aero = [](const WingBeatRow& r) { return r.aero; };
  s.beat = means(rows, first, 0, aero);
  s.downstroke = means(rows, first, -1, aero);
  s.upstroke = means(rows, first, +1, aero);
  s.switching_angle_deg = std::abs(std::remainder(s.downstroke.direction_deg - s.upstroke.direction_deg, 360.0));
  s.work = work;
  for (std::size_t r = first; r < rows.size(); ++r) {
    s.peak_magnitude = std::max(s.peak_magnitude, in_plane_magnitude(rows[r].aero));
    s.coupling_iterations += rows[r].iterations;
    if (rows[r].inertial) s.inertial_peak = std::max(s.inertial_peak, rows[r].inertial->norm());
  }
  if (rows[first].inertial) s.inertial = means(rows, first, 0, [](const WingBeatRow& r) { return *r.inertial; });
  return s;
}

nlohmann::ordered_json wing_beat_json(const WingBeatSummary& s) {
  using json = nlohmann::ordered_json;
  const auto stroke = [](const StrokeMeans& m) {
    return json{{"steps", m.steps}, {"vertical", m.vertical}, {"horizontal", m.horizontal},
                {"magnitude", m.magnitude}, {"direction_deg", m.direction_deg}};
  };
  json j{{"first_step", s.first_step},
         {"last_step", s.last_step},
         {"beat", stroke(s.beat)},
         {"downstroke", stroke(s.downstroke)},
         {"upstroke", stroke(s.upstroke)},
         {"switching_angle_deg", s.switching_angle_deg},
         {"peak_magnitude", s.peak_magnitude},
         {"work", s.work}};
  j["inertial"] = s.inertial ? json{{"mean", stroke(*s.inertial)}, {"peak", s.inertial_peak}} : json(nullptr);
  j["coupling"] = {{"iterations", s.coupling_iterations}, {"nonconverged_steps", s.nonconverged_steps}};
  return j;
}

WingBeatCsvWriter::WingBeatCsvWriter(const std::filesystem::path& file) : file_(file) {
  out_ = std::fopen(file.string().c_str(), "w");
  if (!out_) throw InputError(file.string(), 0, "cannot create output file");
  std::string header;
  for (const std::string_view name : WingBeatRow::kHeader) header += (header.empty() ? "" : ",") + std::string(name);
  std::fputs((header + "\n").c_str(), out_);
}

WingBeatCsvWriter::~WingBeatCsvWriter() {
  if (out_) std::fclose(out_);
}

void WingBeatCsvWriter::write(const WingBeatRow& r) {
  const auto v = r.columns();
  std::string line;
  for (std::size_t c = 0; c < v.size(); ++c) {
    if (c > 0) line += ',';
    if (c == WingBeatRow::kStroke)
      line += stroke_name(v[c] == 1);
    else if (std::find(WingBeatRow::kIntegers.begin(), WingBeatRow::kIntegers.end(), c) != WingBeatRow::kIntegers.end())
      line += std::to_string(static_cast<long>(v[c]));
    else if (!std::isnan(v[c]))  // NaN: the inertial force of a run without a structure, an empty field
      line += csv_float(v[c]);
  }
  line += '\n';
  std::fputs(line.c_str(), out_);
  std::fflush(out_);
  if (std::ferror(out_)) throw InputError(file_.string(), 0, "cannot write");
}

}  // namespace flapsim
