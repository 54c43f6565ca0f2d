#include "core/case/input/toml_section.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/errors.hpp"

namespace flapsim {
namespace {

int line_of(const toml::node& node) { return static_cast<int>(node.source().begin.line); }

// A value set by a case override (core/case/input/case_overrides.hpp): a copy, which toml++ leaves
// without a source, where everything parsed from a file has one.
bool from_override(const toml::node& node) { return !node.source().path; }

// The dotted key of the first value under `node` (itself if it is no table): what an override wrote.
std::string first_leaf(const toml::node& node, std::string dotted) {
  const toml::table* t = node.as_table();
  if (!t || t->empty()) return dotted;
  return first_leaf(t->begin()->second, dotted + "." + std::string(t->begin()->first.str()));
}

std::string describe(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string: return "the string \"" + std::string(node.as_string()->get()) + "\"";
    case toml::node_type::integer: return "the integer " + std::to_string(node.as_integer()->get());
    case toml::node_type::floating_point: return "the number " + format_number(node.as_floating_point()->get());
    case toml::node_type::boolean: return node.as_boolean()->get() ? "true" : "false";
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    default: return "a date or time";
  }
}

// Levenshtein distance: the number of single-character edits from a to b.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// Edits within which a key counts as a misspelling of another.
std::size_t near_enough(std::string_view key) { return std::max<std::size_t>(2, key.size() / 3); }

std::string join(const std::vector<std::string_view>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + std::string("'") + std::string(n) + "'";
  return out;
}

}  // namespace

TomlSection::TomlSection(const toml::table& table, std::string file, std::string path)
    : table_(&table), file_(std::move(file)), path_(std::move(path)) {}

int TomlSection::line() const { return line_of(*table_); }

const toml::node* TomlSection::find(std::string_view key) const {
  asked_.emplace(key);
  return table_->get(key);
}

bool TomlSection::has(std::string_view key) const { return find(key) != nullptr; }

std::string TomlSection::dotted(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void TomlSection::fail(std::string_view key, const std::string& problem) const {
  throw InputError(where(key) + ": " + problem);
}

std::string TomlSection::where(std::string_view key) const {
  const toml::node* node = table_->get(key);
  if (node && from_override(*node)) return file_ + ": override " + dotted(key);
  const int at = node ? line_of(*node) : line();
  return file_ + (at > 0 ? ":" + std::to_string(at) : "") + ": " +
         (path_.empty() ? std::string(key) : "[" + path_ + "] " + std::string(key));
}

void TomlSection::reject_misspelling_of(std::string_view key) const {
  // Close in spelling, or the same name with another unit suffix ("amplitude_deg" for "amplitude").
  const auto close = [key](std::string_view name) {
    const auto stem = [](std::string_view k) { return k.substr(0, k.rfind('_')); };
    return edit_distance(name, key) <= near_enough(key) || stem(name) == key || stem(key) == name;
  };
  for (const auto& [name, node] : *table_)
    if (!asked_.count(name.str()) && close(name.str())) fail_unknown(name, node);
}

void TomlSection::fail_missing(std::string_view key, std::string_view expected) const {
  reject_misspelling_of(key);  // a misspelt key is a likelier mistake than a forgotten one
  fail(key, "missing required key (expected " + std::string(expected) + ")");
}

std::optional<std::size_t> TomlSection::optional_choice(std::string_view key,
                                                        const std::vector<std::string>& names) const {
  const std::optional<std::string> got = optional_string(key);
  if (!got) return std::nullopt;
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == *got) return k;
  fail_choice(key, *got, std::vector<std::string_view>(names.begin(), names.end()));
}

void TomlSection::fail_choice(std::string_view key, const std::string& got,
                              const std::vector<std::string_view>& names) const {
  fail(key, "expected one of " + join(names) + ", got \"" + got + "\"");
}

std::optional<double> TomlSection::optional_number(std::string_view key) const {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  if (!node->is_number()) fail(key, "expected a number, got " + describe(*node));
  const double v = *node->value<double>();
  if (!std::isfinite(v)) fail(key, "expected a finite number, got " + format_number(v));
  return v;
}

double TomlSection::number(std::string_view key) const {
  const auto v = optional_number(key);
  if (!v) fail_missing(key, "a number");
  return *v;
}

std::optional<double> TomlSection::optional_positive(std::string_view key, std::string_view unit) const {
  const auto v = optional_number(key);
  if (v && !(*v > 0))
    fail(key, "expected a positive number (" + std::string(unit) + "), got " + format_number(*v));
  return v;
}

double TomlSection::positive(std::string_view key, std::string_view unit) const {
  const auto v = optional_positive(key, unit);
  if (!v) fail_missing(key, "a positive number, " + std::string(unit));
  return *v;
}

std::optional<double> TomlSection::optional_in_range(std::string_view key, std::string_view unit, double minimum,
                                                     double maximum) const {
  const auto v = optional_number(key);
  if (v && !(*v >= minimum && *v <= maximum))
    fail(key, "expected a number in [" + format_number(minimum) + ", " + format_number(maximum) + "] (" +
                  std::string(unit) + "), got " + format_number(*v));
  return v;
}

double TomlSection::in_range(std::string_view key, std::string_view unit, double minimum, double maximum) const {
  const auto v = optional_in_range(key, unit, minimum, maximum);
  if (!v) fail_missing(key, "a number in [" + format_number(minimum) + ", " + format_number(maximum) + "], " +
                                std::string(unit));
  return *v;
}

std::optional<long> TomlSection::optional_integer(std::string_view key) const {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  if (!node->is_integer()) fail(key, "expected an integer, got " + describe(*node));
  return static_cast<long>(node->as_integer()->get());
}

long TomlSection::integer(std::string_view key) const {
  const auto v = optional_integer(key);
  if (!v) fail_missing(key, "an integer");
  return *v;
}

std::optional<int> TomlSection::optional_count(std::string_view key, int minimum, int maximum) const {
  const auto v = optional_integer(key);
  if (!v) return std::nullopt;
  if (*v < minimum || *v > maximum)
    fail(key, "expected an integer in [" + std::to_string(minimum) + ", " + std::to_string(maximum) + "], got " +
                  std::to_string(*v));
  return static_cast<int>(*v);
}

bool TomlSection::boolean_or(std::string_view key, bool fallback) const {
  const toml::node* node = find(key);
  if (!node) return fallback;
  if (!node->is_boolean()) fail(key, "expected true or false, got " + describe(*node));
  return node->as_boolean()->get();
}

std::optional<std::string> TomlSection::optional_string(std::string_view key) const {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  if (!node->is_string()) fail(key, "expected a string, got " + describe(*node));
  return std::string(node->as_string()->get());
}

std::string TomlSection::string(std::string_view key) const {
  const auto v = optional_string(key);
  if (!v) fail_missing(key, "a string");
  return *v;
}

std::vector<double> TomlSection::numbers_or_empty(std::string_view key, std::size_t max_items) const {
  const toml::node* node = find(key);
  if (!node) return {};
  if (!node->is_array()) fail(key, "expected an array of numbers, got " + describe(*node));
  if (node->as_array()->size() > max_items)
    fail(key, "expected at most " + std::to_string(max_items) + " numbers, got " + std::to_string(node->as_array()->size()));
  std::vector<double> out;
  for (const toml::node& item : *node->as_array()) {
    const auto v = item.value<double>();
    if (!item.is_number() || !std::isfinite(*v))
      fail(key, "expected an array of finite numbers, item " + std::to_string(out.size() + 1) + " is " +
                    describe(item));
    out.push_back(*v);
  }
  return out;
}

bool TomlSection::is_table(std::string_view key) const {
  const toml::node* node = find(key);
  return node && node->is_table();
}

bool TomlSection::is_string(std::string_view key) const {
  const toml::node* node = find(key);
  return node && node->is_string();
}

std::vector<TomlSection> TomlSection::tables_or_empty(std::string_view key) const {
  const toml::node* node = find(key);
  if (!node) return {};
  if (!node->is_array()) fail(key, "expected an array of tables, got " + describe(*node));
  const std::string dotted = path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  std::vector<TomlSection> out;
  for (const toml::node& item : *node->as_array()) {
    if (!item.is_table())
      fail(key, "expected an array of tables, item " + std::to_string(out.size() + 1) + " is " + describe(item));
    out.emplace_back(*item.as_table(), file_, dotted + "[" + std::to_string(out.size() + 1) + "]");
  }
  return out;
}

std::optional<TomlSection> TomlSection::optional_table(std::string_view key) const {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  if (!node->is_table()) fail(key, "expected a table, got " + describe(*node));
  return TomlSection(*node->as_table(), file_, dotted(key));
}

TomlSection TomlSection::table(std::string_view key) const {
  auto t = optional_table(key);
  if (!t) {
    reject_misspelling_of(key);
    throw InputError(file_, 0, "[" + dotted(key) + "]: missing required section");
  }
  return *t;
}

void TomlSection::reject_unknown_keys() const {
  for (const auto& [name, node] : *table_)
    if (!asked_.count(name.str())) fail_unknown(name, node);
}

void TomlSection::fail_unknown(const toml::key& key, const toml::node& node) const {
  const std::string_view name = key.str();
  std::string_view nearest;
  std::size_t best = std::string_view::npos;
  for (const auto& valid : asked_) {
    const std::size_t d = edit_distance(name, valid);
    if (d < best) best = d, nearest = valid;
  }
  const bool section = node.is_table();
  std::string message = section ? "[" + dotted(name) + "]: unknown section" : "unknown key '" + std::string(name) + "'";
  if (best <= near_enough(name))
    message += section ? " (did you mean [" + dotted(nearest) + "]?)" : " (did you mean '" + std::string(nearest) + "'?)";
  else if (!asked_.empty())
    message += "; expected one of " + join(std::vector<std::string_view>(asked_.begin(), asked_.end()));
  if (from_override(node)) throw InputError(file_, 0, "override " + first_leaf(node, dotted(name)) + ": " + message);
  if (!section && !path_.empty()) message = "[" + path_ + "] " + message;
  throw InputError(file_, static_cast<int>(key.source().begin.line), message);
}

toml::table parse_toml_text(std::string_view text, const std::string& name) {
  try {
    return toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw InputError(name, static_cast<int>(e.source().begin.line), "TOML syntax: " + std::string(e.description()));
  }
}

toml::table parse_toml_file(const std::string& path) { return parse_toml_text(read_input_file(path), path); }

}  // namespace flapsim
