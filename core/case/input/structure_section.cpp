#include "core/case/input/structure_section.hpp"

#include "core/case/input/case_sections.hpp"
#include "core/io/shipped_data.hpp"

namespace flapsim {

StructureOptions parse_structure_section(const TomlSection& section, const std::filesystem::path& case_dir) {
  StructureOptions o;
  if (section.optional_string("model") == "moth")
    o.model = asset_path("moth/model.toml");
  else if (section.has("model"))
    o.model = resolve_input_path(section, "model", case_dir);
  o.dofs = section.choice_or("dofs", kDofSetNames, o.dofs);
  o.skin = section.optional_choice("skin", kSkinModelNames);
  o.stiffness_factor = section.optional_in_range("stiffness_factor", "a factor", 1e-6, 1e6);
  o.modes = section.optional_count("modes", 1, kMaxModes).value_or(o.modes);
  section.reject_unknown_keys();
  return o;
}

StructureOptions parse_structure_options(const toml::table& section, const std::filesystem::path& file) {
  return parse_structure_section(TomlSection(section, file.string(), "structure"), file.parent_path());
}

}  // namespace flapsim
