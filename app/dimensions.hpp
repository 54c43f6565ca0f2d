// "<a>x<b>" command-line values: image sizes (WIDTHxHEIGHT) and lattices (NCxNS).
#pragma once

#include <string>

namespace flapsim::app {

struct Dimensions {
  int first, second;
};

// Throws InputError "<option>: expected <form> ..." unless `text` is "<a>x<b>" with a, b positive integers.
Dimensions parse_dimensions(const std::string& text, const std::string& option, const std::string& form);

}  // namespace flapsim::app
