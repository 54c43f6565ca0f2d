// Values given over a case file's own by dotted key ("flow.speed" = 4.0, "lattice.spanwise" = 16), as
// the Python module's overrides= gives them. They are set in the file's TOML table before any section is
// read, so every rule of the case format holds for them, and a message about an overridden value names
// the override: "case.toml: override flow.speed: expected a positive number (m/s), got -1".
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include <toml++/toml.h>

#include "core/case/case_spec.hpp"

namespace flapsim {

// Dotted case key -> value, one level deep: toml::table{{"flow.speed", 4.0}, {"wake.model", "none"}}.
using CaseOverrides = toml::table;

// Sets every override in `root` (in key order), creating the tables on its path. Throws InputError
// "<file>: override <key>: ..." for a key with an empty part or a path through a value that is no table.
void apply_case_overrides(toml::table& root, const CaseOverrides& overrides, const std::string& file);

// load_case() and parse_case() (core/case/case_spec.hpp) with the overrides applied.
CaseSpec load_case(const std::filesystem::path& case_toml, const CaseOverrides& overrides);
CaseSpec parse_case(std::string_view text, const std::filesystem::path& file, const CaseOverrides& overrides);

}  // namespace flapsim
