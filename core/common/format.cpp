#include "core/common/format.hpp"

#include <cctype>
#include <charconv>
#include <cstdio>

namespace flapsim {

std::string format_number(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", value);
  return buf;
}

std::string exact_number(double value) {
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, value).ptr);
}

std::string step_label(int step, double t) {
  std::string time = std::to_string(t);  // "%f": six decimals
  time.erase(time.find_last_not_of('0') + 1);
  if (time.back() == '.') time.pop_back();
  return "step " + std::to_string(step) + " (t = " + time + " s)";
}

std::string format_bytes(std::uint64_t bytes) {
  constexpr const char* kUnits[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  double value = static_cast<double>(bytes);
  int unit = 0;
  while (value >= 1024 && unit < 6) value /= 1024, ++unit;
  char buf[32];
  std::snprintf(buf, sizeof buf, unit == 0 ? "%.0f %s" : "%.3g %s", value, kUnits[unit]);
  return buf;
}

std::optional<std::uint64_t> parse_byte_size(const std::string& text) {
  std::size_t digits = 0;
  while (digits < text.size() && text[digits] >= '0' && text[digits] <= '9') ++digits;
  if (digits == 0 || digits > 18 || text.size() > digits + 1) return std::nullopt;
  int shift = 0;
  if (text.size() == digits + 1) {
    const std::string suffixes = "KMGT";
    const std::size_t at = suffixes.find(static_cast<char>(std::toupper(static_cast<unsigned char>(text.back()))));
    if (at == std::string::npos) return std::nullopt;
    shift = 10 * static_cast<int>(at + 1);
  }
  const std::uint64_t number = std::stoull(text.substr(0, digits));
  if (number > (std::uint64_t{1} << (62 - shift))) return std::nullopt;
  return number << shift;
}

std::string name_list(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace flapsim
