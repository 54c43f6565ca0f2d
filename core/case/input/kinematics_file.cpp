#include "core/case/input/kinematics_file.hpp"

#include <cmath>

#include "core/common/errors.hpp"
#include "core/common/units.hpp"
#include "core/io/csv_table.hpp"
#include "core/kinematics/periodic_spline.hpp"

namespace flapsim {
namespace {

constexpr double kMaxGap = 1.0 / 8.0;  // of the period (docs/conventions.md)

std::shared_ptr<const PeriodicSignal> zero_or(std::shared_ptr<const PeriodicSignal> signal) {
  return signal ? std::move(signal) : std::shared_ptr<const PeriodicSignal>(constant_signal(0.0));
}

std::vector<double> to_radians(std::vector<double> degrees) {
  for (double& v : degrees) v *= kRadPerDeg;
  return degrees;
}

}  // namespace

std::shared_ptr<const PeriodicSignal> read_angle_deg(const TomlSection& section, std::string_view key,
                                                     double frequency_hz) {
  if (!section.has(key)) return nullptr;
  if (!section.is_table(key)) return constant_signal(section.number(key) * kRadPerDeg);
  const TomlSection series = section.table(key);
  const double mean = series.number_or("mean", 0.0);
  auto cos_coeffs = to_radians(series.numbers_or_empty("cos", kMaxHarmonics));
  auto sin_coeffs = to_radians(series.numbers_or_empty("sin", kMaxHarmonics));
  series.reject_unknown_keys();
  return std::make_shared<FourierSignal>(frequency_hz, mean * kRadPerDeg, std::move(cos_coeffs),
                                         std::move(sin_coeffs));
}

double required_frequency(const TomlSection& section) {
  return section.in_range("frequency_hz", "Hz", kMinFrequencyHz, kMaxFrequencyHz);
}

std::optional<double> optional_frequency(const TomlSection& section) {
  return section.optional_in_range("frequency_hz", "Hz", kMinFrequencyHz, kMaxFrequencyHz);
}

RootAngleSignals read_root_angles(const TomlSection& section, double frequency_hz) {
  RootAngleSignals a;
  a.psi = zero_or(read_angle_deg(section, "psi_deg", frequency_hz));
  a.theta = zero_or(read_angle_deg(section, "theta_deg", frequency_hz));
  a.phi = zero_or(read_angle_deg(section, "phi_deg", frequency_hz));
  a.twist = read_angle_deg(section, "twist_deg", frequency_hz);
  return a;
}

KinematicsFile load_kinematics_toml(const std::filesystem::path& file) {
  const toml::table root = parse_toml_file(file.string());
  const TomlSection top(root, file.string(), "");
  KinematicsFile k;
  k.name = top.optional_string("name").value_or(file.stem().string());
  top.optional_string("source");
  k.frequency_hz = required_frequency(top);
  k.angles = read_root_angles(top, k.frequency_hz);
  top.reject_unknown_keys();
  return k;
}

KinematicsFile load_kinematics_csv(const std::filesystem::path& file, double frequency_hz) {
  const CsvTable csv = CsvTable::read(file.string());
  csv.require_columns({"t_over_T", "psi_deg", "theta_deg", "phi_deg"});
  const std::size_t n = csv.rows();
  if (n == 0) throw InputError(file.string(), 0, "no data rows (expected one period of t_over_T in [0, 1))");

  std::vector<double> t_over_T(n);
  for (std::size_t r = 0; r < n; ++r) {
    const double u = csv.number(r, "t_over_T");
    if (u < 0.0 || u >= 1.0)
      throw InputError(file.string(), csv.line(r), "t_over_T: expected a value in [0, 1), got " + format_number(u));
    if (r > 0 && !(u > t_over_T[r - 1]))
      throw InputError(file.string(), csv.line(r), "t_over_T: expected strictly increasing values, got " +
                                                        format_number(u) + " after " + format_number(t_over_T[r - 1]));
    if (r > 0 && u - t_over_T[r - 1] > kMaxGap)
      throw InputError(file.string(), csv.line(r), "t_over_T: gap of " + format_number(u - t_over_T[r - 1]) +
                                                        " of the period before this row (at most 1/8 allowed)");
    t_over_T[r] = u;
  }
  const double wrap_gap = 1.0 + t_over_T.front() - t_over_T.back();
  if (wrap_gap > kMaxGap)
    throw InputError(file.string(), csv.line(n - 1),
                     "t_over_T: gap of " + format_number(wrap_gap) +
                         " of the period from this last row round to the first (at most 1/8 allowed)");

  const double period = 1.0 / frequency_hz;
  std::vector<double> times(n);
  for (std::size_t r = 0; r < n; ++r) times[r] = t_over_T[r] * period;
  const auto column = [&](const std::string& name) -> std::shared_ptr<const PeriodicSignal> {
    std::vector<double> values(n);
    for (std::size_t r = 0; r < n; ++r) values[r] = csv.number(r, name) * kRadPerDeg;
    return std::make_shared<PeriodicSpline>(times, values, period);
  };

  KinematicsFile k;
  k.name = file.stem().string();
  k.frequency_hz = frequency_hz;
  k.angles.psi = column("psi_deg");
  k.angles.theta = column("theta_deg");
  k.angles.phi = column("phi_deg");
  if (csv.has_column("twist_deg")) k.angles.twist = column("twist_deg");
  return k;
}

}  // namespace flapsim
