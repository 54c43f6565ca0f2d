// The `[structure]` section of a case into StructureOptions (core/structure/structure_options.hpp).
#pragma once

#include <filesystem>

#include <toml++/toml.h>

#include "core/case/input/toml_section.hpp"
#include "core/structure/structure_options.hpp"

namespace flapsim {

// Reads `[structure]`: model ("moth", "asset:<relative>" or a path relative to the case file's directory
// `case_dir`), dofs ("paper" | "full"), skin ("membrane" | "plate"), stiffness_factor (> 0), modes (>= 1).
// Unknown keys, wrong types and bad values throw InputError "<file>:<line>: [structure] <key>: ...".
StructureOptions parse_structure_section(const TomlSection& section, const std::filesystem::path& case_dir);
// The same for the `[structure]` table of `file`, read by the caller.
StructureOptions parse_structure_options(const toml::table& section, const std::filesystem::path& file);

}  // namespace flapsim
