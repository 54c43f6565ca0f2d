#include "app/dimensions.hpp"

#include <charconv>
#include <string_view>

#include "core/common/errors.hpp"

namespace flapsim::app {

Dimensions parse_dimensions(const std::string& text, const std::string& option, const std::string& form) {
  const std::size_t x = text.find('x');
  auto number = [&](std::string_view part) {
    int value = 0;
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
    return (ec == std::errc() && end == part.data() + part.size() && value > 0) ? value : 0;
  };
  const int a = x == std::string::npos ? 0 : number(std::string_view(text).substr(0, x));
  const int b = x == std::string::npos ? 0 : number(std::string_view(text).substr(x + 1));
  if (a <= 0 || b <= 0)
    throw InputError(option + ": expected " + form + " with two positive whole numbers, got '" + text + "'");
  return {a, b};
}

}  // namespace flapsim::app
