// load_case(): the top level of a CASE.toml, one section parser per table (core/case/case_sections.hpp).
#include "core/case/case_sections.hpp"
#include "core/common/errors.hpp"
#include "core/structure/structure_options.hpp"

namespace flapsim {

CaseSpec parse_case(std::string_view text, const std::filesystem::path& file) {
  const toml::table root = parse_toml_text(text, file.string());
  const TomlSection top(root, file.string(), "");
  const std::filesystem::path dir = file.parent_path();

  // The aeroelastic coupling of issue 5, reserved so that its keys are not taken for misspellings.
  if (top.has("coupling")) top.fail("coupling", "this version of flapsim does not read this section yet");

  CaseSpec c;
  c.file = file;
  c.name = top.optional_string("name").value_or(file.stem().string());
  top.optional_string("description");
  for (const char* section : {"flow", "wing", "lattice", "motion", "wake", "time", "structure"}) top.has(section);
  top.reject_unknown_keys();  // a misspelt section is named before it is reported missing

  const TomlSection flow = top.table("flow");
  c.flow = parse_flow_section(flow);
  c.wing = parse_wing_section(top.table("wing"), dir);
  if (c.wing.symmetric && c.flow.beta != 0)
    flow.fail("beta_deg", "a mirror-symmetric pair needs zero sideslip ([wing] symmetric = true)");
  if (auto lattice = top.optional_table("lattice")) c.lattice = parse_lattice_section(*lattice);
  if (auto motion = top.optional_table("motion")) c.motion = parse_motion_section(*motion, dir);
  if (auto wake = top.optional_table("wake")) c.wake = parse_wake_section(*wake);
  c.time = parse_time_section(top.table("time"), c.motion);
  if (auto structure = top.optional_table("structure")) c.structure = parse_structure_section(*structure, dir);
  return c;
}

CaseSpec load_case(const std::filesystem::path& case_toml) {
  return parse_case(read_input_file(case_toml.string()), case_toml);
}

}  // namespace flapsim
