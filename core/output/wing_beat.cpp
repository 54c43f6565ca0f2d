#include "core/output/wing_beat.hpp"

#include <cmath>

#include "core/common/errors.hpp"
#include "core/common/units.hpp"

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
  std::fputs("step,t,phi_deg,stroke,F_vertical,F_horizontal,F_magnitude,F_direction_deg,Fi_x,Fi_y,Fi_z,"
             "tip_deflection,iterations,converged\n",
             out_);
}

WingBeatCsvWriter::~WingBeatCsvWriter() {
  if (out_) std::fclose(out_);
}

void WingBeatCsvWriter::write(const WingBeatRow& r) {
  std::fprintf(out_, "%d,%.10g,%.10g,%s,%.10g,%.10g,%.10g,%.10g,", r.step, r.t, r.phi * kDegPerRad,
               r.phi_rate < 0 ? "down" : "up", r.aero.z(), r.aero.x(), in_plane_magnitude(r.aero), force_direction_deg(r.aero));
  if (r.inertial)
    std::fprintf(out_, "%.10g,%.10g,%.10g,", r.inertial->x(), r.inertial->y(), r.inertial->z());
  else
    std::fputs(",,,", out_);
  std::fprintf(out_, "%.10g,%d,%d\n", r.tip_deflection, r.iterations, r.converged ? 1 : 0);
  std::fflush(out_);
  if (std::ferror(out_)) throw InputError(file_.string(), 0, "cannot write");
}

}  // namespace flapsim
