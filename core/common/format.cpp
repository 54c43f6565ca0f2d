#include "core/common/format.hpp"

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

std::string name_list(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace flapsim
