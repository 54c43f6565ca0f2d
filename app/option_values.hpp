// Command-line values: comma-separated lists ("144,474,731,961", "10,3000") and enum names ("plate"),
// checked with the option's name in the one-line error (InputError, exit 2).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/common/enum_names.hpp"
#include "core/common/errors.hpp"

namespace flapsim::app {

// The items between commas, blanks around them removed; "a,,b" has an empty second item.
std::vector<std::string> comma_items(const std::string& text);

// Positive finite numbers; InputError "<option>: expected ..." for an empty list or any other item.
std::vector<double> positive_numbers(const std::string& text, const std::string& option);

// "LOWER,UPPER": two positive numbers (their order is the caller's to check).
std::pair<double, double> number_pair(const std::string& text, const std::string& option);

// The enum value `text` names; nullopt for an empty text (the option not given).
template <class E, std::size_t N>
std::optional<E> optional_choice(const std::string& text, const EnumNames<E, N>& names, const std::string& option) {
  if (text.empty()) return std::nullopt;
  if (const auto value = value_named(names, text)) return value;
  throw InputError(option + ": expected " + joined_names(names, "", " or ") + ", got '" + text + "'");
}

}  // namespace flapsim::app
