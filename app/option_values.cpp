#include "app/option_values.hpp"

#include <cmath>
#include <cstdlib>

namespace flapsim::app {

std::vector<std::string> comma_items(const std::string& text) {
  std::vector<std::string> items;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(',', start);
    std::string item = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    const std::size_t first = item.find_first_not_of(" \t");
    item = first == std::string::npos ? "" : item.substr(first, item.find_last_not_of(" \t") - first + 1);
    items.push_back(item);
    if (end == std::string::npos) return items;
    start = end + 1;
  }
}

std::vector<double> positive_numbers(const std::string& text, const std::string& option) {
  std::vector<double> values;
  for (const std::string& item : comma_items(text)) {
    char* end = nullptr;
    const double v = item.empty() ? 0.0 : std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(v) || !(v > 0.0))
      throw InputError(option + ": expected positive numbers separated by commas, got '" + text + "'");
    values.push_back(v);
  }
  return values;
}

std::pair<double, double> number_pair(const std::string& text, const std::string& option) {
  const std::vector<double> v = positive_numbers(text, option);
  if (v.size() != 2) throw InputError(option + ": expected LOWER,UPPER (two positive numbers), got '" + text + "'");
  return {v[0], v[1]};
}

}  // namespace flapsim::app
