// Loaders of prescribed root angles (docs/conventions.md, "Kinematics files"): Fourier series in
// degrees, inline in a case's [motion] or in an assets/kinematics/*.toml file, and one tabulated period in a CSV
// (`t_over_T,psi_deg,theta_deg,phi_deg[,twist_deg]`) turned into periodic quintic splines. The signals come
// out in radians.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "core/case/input/toml_section.hpp"
#include "core/kinematics/motion.hpp"

namespace flapsim {

inline constexpr std::size_t kMaxHarmonics = 1000;  // cos and sin coefficients of one angle, at most
inline constexpr double kMinFrequencyHz = 1e-6, kMaxFrequencyHz = 1e6;  // docs/case-format.md, Limits

// `frequency_hz` of `section` (a case's [motion] or a kinematics file), in [kMinFrequencyHz, kMaxFrequencyHz].
double required_frequency(const TomlSection& section);
std::optional<double> optional_frequency(const TomlSection& section);

// One angle, `key` of `section`: a number (constant, degrees) or a table `mean`, `cos`, `sin` (degrees):
// value(t) = mean + sum_k (k up to kMaxHarmonics) [cos[k-1] cos(2 pi k f t) + sin[k-1] sin(2 pi k f t)]. nullptr if absent.
std::shared_ptr<const PeriodicSignal> read_angle_deg(const TomlSection& section, std::string_view key,
                                                     double frequency_hz);

// psi_deg, theta_deg, phi_deg and twist_deg of `section`; absent angles are zero, an absent twist nullptr.
RootAngleSignals read_root_angles(const TomlSection& section, double frequency_hz);

struct KinematicsFile {
  std::string name;
  double frequency_hz = 0.0;
  RootAngleSignals angles;
};

// A kinematics TOML file (name, frequency_hz, source, [psi_deg], [theta_deg], [phi_deg], [twist_deg]).
KinematicsFile load_kinematics_toml(const std::filesystem::path& file);

// A tabulated period: t_over_T strictly increasing in [0, 1), no gap (wrapping around too) above 1/8;
// at least 8 rows. Throws InputError "<file>:<line>: ..." naming the row.
KinematicsFile load_kinematics_csv(const std::filesystem::path& file, double frequency_hz);

}  // namespace flapsim
