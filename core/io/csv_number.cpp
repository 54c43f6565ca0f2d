#include "core/io/csv_number.hpp"

#include <charconv>

namespace flapsim {

std::string csv_float(double value) {
  char text[32];
  std::string s(text, std::to_chars(text, text + sizeof text, value).ptr);
  if (s.find_first_of(".eEni") == std::string::npos) s += ".0";  // not for 1e-05, inf or nan
  return s;
}

}  // namespace flapsim
