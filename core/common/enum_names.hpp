// One table of names per enum, kept beside the enum: the words the case files, the command line and the
// session use for its values. Parsers, messages, summaries and panels all read that one table.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace flapsim {

template <class E>
struct EnumName {
  const char* name;
  E value;
};

template <class E, std::size_t N>
using EnumNames = std::array<EnumName<E>, N>;

// The name of `value`; "?" for a value the table lacks.
template <class E, std::size_t N>
constexpr const char* name_of(const EnumNames<E, N>& names, E value) {
  for (const EnumName<E>& n : names)
    if (n.value == value) return n.name;
  return "?";
}

template <class E, std::size_t N>
constexpr std::optional<E> value_named(const EnumNames<E, N>& names, std::string_view name) {
  for (const EnumName<E>& n : names)
    if (name == n.name) return n.value;
  return std::nullopt;
}

// The names joined for a message: `"none", "prescribed" or "free"` (quote '"'), `'a', 'b', 'c'` (quote
// '\'', last ", "), `a, b, c` (no quote).
template <class E, std::size_t N>
std::string joined_names(const EnumNames<E, N>& names, const char* quote = "", const char* last = ", ") {
  std::string out;
  for (std::size_t k = 0; k < N; ++k)
    out += (k == 0 ? "" : k + 1 == N ? last : ", ") + std::string(quote) + names[k].name + quote;
  return out;
}

}  // namespace flapsim
