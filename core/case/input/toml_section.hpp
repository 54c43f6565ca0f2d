// One table of a TOML input file, read key by key. Every getter names the file, the line, the section and
// the key when the value is missing or not what was expected ("case.toml:7: [flow] speed: expected a
// positive number (m/s), got -1"), and reject_unknown_keys() reports any key no getter asked for, with the
// nearest valid one. Each section of a case (and of any other TOML input) is parsed by its own function
// taking a TomlSection, so new sections ([structure], [coupling]) plug in without touching the others.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "core/common/enum_names.hpp"
#include "core/common/format.hpp"
#include "core/io/input_file.hpp"

namespace flapsim {

class TomlSection {
 public:
  // `path` is the dotted name of the table ("flow", "motion.phi_deg"; "" for the file's top level).
  TomlSection(const toml::table& table, std::string file, std::string path);

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  int line() const;  // the table's header line (0 if unknown)

  // Presence test; marks `key` as valid for reject_unknown_keys().
  bool has(std::string_view key) const;

  // Required values throw InputError "missing required key" when absent. Integers are accepted as numbers;
  // numbers must be finite.
  double number(std::string_view key) const;
  std::optional<double> optional_number(std::string_view key) const;
  double number_or(std::string_view key, double fallback) const { return optional_number(key).value_or(fallback); }
  double positive(std::string_view key, std::string_view unit) const;  // > 0
  std::optional<double> optional_positive(std::string_view key, std::string_view unit) const;
  // A number in [minimum, maximum] (the bounds of a physical quantity, docs/case-format.md, Limits).
  double in_range(std::string_view key, std::string_view unit, double minimum, double maximum) const;
  std::optional<double> optional_in_range(std::string_view key, std::string_view unit, double minimum,
                                          double maximum) const;

  long integer(std::string_view key) const;
  std::optional<long> optional_integer(std::string_view key) const;
  // An integer in [minimum, maximum], compared as the file's 64-bit value before it is narrowed to int.
  std::optional<int> optional_count(std::string_view key, int minimum, int maximum) const;

  bool boolean_or(std::string_view key, bool fallback) const;
  std::string string(std::string_view key) const;
  std::optional<std::string> optional_string(std::string_view key) const;
  // An array of at most `max_items` numbers; [] if absent.
  std::vector<double> numbers_or_empty(std::string_view key, std::size_t max_items = kMaxArrayItems) const;
  static constexpr std::size_t kMaxArrayItems = 10'000;

  // One of the named values of an enum's table (core/common/enum_names.hpp), if the key is given; the
  // error lists them all.
  template <class E, std::size_t N>
  std::optional<E> optional_choice(std::string_view key, const EnumNames<E, N>& names) const;
  template <class E, std::size_t N>
  E choice_or(std::string_view key, const EnumNames<E, N>& names, E fallback) const {
    return optional_choice(key, names).value_or(fallback);
  }
  // The same for names known only at run time: the position of the value in `names`, if the key is given.
  std::optional<std::size_t> optional_choice(std::string_view key, const std::vector<std::string>& names) const;

  TomlSection table(std::string_view key) const;  // required sub-table
  std::optional<TomlSection> optional_table(std::string_view key) const;
  bool is_table(std::string_view key) const;
  bool is_string(std::string_view key) const;
  // An array of tables (inline tables or [[key]]), each named "<path>.<key>[n]" (n from 1); [] if absent.
  std::vector<TomlSection> tables_or_empty(std::string_view key) const;

  // "<file>:<line of key>: [<section>] <key>" (or "<file>: override <section>.<key>"): where a value is, for
  // the messages of checks made later.
  std::string where(std::string_view key) const;

  // Throws InputError "<file>:<line of key>: [<section>] <key>: <problem>"; for a value a case override set
  // (core/case/input/case_overrides.hpp), "<file>: override <section>.<key>: <problem>". So does
  // reject_unknown_keys().
  [[noreturn]] void fail(std::string_view key, const std::string& problem) const;
  // Throws InputError for the first key of the table that no getter or has() asked about.
  void reject_unknown_keys() const;

 private:
  const toml::node* find(std::string_view key) const;  // marks the key asked; nullptr if absent
  std::string dotted(std::string_view key) const;      // "flow.speed" for key "speed" of [flow]
  void reject_misspelling_of(std::string_view key) const;  // throws for an unasked key close to `key`
  [[noreturn]] void fail_missing(std::string_view key, std::string_view expected) const;
  [[noreturn]] void fail_unknown(const toml::key& key, const toml::node& node) const;
  [[noreturn]] void fail_choice(std::string_view key, const std::string& got,
                                const std::vector<std::string_view>& names) const;

  const toml::table* table_;
  std::string file_;
  std::string path_;
  mutable std::set<std::string, std::less<>> asked_;
};

// Parses a whole TOML file (read_input_file, core/io/input_file.hpp); a syntax error becomes InputError "<file>:<line>: <what toml++ says>".
toml::table parse_toml_file(const std::string& path);
toml::table parse_toml_text(std::string_view text, const std::string& name);

template <class E, std::size_t N>
std::optional<E> TomlSection::optional_choice(std::string_view key, const EnumNames<E, N>& names) const {
  const std::optional<std::string> got = optional_string(key);
  if (!got) return std::nullopt;
  if (const auto value = value_named(names, *got)) return value;
  std::vector<std::string_view> listed;
  for (const EnumName<E>& n : names) listed.push_back(n.name);
  fail_choice(key, *got, listed);
}

}  // namespace flapsim
